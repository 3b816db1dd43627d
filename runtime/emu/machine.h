// The simulated GAP8: memories, the FC and the 8 cluster cores, the devices, the scheduler
// that interleaves cores in simulated time. Internal to the emulator (see emulator.h).
#ifndef GAP8EMU_MACHINE_H
#define GAP8EMU_MACHINE_H

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <queue>
#include <string>
#include <vector>

#include "emulator.h"
#include "isa.h"
#include "platform.h"
#include "spi.h"

namespace gap8emu {

constexpr int kClusterCores = 8;
constexpr int kFc = 8;  // index of the FC in Machine::cores_
constexpr int kNumCores = 9;

constexpr uint32_t kL2Base = 0x1C000000, kL2Size = 512 * 1024;
constexpr uint32_t kL1Base = 0x10000000, kL1Size = 64 * 1024;
constexpr uint32_t kL1TasBase = 0x10100000;
constexpr uint32_t kFcMemBase = 0x1B000000, kFcMemSize = 16 * 1024;
constexpr uint32_t kClPeriph = 0x10200000;
constexpr uint32_t kSocPeriph = 0x1A100000;
constexpr uint32_t kDebugBase = 0x1A1F0000;
constexpr uint32_t kL3Size = 8 * 1024 * 1024;

// Timing parameters not in the RI5CY pipeline table. The measured ones come from GAP8.md;
// the others are assumptions, listed in docs/emulator.md.
struct Timing {
  uint32_t branch_taken = 3, branch_taken_unaligned = 4, jal = 2, jalr = 2, jalr_dep = 1;
  uint32_t mulh = 5, div_base = 3, csr = 4;
  uint32_t cl_l2 = 16;          // cluster core -> L2 / FC memory (measured)
  uint32_t fc_l2 = 6;           // FC -> L2 (GAP8.md)
  uint32_t fc_l1 = 16;          // FC -> cluster L1 (assumed: crosses into the cluster)
  uint32_t cl_periph = 1;       // cluster core -> cluster peripherals
  uint32_t fc_cl_periph = 16;   // FC -> cluster peripherals (assumed)
  uint32_t cl_soc_periph = 16;  // cluster core -> SoC peripherals (assumed)
  uint32_t fc_soc_periph = 2;   // FC -> SoC peripherals (assumed)
  uint32_t wake = 8;            // event-unit wake-up after the event (measured ~8)
  // Cluster DMA, fitted to the measured transfers of GAP8.md (cluster cycles).
  double dma_setup = 73.571;     // 256 B in 105, 16 KB in 2085
  double dma_in_bpc = 8.14545;   // L2 -> L1 bytes per cycle
  double dma_out_bpc = 7.88671;  // L1 -> L2 bytes per cycle (16 KB in 2151)
  double dma_line = 0.0759;      // per 2D line (8 KB in 64 B lines: 1089)
  // uDMA HyperBus (FC cycles + bytes at the bus bandwidth).
  uint32_t udma_setup = 72, udma_cmd_bytes = 6;
};

// A zero-filled array from calloc: large memories cost nothing until touched.
template <typename T>
class ZeroBuf {
 public:
  void reset(size_t n) {
    p_.reset(n ? static_cast<T*>(std::calloc(n, sizeof(T))) : nullptr);
    n_ = p_ ? n : 0;
  }
  T* data() { return p_.get(); }
  const T* data() const { return p_.get(); }
  size_t size() const { return n_; }
  T& operator[](size_t i) { return p_.get()[i]; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> p_;
  size_t n_ = 0;
};

struct Region {
  uint32_t base = 0, size = 0;
  ZeroBuf<uint8_t> mem;
  ZeroBuf<Decoded> dec;                        // one per halfword
  uint32_t code_lo = 0xffffffff, code_hi = 0;  // decoded offsets, for invalidation
  void invalidate(uint32_t off, uint32_t len) {
    if (off >= code_hi || off + len + 2 <= code_lo) return;
    uint32_t a = off >= 2 ? (off - 2) >> 1 : 0;
    uint32_t b = (off + len - 1) >> 1;
    for (uint32_t i = a; i <= b && i < dec.size(); ++i) dec[i].op = OP_INVALID;
  }
};

enum class CoreState : uint8_t { kOff, kRunning, kSleeping };

enum class Wait : uint8_t { kNone, kEvent, kEventClear, kFifo, kMutex, kDmaAlloc };

struct Core {
  uint32_t x[32] = {};
  uint32_t pc = 0;
  uint64_t cycle = 0;   // local cycles in the core's clock domain
  uint64_t period = 1;  // ticks per cycle
  int id = 0;           // 0..7 cluster, 8 FC
  bool fc = false;
  uint32_t hartid = 0;
  CoreState state = CoreState::kOff;
  bool started = false;
  bool yield = false;  // leave the run loop after this instruction
  // Fetch window: the region the PC is in, seen at guest address fbase.
  uint32_t fbase = 0, fsize = 0;
  Region* freg = nullptr;
  // Pipeline state for the timing model.
  uint32_t load_mask = 0;  // register written by the previous instruction if it was a load
  uint8_t last_rd = 0;     // register written by the previous instruction (x0: none)
  // Hardware loops.
  uint32_t lp_start[2] = {}, lp_end[2] = {}, lp_count[2] = {};
  bool hwl = false;  // any loop count non-zero
  // CSRs.
  uint32_t mstatus = 0, mtvec = 0, mepc = 0, mcause = 0, mscratch = 0, mtval = 0, mie = 0;
  uint32_t pcer = 0, pcmr = 0;
  uint64_t pc_base[32] = {}, pc_snap[32] = {};
  uint32_t stack_limit = 0;
  // Statistics.
  uint64_t instret = 0, sleep_cycles = 0;
  uint64_t stall[kNumStallCauses] = {};
  uint64_t loads = 0, stores = 0, branches = 0, taken = 0, jumps = 0, compressed = 0, elw = 0;
  uint64_t ext_loads = 0, ext_stores = 0, ext_load_cyc = 0, ext_store_cyc = 0, tcdm_cont = 0;
  // Sleeping.
  Wait wait = Wait::kNone;
  uint8_t wait_rd = 0;
  uint8_t wait_cause = kStallEventWait;
  uint32_t wait_arg = 0;
  uint64_t sleep_start = 0;
  // Timeline trace: start tick of the current busy segment.
  uint64_t seg_start = 0;
  // Regions open on this core: id -> snapshot taken at begin.
  struct Snap {
    uint64_t cycle, instret, stall[kNumStallCauses], loads, stores, branches, taken, jumps,
        compressed;
  };
  std::map<uint32_t, Snap> open_regions;
};

// Result of a memory access from a core.
enum class Acc : uint8_t { kOk, kFault, kSleep };

class Machine {
 public:
  explicit Machine(const EmuConfig& cfg);
  bool ok(std::string* err) const;
  bool load_elf(const uint8_t* bytes, size_t size, std::string* err);
  bool load_raw(uint32_t addr, const uint8_t* bytes, size_t size, std::string* err);
  void set_entry(uint32_t pc) { cores_[kFc].pc = pc; }
  RunResult run();

