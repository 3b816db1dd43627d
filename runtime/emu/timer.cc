#include "timer.h"

#include "address_map.h"

namespace gap8emu {
namespace {

constexpr uint32_t kEnable = 1, kReset = 2, kCmpEvent = 4, kCmpRestart = 16;
constexpr uint32_t kCmpLo = 0x10;
constexpr uint32_t kClusterTimerEvent = 1u << 10;

}  // namespace

uint64_t Timer::count(uint64_t tick) const {
  uint64_t v = held_;
  if (cfg_ & kEnable) v += (tick - start_tick_) / period();
  return v;
}

// Posts the compare event (a new tag: earlier posts no longer count).
void Timer::arm(uint64_t tick) {
  ++armed_;
  if ((cfg_ & (kEnable | kCmpEvent)) != (kEnable | kCmpEvent)) return;
  const uint64_t now = count(tick);
  if (cmp_ < now) return;  // passed: no event until the count is set again
  host_.post(start_tick_ + (cmp_ - held_) * period(), this, armed_);
}

void Timer::complete(uint32_t tag) {
  if (tag != armed_) return;
  const uint64_t tick = start_tick_ + (cmp_ - held_) * period();
  if (fc_)
    host_.raise_fc(kFcEvTimer, tick);
  else
    host_.raise(0xff, kClusterTimerEvent, tick);
  if (cfg_ & kCmpRestart) {  // periodic: the count restarts from 0
    held_ = 0, start_tick_ = tick;
    if (cmp_) arm(tick);
  }
}

Acc Timer::read(Access& a, uint32_t, uint32_t off, uint32_t* val) {
  if (off == kReg_CL_TIMER_CFG)
    *val = cfg_;
  else if (off == kReg_CL_TIMER_CNT_LO)
    *val = static_cast<uint32_t>(count(a.tick()));
  else if (off == kReg_CL_TIMER_CNT_HI)
    *val = static_cast<uint32_t>(count(a.tick()) >> 32);
  else if (off == kCmpLo)
    *val = cmp_;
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
  } else if (off == kCmpLo) {
    held_ = count(tick), start_tick_ = tick;
    cmp_ = val;
  } else {
    other_.set(off, val);
    return Acc::kOk;
  }
  arm(tick);
  return Acc::kOk;
}

std::unique_ptr<Device> make_timer(const DeviceEnv& env) {
  return std::make_unique<Timer>(env);
}

std::unique_ptr<Device> make_fc_timer(const DeviceEnv& env) {
  return std::make_unique<Timer>(env, true);
}

}  // namespace gap8emu
