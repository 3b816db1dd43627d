// The cluster event unit (v3). View 0, the per-core demux view (cluster cores only): event
// masks and buffer, sleeping reads, dispatch FIFO, team config, mutexes, software events,
// hardware barriers. View 1, the global view: its software-event triggers (+0x100 + 4e: event
// e on the cores of the written mask, how the FC wakes cluster cores); any other access
// faults (not modelled).
#ifndef GAP8EMU_EVENT_UNIT_H
#define GAP8EMU_EVENT_UNIT_H

#include <deque>

#include "device.h"

namespace gap8emu {

constexpr uint32_t kEuViewGlobal = 1;

class EventUnit : public Device {
 public:
  using Device::Device;
  // Buffers `bits` for the cluster cores of core_mask and wakes those waiting for them.
  void raise(uint32_t core_mask, uint32_t bits, uint64_t tick);
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  void check_wake(int core, uint64_t tick);
  bool barrier_arrive(int b, uint32_t mask, uint64_t tick);
  Acc wait_events(Access& a, bool clear, int cause, bool self_completed, uint32_t* val);
  Acc global_view(Access& a);

  struct PerCore {
    uint32_t mask = 0, irq_mask = 0, buffer = 0;
  } eu_[kClusterCores];
  struct Barrier {
    uint32_t participants = 0, target = 0, arrived = 0;
  } barriers_[16];
  bool mutex_locked_[8] = {};
  uint32_t team_config_ = 0;
  struct FifoEntry {
    uint32_t value, pending;
  };
  std::deque<FifoEntry> fifo_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_EVENT_UNIT_H
