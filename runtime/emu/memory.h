// A memory on the bus: its bytes and decode cache (Region) and the latency a core pays to
// reach it. The cores read and write memories directly (machine.cc, exec.cc); the register
// interface of Device is unused.
#ifndef GAP8EMU_MEMORY_H
#define GAP8EMU_MEMORY_H

#include <cstdint>

#include "device.h"
#include "region.h"

namespace gap8emu {

class Memory : public Device {
 public:
  // lat_fc / lat_cl: cycles of an access from the FC / a cluster core; banked: the cluster
  // cores go through the TCDM banks instead (L1Tcdm).
  Memory(const DeviceEnv& env, uint32_t base, uint32_t size, uint32_t lat_fc, uint32_t lat_cl,
         bool banked);
  Region& region() { return region_; }
  const Region& region() const { return region_; }
  uint32_t latency(bool fc) const { return fc ? lat_fc_ : lat_cl_; }
  bool banked(bool fc) const { return banked_ && !fc; }

 private:
  Region region_;
  uint32_t lat_fc_, lat_cl_;
  bool banked_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_MEMORY_H
