// A Host for testing one device alone: it records what the device asks (faults, sleeps,
// wakes, posted completions, raised events, trace segments) and offers an L1 and an L2.
#ifndef GAP8EMU_FAKE_HOST_H
#define GAP8EMU_FAKE_HOST_H

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "address_map.h"
#include "device.h"
#include "platform.h"
#include "region.h"

namespace emutest {

class FakeHost : public gap8emu::Host {
 public:
  FakeHost() {
    for (int i = 0; i < gap8emu::kNumCores; ++i) {
      cores[i].id = i;
      cores[i].fc = i == gap8emu::kFc;
      cores[i].period = 1;
    }
    l1.base = gap8emu::kL1Base, l1.size = gap8emu::kL1Size;
    l2.base = gap8emu::kL2Base, l2.size = gap8emu::kL2Size;
    for (gap8emu::Region* r : {&l1, &l2}) r->mem.reset(r->size), r->dec.reset(r->size / 2);
  }
  gap8emu::DeviceEnv env() {
    return gap8emu::DeviceEnv{this, &cfg, gap8emu::find_platform(platform), &tm, clocks};
  }
  // Runs the posted completions in time order.
  void run_events() {
    while (!posted.empty()) {
      auto it = std::min_element(posted.begin(), posted.end(),
                                 [](const Posted& a, const Posted& b) { return a.tick < b.tick; });
      Posted p = *it;
      posted.erase(it);
      now = p.tick;
      p.dev->complete(p.tag);
    }
  }

  void fault(gap8emu::Core& c, gap8emu::StopReason, const std::string& why) override {
    faults.push_back(core_name(c.id) + ": " + why);
    stop = true;
  }
  void exit(gap8emu::Core&, int status) override { exit_status = status, stop = true; }
  bool stopped() const override { return stop; }
  gap8emu::Core& core(int i) override { return cores[i]; }
  void sleep(gap8emu::Core& c, gap8emu::Wait w, int cause, uint32_t arg, uint64_t) override {
    c.state = gap8emu::CoreState::kSleeping;
    c.wait = w, c.wait_cause = static_cast<uint8_t>(cause), c.wait_arg = arg;
  }
  void wake(gap8emu::Core& c, uint64_t tick, uint32_t value) override {
    c.state = gap8emu::CoreState::kRunning;
    c.wait = gap8emu::Wait::kNone;
    woken.push_back({c.id, tick, value});
  }
  void start_core(int i, uint32_t boot, uint64_t tick) override {
    started.push_back({i, tick, boot});
  }
  void post(uint64_t tick, gap8emu::Device* d, uint32_t tag) override {
    posted.push_back({tick, d, tag});
  }
  void raise(uint32_t mask, uint32_t bits, uint64_t tick) override {
    raised.push_back({static_cast<int>(mask), tick, bits});
  }
  void raise_fc(uint32_t bits, uint64_t tick) override {
    raised.push_back({-1, tick, bits});  // mask -1: the FC
  }
  gap8emu::Region* tcdm() override { return &l1; }
  gap8emu::Region* ext_memory(uint32_t addr, uint32_t* off) override {
    if (addr - l2.base >= l2.size) return nullptr;
    *off = addr - l2.base;
    return &l2;
  }
  bool peek(uint32_t addr, void* out, size_t size) const override {
    if (addr - l2.base >= l2.size || size > l2.size - (addr - l2.base)) return false;
    std::memcpy(out, l2.mem.data() + (addr - l2.base), size);
    return true;
  }
  std::string core_name(int i) const override {
    return i == gap8emu::kFc ? "fc" : "cl" + std::to_string(i);
  }
  bool tracing() const override { return false; }
  void trace(int, const char*, uint64_t, uint64_t, const std::string&) override {}
  FILE* device_log() override { return nullptr; }

  // An access of core i at tick t (cores run at one tick per cycle here).
  gap8emu::Access at(int i, uint64_t t) {
    cores[i].cycle = t;
    cyc = 1;
    return gap8emu::Access{cores[i], &cyc, 0};
  }

  struct Posted {
    uint64_t tick;
    gap8emu::Device* dev;
    uint32_t tag;
  };
  struct Event {  // a wake (core, tick, value), a start (core, tick, boot), a raise
    int who;
    uint64_t tick;
    uint32_t value;
  };
  std::string platform = "gap8";
  gap8emu::EmuConfig cfg;
  gap8emu::Timing tm;
  gap8emu::Clocks clocks;
  gap8emu::Core cores[gap8emu::kNumCores];
  gap8emu::Region l1, l2;
  uint64_t cyc = 1, now = 0;
  bool stop = false;
  int exit_status = -1;
  std::vector<std::string> faults;
  std::vector<Posted> posted;
  std::vector<Event> woken, started, raised;
};

// A test with a fake host and one device of type D built on it.
template <typename D>
struct DeviceTest : ::testing::Test {
  FakeHost h;
  D d{h.env()};
};

// The figures a device adds to the statistics.
inline gap8emu::RunStats stats_of(const gap8emu::Device& d) {
  gap8emu::RunStats s;
  d.add_stats(&s);
  return s;
}

}  // namespace emutest

#endif  // GAP8EMU_FAKE_HOST_H
