// The bus: the devices of the address table (address_map.def) for one platform, and the
// lookup from an address to the row that maps it. The table's rows are flattened once into
// disjoint segments (a row inside another takes precedence), so a lookup is one binary
// search. The cores' aligned L1 and L2 accesses do not come here (exec.cc).
#ifndef GAP8EMU_BUS_H
#define GAP8EMU_BUS_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "address_map.h"
#include "device.h"
#include "memory.h"

namespace gap8emu {

struct Segment {
  uint32_t base = 0, end = 0;   // [base, end)
  const Row* row = nullptr;     // the device or alias row, null in a window's gap
  const Row* window = nullptr;  // the interconnect window around it, or null
  Device* dev = nullptr;        // row's device
  Memory* mem = nullptr;        // the same, when it is a memory
  uint32_t off(uint32_t addr) const { return addr - row->base; }
  // Whether the row answers a master (cluster-only rows ignore the FC).
  bool serves(const Core* c) const { return row && (!row->cluster_only || (c && !c->fc)); }
};

class Bus {
 public:
  // Builds the devices the rows of `platforms` name.
  void build(const DeviceEnv& env, uint8_t platforms);
  const Segment* find(uint32_t addr) const {
    size_t lo = 0, hi = segs_.size();
    while (lo < hi) {
      const size_t mid = (lo + hi) / 2;
      if (segs_[mid].end <= addr)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo < segs_.size() && addr >= segs_[lo].base ? &segs_[lo] : nullptr;
  }
  Device* device(DeviceId id) const { return devs_[static_cast<size_t>(id)].get(); }
  template <typename T>
  T* get(DeviceId id) const {
    return static_cast<T*>(device(id));
  }
  // The devices in table order (null where the platform has none).
  const std::vector<std::unique_ptr<Device>>& devices() const { return devs_; }

 private:
  std::vector<std::unique_ptr<Device>> devs_;
  std::vector<Segment> segs_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_BUS_H