  Core& core(int i) { return cores_[i]; }
  const Core& core(int i) const { return cores_[i]; }
  bool peek(uint32_t addr, void* out, size_t size) const;

  // --- used by exec.cc and the devices ---
  void run_core(Core& c, uint64_t limit_cycle);
  Acc load(Core& c, uint32_t addr, uint32_t size, uint32_t* val, uint64_t* cyc, bool elw);
  Acc store(Core& c, uint32_t addr, uint32_t size, uint32_t val, uint64_t* cyc);
  bool csr_access(Core& c, uint32_t csr, uint32_t op, uint32_t src, bool write, uint32_t* old);
  void fault(Core& c, StopReason r, const std::string& why);
  void guest_exit(Core& c, int status);
  bool ecall(Core& c);
  uint64_t now_tick(const Core& c, uint64_t cyc) const { return (c.cycle + cyc - 1) * c.period; }
  std::string core_name(int i) const { return i == kFc ? "fc" : "cl" + std::to_string(i); }

 private:
  friend class Emulator;
  // Memory map.
  Region* region_of(uint32_t addr, uint32_t* off, const Core* c);
  const Region* region_of_const(uint32_t addr, uint32_t* off) const;
  bool enter_code(Core& c);
  bool decode_at(Core& c, Decoded* d, uint32_t off);
  Acc slow_load(Core& c, uint32_t addr, uint32_t size, uint32_t* val, uint64_t* cyc, bool elw);
  Acc slow_store(Core& c, uint32_t addr, uint32_t size, uint32_t val, uint64_t* cyc);
  Acc periph_read(Core& c, uint32_t addr, uint32_t* val, uint64_t* cyc, bool* known);
  Acc periph_write(Core& c, uint32_t addr, uint32_t val, uint64_t* cyc, bool* known);
  void add_stall(Core& c, uint64_t* cyc, uint64_t n, int cause) {
    *cyc += n;
    c.stall[cause] += n;
  }
  uint32_t perf_event(const Core& c, int n) const;
  void perf_fold(Core& c);

