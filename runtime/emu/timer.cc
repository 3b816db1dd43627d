#include "timer.h"

#include "address_map.h"

namespace gap8emu {
namespace {

constexpr uint32_t kEnable = 1, kReset = 2;

}  // namespace

uint64_t Timer::count(uint64_t tick) const {
  uint64_t v = held_;
  if (cfg_ & kEnable) v += (tick - start_tick_) / env_.clocks.cl_period;
  return v;
}

Acc Timer::read(Access& a, uint32_t, uint32_t off, uint32_t* val) {
  if (off == kReg_CL_TIMER_CFG)
    *val = cfg_;
  else if (off == kReg_CL_TIMER_CNT_LO)
    *val = static_cast<uint32_t>(count(a.tick()));
  else if (off == kReg_CL_TIMER_CNT_HI)
    *val = static_cast<uint32_t>(count(a.tick()) >> 32);
  else
    *val = other_.get(off);
  return Acc::kOk;
}

Acc Timer::write(Access& a, uint32_t, uint32_t off, uint32_t val) {
  const uint64_t tick = a.tick();
  if (off == kReg_CL_TIMER_CFG) {
    held_ = (val & kReset) ? 0 : count(tick);
    start_tick_ = tick;
    cfg_ = val & ~kReset;
  } else if (off == kReg_CL_TIMER_CNT_LO) {
    held_ = val, start_tick_ = tick;
  } else {
    other_.set(off, val);
  }
  return Acc::kOk;
}

std::unique_ptr<Device> make_timer(const DeviceEnv& env) {
  return std::make_unique<Timer>(env);
}

}  // namespace gap8emu
