// The simulated GAP8: the FC and the 8 cluster cores, the scheduler that interleaves them in
// simulated time, and the bus of devices (bus.h, address_map.def) they reach. Internal to
// the emulator (see emulator.h).
#ifndef GAP8EMU_MACHINE_H
#define GAP8EMU_MACHINE_H

#include <cstdint>
#include <cstdio>
#include <queue>
#include <string>
#include <vector>

#include "address_map.h"
#include "bus.h"
#include "core.h"
#include "device.h"
#include "emulator.h"
#include "isa.h"
#include "l1_tcdm.h"
#include "platform.h"
#include "region.h"

namespace gap8emu {

class ConsoleExit;
class EventUnit;
class Icache;
class IcacheCtrl;

class Machine : public Host {
 public:
  explicit Machine(const EmuConfig& cfg);
  bool ok(std::string* err) const;
  // Why the configuration was rejected: kUsageError (an option's value) or kLoadError (a
  // file); kExit when it was not.
  StopReason error_reason() const { return cfg_error_.empty() ? StopReason::kExit : cfg_reason_; }
  bool load_elf(const uint8_t* bytes, size_t size, std::string* err);
  bool load_raw(uint32_t addr, const uint8_t* bytes, size_t size, std::string* err);
  void set_entry(uint32_t pc) { cores_[kFc].pc = pc; }
  RunResult run();

  Core& core(int i) override { return cores_[i]; }
  const Core& core(int i) const { return cores_[i]; }
  bool peek(uint32_t addr, void* out, size_t size) const override;

  // Host: what the devices may ask (device.h).
  void fault(Core& c, StopReason r, const std::string& why) override;
  void exit(Core& c, int status) override;
  bool stopped() const override { return stop_; }
  void sleep(Core& c, Wait w, int cause, uint32_t arg, uint64_t cyc) override;
  void wake(Core& c, uint64_t tick, uint32_t value) override;
  void start_core(int i, uint32_t boot, uint64_t tick) override;
  void post(uint64_t tick, Device* d, uint32_t tag) override {
    events_.push({tick, seq_++, d, tag});
  }
  void raise(uint32_t core_mask, uint32_t bits, uint64_t tick) override;
  Region* tcdm() override { return l1r_; }
  Region* ext_memory(uint32_t addr, uint32_t* off) override;
  std::string core_name(int i) const override { return i == kFc ? "fc" : "cl" + std::to_string(i); }
  bool tracing() const override { return trace_ != nullptr; }
  void trace(int tid, const char* name, uint64_t t0, uint64_t t1, const std::string& args) override;
  FILE* device_log() override { return dev_log_.get(); }

 private:
  // Memories and devices by address (the bus), for the cores.
  Region* region_of(uint32_t addr, uint32_t* off, const Core* c) const;
  bool enter_code(Core& c);
  bool decode_at(Core& c, Decoded* d, uint32_t off);
  // Instruction fetch (fetch.cc): the stall of fetching [pc, pc + len) when it is not in
  // the core's fetch buffer, which it then refills; the cache the core's code goes through
  // (null: none); whether a 32-bit instruction is at a.
  // Lines in [wlo, wlo + wsize) need no fetch (the buffer, or lines seen to hit).
  uint64_t fetch_stall(Core& c, uint32_t pc, uint32_t len, uint32_t wlo, uint32_t wsize);
  bool wide_insn_at(const Core& c, uint32_t a) const;
  const Icache* fetch_cache(const Core& c) const;
  void run_core(Core& c, uint64_t limit_cycle);
  Acc slow_load(Core& c, uint32_t addr, uint32_t size, uint32_t* val, uint64_t* cyc, bool elw);
  Acc slow_store(Core& c, uint32_t addr, uint32_t size, uint32_t val, uint64_t* cyc);
  Acc slow_access(Core& c, uint32_t addr, uint32_t size, uint32_t* val, bool store, uint64_t* cyc);
  Acc device_access(Core& c, const Segment* s, uint32_t addr, uint32_t* val, bool store,
                    uint64_t* cyc);
  void add_stall(Core& c, uint64_t* cyc, uint64_t n, int cause) {
    *cyc += n;
    c.stall[cause] += n;
  }
  uint64_t l1_bank_wait(unsigned b, uint64_t t) { return l1_->bank_wait(b, t); }
  bool csr_access(Core& c, uint32_t csr, uint32_t op, uint32_t src, bool write, uint32_t* old);
  uint32_t perf_event(const Core& c, int n) const;
  void perf_fold(Core& c);
  void perf_commit(Core& c);
  bool ecall(Core& c);

  uint64_t cycle_at(const Core& c, uint64_t tick) const { return (tick + c.period - 1) / c.period; }

  // Device completions in simulated time.
  struct Ev {
    uint64_t tick, seq;
    Device* dev;
    uint32_t tag;
    bool operator>(const Ev& o) const { return tick != o.tick ? tick > o.tick : seq > o.seq; }
  };

  void set_error(StopReason why, const std::string& err);
  bool open_outputs(std::string* err);
  void trace_busy_end(Core& c, uint64_t tick);
  void itrace(const Core& c, const Decoded& d);
  void collect_stats(RunResult* r);
  CoreStats core_stats(const Core& c) const;

  EmuConfig cfg_;
  const Platform* plat_ = nullptr;
  Timing tm_;
  std::string cfg_error_;
  StopReason cfg_reason_ = StopReason::kExit;
  Clocks clk_;
  Core cores_[kNumCores];
  // Scheduler: tick of the next instruction of each running core, UINT64_MAX for the
  // others; kept by start_core(), sleep(), wake() and after run_core().
  uint64_t pos_[kNumCores];

  Bus bus_;
  // The devices the cores reach directly (all of them are on the bus too).
  L1Tcdm* l1_ = nullptr;
  Region* l1r_ = nullptr;
  Region* l2r_ = nullptr;
  EventUnit* eu_ = nullptr;
  IcacheCtrl* ic_ = nullptr;
  ConsoleExit* console_ = nullptr;
  File dev_log_;

  // Stop state.
  bool stop_ = false;
  RunResult result_;
  uint64_t end_tick_ = 0;

  std::priority_queue<Ev, std::vector<Ev>, std::greater<Ev>> events_;
  uint64_t seq_ = 0;

  // Outputs of the run, opened with the configuration.
  File trace_;
  bool trace_first_ = true;
  uint64_t trace_events_ = 0;
  File itrace_;
  File stats_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_MACHINE_H