  // Scheduler and sleeping.
  void sleep(Core& c, Wait w, uint8_t rd, int cause, uint32_t arg, uint64_t cyc);
  void wake(Core& c, uint64_t tick, uint32_t value);
  void start_core(int i, uint32_t boot, uint64_t tick);
  uint64_t cycle_at(const Core& c, uint64_t tick) const { return (tick + c.period - 1) / c.period; }

  // Event unit (event_unit.cc).
  Acc eu_read(Core& c, uint32_t off, uint32_t* val, uint64_t* cyc, bool* known);
  Acc eu_write(Core& c, uint32_t off, uint32_t val, uint64_t* cyc, bool* known);
  void eu_raise(uint32_t core_mask, uint32_t bits, uint64_t tick);
  void eu_check_wake(int core, uint64_t tick);
  bool barrier_arrive(int b, uint32_t mask, uint64_t tick);

  // Cluster DMA (dma.cc).
  Acc dma_read(Core& c, bool shared, uint32_t off, uint32_t* val, uint64_t* cyc, bool* known);
  Acc dma_write(Core& c, bool shared, uint32_t off, uint32_t val, uint64_t* cyc, bool* known);
  void dma_issue(Core& c, bool shared, uint64_t* cyc);
  void dma_complete(uint32_t idx);
  int dma_alloc_tid();

  // uDMA (udma.cc).
  Acc udma_read(Core& c, uint32_t off, uint32_t* val, bool* known);
  Acc udma_write(Core& c, uint32_t off, uint32_t val, bool* known);
  void udma_complete(uint32_t idx);

  // Camera and SPI (camera.cc, spi.cc): off is the offset inside the peripheral.
  bool app_devices_init(std::string* err);
  Acc camera_access(Core& c, uint32_t off, bool write, uint32_t* val);
  Acc spi_access(Core& c, uint32_t off, bool write, uint32_t* val);
  void camera_complete(uint32_t serial);
  void spi_complete(uint32_t serial);

  // Debug device, console.
  void debug_write(Core& c, uint32_t off, uint32_t val, uint64_t cyc, uint32_t extra);
  void console_put(uint32_t stream, char ch);
  void flush_console();
  std::string guest_string(uint32_t addr, size_t max) const;

  // Device events in simulated time.
  enum EvKind : uint8_t { kEvDmaDone, kEvUdmaDone, kEvCameraDone, kEvSpiDone };
  struct Ev {
    uint64_t tick, seq;
    EvKind kind;
    uint32_t idx;
    bool operator>(const Ev& o) const { return tick != o.tick ? tick > o.tick : seq > o.seq; }
  };
  void post(uint64_t tick, EvKind k, uint32_t idx) { events_.push({tick, seq_++, k, idx}); }

  // Trace.
  void trace_segment(int tid, const char* name, uint64_t t0, uint64_t t1, const std::string& args);
  void trace_busy_end(Core& c, uint64_t tick);
  void itrace(const Core& c, const Decoded& d);

  void collect_stats(RunResult* r);
  CoreStats core_stats(const Core& c) const;

