#include "event_unit.h"

#include <cstdio>

#include "address_map.h"

namespace gap8emu {
namespace {

constexpr uint32_t kEvBarrier = 1u << 16;
constexpr uint32_t kEvMutex = 1u << 17;
constexpr uint32_t kEvDispatch = 1u << 18;
constexpr uint32_t kDmaEvents = (1u << 8) | (1u << 9) | (1u << 22);
constexpr size_t kFifoDepth = 8;
constexpr uint32_t kMutex0 = kReg_EU_DEMUX_MUTEX0, kMutexes = 8;
constexpr uint32_t kSwEvent0 = kReg_EU_DEMUX_SW_EVENT0, kSwEvents = 8;
constexpr uint32_t kBarrier0 = kReg_EU_DEMUX_BARRIER0, kBarrierSize = 0x20, kBarriers = 16;

}  // namespace

void EventUnit::raise(uint32_t core_mask, uint32_t bits, uint64_t tick) {
  for (int i = 0; i < kClusterCores; ++i) {
    if (!((core_mask >> i) & 1)) continue;
    eu_[i].buffer |= bits;
    check_wake(i, tick);
  }
}

void EventUnit::check_wake(int i, uint64_t tick) {
  Core& c = host_.core(i);
  if (c.state != CoreState::kSleeping) return;
  if (c.wait != Wait::kEvent && c.wait != Wait::kEventClear) return;
  uint32_t v = eu_[i].buffer & eu_[i].mask;
  if (!v) return;
  if (c.wait == Wait::kEventClear) eu_[i].buffer &= ~v;
  host_.wake(c, tick, v);
}

// Marks the cores of `mask` arrived; returns true if that completed the barrier.
bool EventUnit::barrier_arrive(int b, uint32_t mask, uint64_t tick) {
  Barrier& br = barriers_[b];
  br.arrived |= mask;
  if (br.participants == 0 || (br.arrived & br.participants) != br.participants) return false;
  br.arrived = 0;
  raise(br.target, kEvBarrier, tick);
  return true;
}

Acc EventUnit::wait_events(Access& a, bool clear, int cause, bool self_completed, uint32_t* val) {
  PerCore& e = eu_[a.core.id];
  uint32_t v = e.buffer & e.mask;
  if (v) {
    if (clear) e.buffer &= ~v;
    *val = v;
    // The core that completes a barrier sleeps and wakes like the others.
    if (self_completed) a.stall(env_.tm->wake, cause);
    return Acc::kOk;
  }
  host_.sleep(a.core, clear ? Wait::kEventClear : Wait::kEvent, cause, 0, *a.cyc);
  return Acc::kSleep;
}

Acc EventUnit::global_view(Access& a) {
  char b[128];
  std::snprintf(b, sizeof b,
                "the event unit's global view (0x%08x) is not modelled (but for its software "
                "events); use the per-core view at 0x%08x",
                kRowBase_EU_GLOBAL, kRowBase_EU_DEMUX);
  host_.fault(a.core, StopReason::kBadAddress, b);
  return Acc::kFault;
}

Acc EventUnit::read(Access& a, uint32_t view, uint32_t off, uint32_t* val) {
  if (view == kEuViewGlobal) return global_view(a);
  Core& c = a.core;
  PerCore& e = eu_[c.id];
  uint64_t tick = a.tick();
  auto cause_of_mask = [&]() {
    return (e.mask & ~kDmaEvents) == 0 && e.mask ? kStallDmaWait : kStallEventWait;
  };
  if (off <= 0x24) {  // masks (kReg_EU_DEMUX_MASK..), the buffer, the buffer through them
    const uint32_t words[10] = {
        e.mask,     e.mask, e.mask,   e.irq_mask,        e.irq_mask,
        e.irq_mask, 1,      e.buffer, e.buffer & e.mask, e.buffer & e.irq_mask};
    *val = words[off / 4];
    return Acc::kOk;
  }
  switch (off) {
    case kReg_EU_DEMUX_WAIT:
      return wait_events(a, false, cause_of_mask(), false, val);
    case kReg_EU_DEMUX_WAIT_CLR:
      return wait_events(a, true, cause_of_mask(), false, val);
    case kReg_EU_DEMUX_DISPATCH_FIFO: {  // pop
      uint32_t me = 1u << c.id;
      for (FifoEntry& f : fifo_) {
        if (f.pending & me) {
          f.pending &= ~me;
          *val = f.value;
          while (!fifo_.empty() && fifo_.front().pending == 0) fifo_.pop_front();
          return Acc::kOk;
        }
      }
      host_.sleep(c, Wait::kFifo, kStallEventWait, 0, *a.cyc);
      return Acc::kSleep;
    }
    case kReg_EU_DEMUX_DISPATCH_TEAM:
      *val = team_config_;
      return Acc::kOk;
    default:
      break;
  }
  if (off >= kMutex0 && off < kMutex0 + 4 * kMutexes) {  // mutex lock
    uint32_t m = (off - kMutex0) / 4;
    if (!mutex_locked_[m]) {
      mutex_locked_[m] = true;
      *val = 0;
      return Acc::kOk;
    }
    host_.sleep(c, Wait::kMutex, kStallEventWait, m, *a.cyc);
    return Acc::kSleep;
  }
  if (off >= kSwEvent0 && off < kSwEvent0 + 4 * kSwEvents) return *val = 0, Acc::kOk;
  if (off >= kBarrier0 && off < kBarrier0 + kBarrierSize * kBarriers) {
    int b = static_cast<int>((off - kBarrier0) / kBarrierSize);
    Barrier& br = barriers_[b];
    switch (off & 0x1f) {
      case 0x00:
        *val = br.participants;
        return Acc::kOk;
      case 0x04:
        *val = br.arrived;
        return Acc::kOk;
      case 0x0C:
        *val = br.target;
        return Acc::kOk;
      case 0x14:
        barrier_arrive(b, 1u << c.id, tick);
        *val = 0;
        return Acc::kOk;
      case 0x18:
      case 0x1C: {
        bool done = barrier_arrive(b, 1u << c.id, tick);
        return wait_events(a, (off & 0x1f) == 0x1C, kStallBarrierWait, done, val);
      }
      default:
        *val = 0;
        return Acc::kOk;
    }
  }
  return Acc::kNoReg;
}

Acc EventUnit::write(Access& a, uint32_t view, uint32_t off, uint32_t val) {
  if (view == kEuViewGlobal && off >= kSwEvent0 && off < kSwEvent0 + 4 * kSwEvents) {
    // The global view's software events (how the FC wakes cluster cores): event e on the
    // cores in the written mask.
    raise(val & 0xff, 1u << ((off - kSwEvent0) / 4), a.tick());
    return Acc::kOk;
  }
  if (view == kEuViewGlobal) return global_view(a);
  Core& c = a.core;
  PerCore& e = eu_[c.id];
  uint64_t tick = a.tick();
  if (off < 0x18) {  // mask and interrupt mask: write, clear bits, set bits
    uint32_t& m = off < 0x0C ? e.mask : e.irq_mask;
    const uint32_t how = (off / 4) % 3;
    m = how == 0 ? val : how == 1 ? (m & ~val) : (m | val);
    return Acc::kOk;
  }
  switch (off) {
    case kReg_EU_DEMUX_BUFFER_CLR:
      e.buffer &= ~val;
      return Acc::kOk;
    case kReg_EU_DEMUX_DISPATCH_FIFO: {  // push: every team member but the pusher reads it once
      uint32_t pending = team_config_ & ~(1u << c.id) & 0xff;
      if (!pending) return Acc::kOk;
      if (fifo_.size() >= kFifoDepth) {
        host_.fault(c, StopReason::kDeviceError, "dispatch FIFO overflow (8 entries)");
        return Acc::kFault;
      }
      fifo_.push_back({val, pending});
      for (int i = 0; i < kClusterCores; ++i) {
        if (!((pending >> i) & 1)) continue;
        eu_[i].buffer |= kEvDispatch;
        Core& w = host_.core(i);
        if (w.state == CoreState::kSleeping && w.wait == Wait::kFifo) {
          fifo_.back().pending &= ~(1u << i);
          host_.wake(w, tick, val);
        } else {
          check_wake(i, tick);
        }
      }
      while (!fifo_.empty() && fifo_.front().pending == 0) fifo_.pop_front();
      return Acc::kOk;
    }
    case kReg_EU_DEMUX_DISPATCH_TEAM:
      team_config_ = val & 0xff;
      return Acc::kOk;
    default:
      break;
  }
  if (off >= kMutex0 &&
      off < kMutex0 + 4 * kMutexes) {  // mutex unlock: hand over to the lowest waiting core
    uint32_t m = (off - kMutex0) / 4;
    for (int i = 0; i < kClusterCores; ++i) {
      Core& w = host_.core(i);
      if (w.state == CoreState::kSleeping && w.wait == Wait::kMutex && w.wait_arg == m) {
        eu_[i].buffer |= kEvMutex;
        host_.wake(w, tick, 0);
        return Acc::kOk;
      }
    }
    mutex_locked_[m] = false;
    return Acc::kOk;
  }
  if (off >= kSwEvent0 &&
      off < kSwEvent0 + 4 * kSwEvents) {  // software event e to the cores in val
    raise(val & 0xff, 1u << ((off - kSwEvent0) / 4), tick);
    return Acc::kOk;
  }
  if (off >= kBarrier0 && off < kBarrier0 + kBarrierSize * kBarriers) {
    int b = static_cast<int>((off - kBarrier0) / kBarrierSize);
    Barrier& br = barriers_[b];
    switch (off & 0x1f) {
      case 0x00:
        br.participants = val & 0xff;
        return Acc::kOk;
      case 0x0C:
        br.target = val & 0xff;
        return Acc::kOk;
      case 0x10:
        barrier_arrive(b, val & 0xff, tick);
        return Acc::kOk;
      case 0x14:
        barrier_arrive(b, 1u << c.id, tick);
        return Acc::kOk;
      default:
        return Acc::kOk;
    }
  }
  return Acc::kNoReg;
}

std::unique_ptr<Device> make_event_unit(const DeviceEnv& env) {
  return std::make_unique<EventUnit>(env);
}

}  // namespace gap8emu
