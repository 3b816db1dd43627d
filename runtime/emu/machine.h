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

// The scheduler's order (run_ahead): key[0..n) sorted ascending; key[0] leaves and k
// enters, without a data-dependent branch: r[i] = min(key[i + 1], max(key[i], k)), with
// key[0] taken as below every key and key[n] as above.
inline void replace_first_key(uint64_t* key, int n, uint64_t k) {
  uint64_t lo = 0;
  for (int i = 0; i < n; ++i) {
    const uint64_t hi = i + 1 < n ? key[i + 1] : UINT64_MAX;
    const uint64_t m = lo > k ? lo : k;
    lo = hi;
    key[i] = hi < m ? hi : m;
  }
}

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
  void raise_fc(uint32_t bits, uint64_t tick) override;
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
  bool fetch_ahead(Core& c, uint32_t pc, uint32_t len, uint32_t wlo, uint32_t wsize,
                   uint64_t* stall);
  bool wide_insn_at(const Core& c, uint32_t a) const;
  const Icache* fetch_cache(const Core& c) const;
  // Runs c's instructions that start before cycle `limit` in order, then, up to
  // `ahead_limit`, its private ones (none when ahead_limit <= limit).
  void run_core(Core& c, uint64_t limit, uint64_t ahead_limit);
  void run_lockstep(uint64_t time_limit);
  void run_ahead(uint64_t time_limit);
  // A stop at (tick, core `who`, -1 for a device event): the cores that ran ahead of it go
  // back to their checkpoint and run again up to it.
  void settle(uint64_t tick, int who);
  bool deadlock_or_limit(int best, uint64_t bt, uint64_t te, uint64_t time_limit);
  void code_write();
  static void on_code_write(void* m) { static_cast<Machine*>(m)->code_write(); }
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
  // FC `wfi`: consumes the pending FC events, or sleeps until one comes.
  void fc_wfi(Core& c, uint64_t cyc);
  std::string asleep_list() const;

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
  bool reorder_ = true;  // pos_ changed for a core other than the one that ran (run_ahead)

  Bus bus_;
  // The devices the cores reach directly (all of them are on the bus too).
  L1Tcdm* l1_ = nullptr;
  Region* l1r_ = nullptr;
  Region* l2r_ = nullptr;
  EventUnit* eu_ = nullptr;
  uint32_t fc_events_ = 0;  // FcEvent bits raised and not yet consumed by a `wfi`
  IcacheCtrl* ic_ = nullptr;
  ConsoleExit* console_ = nullptr;
  File dev_log_;

  // Who acts now: the core whose instruction runs (its cycle written back before any call
  // out of the interpreter), or a device event at event_tick_ (running_ null).
  Core* running_ = nullptr;
  uint64_t event_tick_ = 0;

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
