// A core's architectural and timing state as the scheduler, the interpreter and the devices
// see it, and the timing parameters of the machine. Internal to the emulator.
#ifndef GAP8EMU_CORE_H
#define GAP8EMU_CORE_H

#include <cstdint>
#include <map>

#include "emulator.h"

namespace gap8emu {

constexpr int kClusterCores = 8;
constexpr int kFc = 8;  // index of the FC in Machine::cores_
constexpr int kNumCores = 9;
constexpr uint32_t kNoFetchLine = 0xffffffffu;  // Core::fline when the buffer is empty

class Icache;
struct Region;

// Timing parameters not in the RI5CY pipeline table. The measured ones come from GAP8.md;
// the others are assumptions, listed in docs/emulator.md.
struct Timing {
  uint32_t branch_taken = 3, jal = 2, jalr = 2, jalr_dep = 1;
  uint32_t straddle = 1;  // a taken branch or jump to a 32-bit instruction at 2 mod 4
  uint32_t mulh = 5, div_base = 3, csr = 4;
  uint32_t cl_l2 = 16;          // cluster core -> L2 / FC memory (measured)
  uint32_t fc_l2 = 6;           // FC -> L2 (GAP8.md)
  uint32_t fc_l1 = 16;          // FC -> cluster L1 (assumed: crosses into the cluster)
  uint32_t cl_periph = 1;       // cluster core -> cluster peripherals
  uint32_t fc_cl_periph = 16;   // FC -> cluster peripherals (assumed)
  uint32_t cl_soc_periph = 16;  // cluster core -> SoC peripherals (assumed)
  uint32_t fc_soc_periph = 2;   // FC -> SoC peripherals (assumed)
  uint32_t wake = 8;            // event-unit wake-up after the event (measured ~8)
  // Cluster DMA (cluster cycles), from the measured transfers of GAP8.md (256 B in 105, 16 KB
  // in 2085, L1->L2 16 KB in 2151, 2D 8 KB in 64 B lines in 1089). Each measurement holds the
  // issuing and polling code, which the emulator simulates itself: on the virtual platform
  // the engine takes 78 of the 105 cycles for 256 B (issue 16), so 27 are the code, taken
  // off every measurement. The slope is the difference of the two L2->L1 transfers.
  double dma_in_bpc = (16384.0 - 256.0) / (2085.0 - 105.0);                     // 8.145 B/cycle
  double dma_setup = 78.0 - 256.0 / dma_in_bpc;                                 // 46.57
  double dma_out_bpc = 16384.0 / (2151.0 - 27.0 - dma_setup);                   // 7.887 B/cycle
  double dma_line = (1089.0 - 27.0 - dma_setup - 8192.0 / dma_in_bpc) / 128.0;  // 0.0759
  // Instruction cache refill (GAP8.md: a cold pass costs about 20 cycles more per 16-byte
  // line): the L2 latency of the first word (cluster 16, measured; FC 6), the line's three
  // other words one per cycle, one cycle to write the line and replay the lookup.
  uint32_t icache_refill_cl = 16 + 3 + 1, icache_refill_fc = 6 + 3 + 1;
  // uDMA HyperBus (FC cycles + bytes at the bus bandwidth).
  uint32_t udma_setup = 72, udma_cmd_bytes = 6;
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
  const Icache* fcache = nullptr;  // the instruction cache code in the window goes through
  // Fetch buffer: the bytes [fline, fline + fspan) need no fetch (the last 16-byte line
  // fetched from the instruction cache; the whole window where fetch costs nothing).
  uint32_t fline = kNoFetchLine, fspan = 16;
  // The run of lines around it that hit while the cache was at epoch wep (exec.cc).
  uint32_t wlo = kNoFetchLine, wsize = 16;
  bool wext = false;
  uint64_t wep = ~0ull;
  // Pipeline state for the timing model.
  uint32_t load_mask = 0;  // register written by the previous instruction if it was a load
  uint8_t last_rd = 0;     // register written by the previous instruction (x0: none)
  // Hardware loops.
  uint32_t lp_start[2] = {}, lp_end[2] = {}, lp_count[2] = {};
  bool hwl = false;  // any loop count non-zero
  // CSRs.
  uint32_t mstatus = 0, mtvec = 0, mepc = 0, mcause = 0, mscratch = 0, mtval = 0, mie = 0;
  uint32_t pcer = 0, pcmr = 0;
  uint32_t perf_next[2] = {};  // PCER, PCMR after this instruction, when perf_pending
  bool perf_pending = false;
  uint64_t pc_base[32] = {}, pc_snap[32] = {};
  uint32_t stack_limit = 0;
  // Statistics.
  uint64_t instret = 0, sleep_cycles = 0;
  uint64_t stall[kNumStallCauses] = {};
  uint64_t loads = 0, stores = 0, branches = 0, taken = 0, jumps = 0, compressed = 0, elw = 0;
  uint64_t icache_misses = 0;  // refills this core started (performance event 4)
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
        compressed, icache_misses;
  };
  std::map<uint32_t, Snap> open_regions;
};

}  // namespace gap8emu

#endif  // GAP8EMU_CORE_H
