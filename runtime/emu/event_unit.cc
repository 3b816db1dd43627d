// The cluster event unit (v3), per-core demux view at 0x10204000: event masks and buffer,
// sleeping reads, dispatch FIFO, team config, mutexes, software events, hardware barriers.
#include "machine.h"

namespace gap8emu {
namespace {

constexpr uint32_t kEvBarrier = 1u << 16;
constexpr uint32_t kEvMutex = 1u << 17;
constexpr uint32_t kEvDispatch = 1u << 18;
constexpr uint32_t kDmaEvents = (1u << 8) | (1u << 9) | (1u << 22);
constexpr size_t kFifoDepth = 8;

}  // namespace

void Machine::eu_raise(uint32_t core_mask, uint32_t bits, uint64_t tick) {
  for (int i = 0; i < kClusterCores; ++i) {
    if (!((core_mask >> i) & 1)) continue;
    eu_[i].buffer |= bits;
    eu_check_wake(i, tick);
  }
}

void Machine::eu_check_wake(int i, uint64_t tick) {
  Core& c = cores_[i];
  if (c.state != CoreState::kSleeping) return;
  if (c.wait != Wait::kEvent && c.wait != Wait::kEventClear) return;
  uint32_t v = eu_[i].buffer & eu_[i].mask;
  if (!v) return;
  if (c.wait == Wait::kEventClear) eu_[i].buffer &= ~v;
  wake(c, tick, v);
}

// Marks the cores of `mask` arrived; returns true if that completed the barrier.
bool Machine::barrier_arrive(int b, uint32_t mask, uint64_t tick) {
  Barrier& br = barriers_[b];
  br.arrived |= mask;
  if (br.participants == 0 || (br.arrived & br.participants) != br.participants) return false;
  br.arrived = 0;
  eu_raise(br.target, kEvBarrier, tick);
  return true;
}

Acc Machine::eu_read(Core& c, uint32_t off, uint32_t* val, uint64_t* cyc, bool* known) {
  EuCore& e = eu_[c.id];
  uint64_t tick = now_tick(c, *cyc);
  auto wait_events = [&](bool clear, int cause, bool self_completed) {
    uint32_t v = e.buffer & e.mask;
    if (v) {
      if (clear) e.buffer &= ~v;
      *val = v;
      // The core that completes a barrier sleeps and wakes like the others.
      if (self_completed) add_stall(c, cyc, tm_.wake, cause);
      return Acc::kOk;
    }
    sleep(c, clear ? Wait::kEventClear : Wait::kEvent, 0, cause, 0, *cyc);
    return Acc::kSleep;
  };
  auto cause_of_mask = [&]() {
    return (e.mask & ~kDmaEvents) == 0 && e.mask ? kStallDmaWait : kStallEventWait;
  };
  switch (off) {
    case 0x00:
    case 0x04:
    case 0x08:
      *val = e.mask;
      return Acc::kOk;
    case 0x0C:
    case 0x10:
    case 0x14:
      *val = e.irq_mask;
      return Acc::kOk;
    case 0x18:
      *val = 1;
      return Acc::kOk;
    case 0x1C:
      *val = e.buffer;
      return Acc::kOk;
    case 0x20:
      *val = e.buffer & e.mask;
      return Acc::kOk;
    case 0x24:
      *val = e.buffer & e.irq_mask;
      return Acc::kOk;
    case 0x38:
      return wait_events(false, cause_of_mask(), false);
    case 0x3C:
      return wait_events(true, cause_of_mask(), false);
    case 0x80: {  // dispatch FIFO pop
      uint32_t me = 1u << c.id;
      for (FifoEntry& f : fifo_) {
        if (f.pending & me) {
          f.pending &= ~me;
          *val = f.value;
          while (!fifo_.empty() && fifo_.front().pending == 0) fifo_.pop_front();
          return Acc::kOk;
        }
      }
      sleep(c, Wait::kFifo, 0, kStallEventWait, 0, *cyc);
      return Acc::kSleep;
    }
    case 0x84:
      *val = team_config_;
      return Acc::kOk;
    default:
      break;
  }
  if (off >= 0xC0 && off < 0xE0) {  // mutex lock
    uint32_t m = (off - 0xC0) / 4;
    if (!mutex_locked_[m]) {
      mutex_locked_[m] = true;
      *val = 0;
      return Acc::kOk;
    }
    sleep(c, Wait::kMutex, 0, kStallEventWait, m, *cyc);
    return Acc::kSleep;
  }
  if (off >= 0x100 && off < 0x120) return *val = 0, Acc::kOk;
  if (off >= 0x200 && off < 0x400) {
    int b = static_cast<int>((off - 0x200) / 0x20);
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
        return wait_events((off & 0x1f) == 0x1C, kStallBarrierWait, done);
      }
      default:
        *val = 0;
        return Acc::kOk;
    }
  }
  *known = false;
  return Acc::kFault;
}