 public:
  EmuConfig cfg_;
  const Platform* plat_ = nullptr;
  Timing tm_;
  std::string cfg_error_;
  uint64_t ticks_per_sec_ = 1;
  uint64_t fc_period_ = 1, cl_period_ = 1;
  double udma_ticks_per_byte_ = 1;
  Region l2_, l1_, fcmem_;
  ZeroBuf<uint8_t> l3_;
  Core cores_[kNumCores];
  // Scheduler: tick of the next instruction of each running core, UINT64_MAX for the
  // others; kept by start_core(), sleep(), wake() and after run_core().
  uint64_t pos_[kNumCores];
  // TCDM arbitration: each bank serves one access per cycle; l1_bank_free_[b] is the first
  // cycle bank b is free again. Accesses are simulated in time order (equal times in core
  // index order, the arbitration order), so a request waits for every earlier one on its
  // bank: k cores on one bank in one cycle are served over k cycles (GAP8.md: the losers
  // retry next cycle).
  uint64_t l1_bank_free_[16];
  // Claims bank b for an access wanted at cycle t; returns the cycles the access waits.
  uint64_t l1_bank_wait(unsigned b, uint64_t t) {
    const uint64_t w = l1_bank_free_[b] > t ? l1_bank_free_[b] - t : 0;
    l1_bank_free_[b] = t + w + 1;
    return w;
  }
  // The same for an access in the current instruction of c, *cyc cycles into it.
  void l1_bank_access(Core& c, unsigned b, uint64_t* cyc) {
    const uint64_t w = l1_bank_wait(b, c.cycle + *cyc - 1);
    *cyc += w;
    c.stall[kStallBankConflict] += w;
    c.tcdm_cont += w;
  }

  // Stop state.
  bool stop_ = false;
  RunResult result_;
  uint64_t end_tick_ = 0;

  std::priority_queue<Ev, std::vector<Ev>, std::greater<Ev>> events_;
  uint64_t seq_ = 0;

  // Cluster control and timer.
  uint32_t boot_addr_[kClusterCores] = {};
  uint32_t fetch_en_ = 0;
  uint32_t timer_cfg_ = 0;
  uint64_t timer_held_ = 0, timer_start_tick_ = 0;
  std::map<uint32_t, uint32_t> stub_regs_;  // plain read/write registers of stub devices

  // Event unit.
  struct EuCore {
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

  // Cluster DMA.
  struct DmaCmd {
    int words = 0;
    uint32_t w[5] = {};
    int tid = -1;
  } dma_cmd_[kClusterCores][2];
  std::vector<int> dma_pending_tid_[kClusterCores];  // allocated by a CMD read, not yet used
  uint32_t dma_allocated_ = 0;
  uint64_t dma_tid_done_[16] = {};
  struct DmaXfer {
    int tid, core;
    bool shared, to_l1, two_d, event;
    uint32_t len, l1, ext, stride, line;
    uint64_t issue, done;
  };
  std::map<uint32_t, DmaXfer> dma_xfers_;  // in flight, by serial number
  uint32_t dma_serial_ = 0;
  uint64_t dma_engine_free_ = 0;
  uint64_t dma_count_ = 0, dma_bytes_ = 0;

  // uDMA HyperBus.
  uint32_t udma_regs_[64] = {};  // 0x1A102180 .. 0x1A10227F
  struct UdmaXfer {
    int ch;  // 0 RX (L3 -> L2), 1 TX
    uint32_t l2, l3, size;
    uint64_t done;
    bool cancelled;
  };
  std::map<uint32_t, UdmaXfer> udma_xfers_;  // queued or in flight, by serial number
  uint32_t udma_serial_ = 0;
  uint64_t udma_bus_free_ = 0;
  uint64_t udma_count_ = 0, udma_bytes_ = 0;

  // Camera, SPI and their event log.
  CameraState cam_;
  SpiState spi_;
  File dev_log_;

  // Console.
  std::map<uint32_t, std::string> console_lines_;
  std::string console_;

  // Regions.
  struct RegionRec {
    std::string name;
    int active = 0;
    uint64_t start_tick = 0, wall_ticks = 0, count = 0;
    std::map<int, CoreStats> cores;
  };
  std::map<uint32_t, RegionRec> regions_;
  uint32_t region_name_ptr_ = 0;

  // Trace output.
  FILE* trace_ = nullptr;
  bool trace_first_ = true;
  uint64_t trace_events_ = 0;
  FILE* itrace_ = nullptr;
};

}  // namespace gap8emu

#endif  // GAP8EMU_MACHINE_H
