// A timer: the cluster's (row CL_TIMER, counting cluster cycles) or the FC's (FC_TIMER,
// counting FC cycles). +0x0 config: bit 0 enable, bit 1 reset (reads 0), bit 2 compare
// event enable, bit 4 restart from 0 at the compare value; +0x8 / +0xC the 64-bit count
// (the low word is writable); +0x10 compare value (low word). When enabled with bit 2 set,
// the count reaching the compare value is an event: the FC's timer wakes the FC
// (kFcEvTimer), the cluster's raises event 10 on the cluster cores. Other words are kept.
#ifndef GAP8EMU_TIMER_H
#define GAP8EMU_TIMER_H

#include "stub_regs.h"

namespace gap8emu {

class Timer : public Device {
 public:
  Timer(const DeviceEnv& env, bool fc = false) : Device(env), fc_(fc) {}
  // The count at a tick.
  uint64_t count(uint64_t tick) const;
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;
  void complete(uint32_t tag) override;

 private:
  uint64_t period() const { return fc_ ? env_.clocks.fc_period : env_.clocks.cl_period; }
  void arm(uint64_t tick);

  bool fc_;
  uint32_t cfg_ = 0, cmp_ = 0;
  uint64_t held_ = 0, start_tick_ = 0;  // count at start_tick_; it runs from there if enabled
  uint32_t armed_ = 0;                  // tag of the compare completion that still counts
  StubWords other_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_TIMER_H