Acc Machine::eu_write(Core& c, uint32_t off, uint32_t val, uint64_t* cyc, bool* known) {
  EuCore& e = eu_[c.id];
  uint64_t tick = now_tick(c, *cyc);
  switch (off) {
    case 0x00:
      e.mask = val;
      return Acc::kOk;
    case 0x04:
      e.mask &= ~val;
      return Acc::kOk;
    case 0x08:
      e.mask |= val;
      return Acc::kOk;
    case 0x0C:
      e.irq_mask = val;
      return Acc::kOk;
    case 0x10:
      e.irq_mask &= ~val;
      return Acc::kOk;
    case 0x14:
      e.irq_mask |= val;
      return Acc::kOk;
    case 0x28:
      e.buffer &= ~val;
      return Acc::kOk;
    case 0x80: {  // dispatch FIFO push: every team member except the pusher reads it once
      uint32_t pending = team_config_ & ~(1u << c.id) & 0xff;
      if (!pending) return Acc::kOk;
      if (fifo_.size() >= kFifoDepth) {
        fault(c, StopReason::kDeviceError, "dispatch FIFO overflow (8 entries)");
        return Acc::kFault;
      }
      fifo_.push_back({val, pending});
      for (int i = 0; i < kClusterCores; ++i) {
        if (!((pending >> i) & 1)) continue;
        eu_[i].buffer |= kEvDispatch;
        Core& w = cores_[i];
        if (w.state == CoreState::kSleeping && w.wait == Wait::kFifo) {
          fifo_.back().pending &= ~(1u << i);
          wake(w, tick, val);
        } else {
          eu_check_wake(i, tick);
        }
      }
      while (!fifo_.empty() && fifo_.front().pending == 0) fifo_.pop_front();
      return Acc::kOk;
    }
    case 0x84:
      team_config_ = val & 0xff;
      return Acc::kOk;
    default:
      break;
  }
  if (off >= 0xC0 && off < 0xE0) {  // mutex unlock: hand over to the lowest waiting core
    uint32_t m = (off - 0xC0) / 4;
    for (int i = 0; i < kClusterCores; ++i) {
      Core& w = cores_[i];
      if (w.state == CoreState::kSleeping && w.wait == Wait::kMutex && w.wait_arg == m) {
        eu_[i].buffer |= kEvMutex;
        wake(w, tick, 0);
        return Acc::kOk;
      }
    }
    mutex_locked_[m] = false;
    return Acc::kOk;
  }
  if (off >= 0x100 && off < 0x120) {  // software event e to the cores in val
    eu_raise(val & 0xff, 1u << ((off - 0x100) / 4), tick);
    return Acc::kOk;
  }
  if (off >= 0x200 && off < 0x400) {
    int b = static_cast<int>((off - 0x200) / 0x20);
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
  *known = false;
  return Acc::kFault;
}

}  // namespace gap8emu
