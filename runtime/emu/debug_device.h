// The debug device: region markers (+0x0 begin id, +0x4 end id, +0x8 the name of the next
// region to begin, a guest string) and the stack limit of the writing core (+0xC). A
// region's figures are the sums over its occurrences, per core and in wall-clock time.
// Write-only: a read is an access outside any device.
#ifndef GAP8EMU_DEBUG_DEVICE_H
#define GAP8EMU_DEBUG_DEVICE_H

#include <map>
#include <string>
#include <vector>

#include "device.h"

namespace gap8emu {

class DebugDevice : public Device {
 public:
  using Device::Device;
  void add_stats(RunStats* s) const override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  struct Rec {
    std::string name;
    int active = 0;
    uint64_t start_tick = 0, wall_ticks = 0, count = 0;
    std::map<int, CoreStats> cores;
  };
  std::map<uint32_t, Rec> regions_;
  uint32_t name_ptr_ = 0;
};

}  // namespace gap8emu

#endif  // GAP8EMU_DEBUG_DEVICE_H
