// The cluster timer, counting cluster cycles: +0x0 config (bit 0 enable, bit 1 reset),
// +0x8 / +0xC the 64-bit count (the low word is writable). Other words are kept.
#ifndef GAP8EMU_TIMER_H
#define GAP8EMU_TIMER_H

#include "stub_regs.h"

namespace gap8emu {

class Timer : public Device {
 public:
  using Device::Device;
  // The count at a tick.
  uint64_t count(uint64_t tick) const;
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  uint32_t cfg_ = 0;
  uint64_t held_ = 0, start_tick_ = 0;  // count at start_tick_; it runs from there if enabled
  StubWords other_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_TIMER_H
