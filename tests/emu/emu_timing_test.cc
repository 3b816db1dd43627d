// Timing micro-benchmarks (tests/guest/isa/timing_*.c) against the RI5CY timing table and
// the measured figures of GAP8.md. Pipeline cases are exact; cluster cases have a stated
// tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "emu_test_util.h"

using namespace gap8emu;

namespace {

const RegionStats* region(const RunResult& r, const std::string& name) {
  for (const RegionStats& g : r.stats.regions) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

uint64_t core_cycles(const RegionStats* g, const std::string& core) {
  for (const CoreStats& c : g->cores) {
    if (c.name == core) return c.cycles;
  }
  return 0;
}

}  // namespace

TEST(EmuTiming, PipelineTableExact) {
  std::string elf = emutest::guest_elf("timing_core");
  if (elf.empty()) GTEST_SKIP() << "timing_core.elf not built";
  RunResult r = run_elf(elf, EmuConfig());
  ASSERT_EQ(r.exit_code, 0) << r.message;
  // name -> expected cycles of the body on cluster core 0 (data in L1, code in L2, warm in
  // the instruction cache: the guest runs every body twice and marks the second pass).
  const uint64_t br = 3, straddle = 1, jal = 2;  // GAP8.md pipeline table
  const std::map<std::string, uint64_t> want = {
      {"ld_indep", 64},       // 64 loads, no use: 1 each
      {"ld_dep", 96},         // 32 x (load 1 + use stall 1 + addi 1)
      {"br_taken", 32 * br},  // 32 taken branches to aligned 32-bit targets
      {"br_not_taken", 32},   // 1 each
      {"jal", 16 * jal},      // 16 x 2
      {"hwloop", 201},        // lp.setupi 1 + 100 x 2 body, zero overhead
      {"mulh", 80},           // 16 x 5
      {"div_1", 273},         // 8 x (3 + clz(1) = 34) + 1 (li)
      {"div_65536", 144},     // 8 x (3 + clz(0x10000) = 18)
      {"csr", 32},            // 8 x 4
      {"l2_load", 128},       // 8 x 16 (cluster -> L2)
      {"jalr_dep", 32},       // 8 x (auipc 1 + jalr 2 + 1 dependent)
      {"misaligned_l1", 16},  // 8 x 2 transactions
      {"mac_dot", 32},        // 16 x (pv.sdotsp.h 1 + p.mac 1)
      // The branch rule: the extra cycle only for a 32-bit target at 2 mod 4.
      {"br_to_c_0mod4", 16 * (br + 2)},              // branch, both c.nop
      {"br_to_c_2mod4", 16 * (br + 1)},              // branch, the second c.nop
      {"br_to_32_0mod4", 16 * (br + 1)},             // branch, nop
      {"br_to_32_2mod4", 16 * (br + straddle + 2)},  // branch + 1, nop, c.nop
      {"jal_to_c_2mod4", 16 * (jal + 1)},            // jal, c.nop
      {"jal_to_32_2mod4", 16 * (jal + straddle + 2)},
      {"jalr_to_32_2mod4", 8 * (2 + jal + straddle + 2)},  // auipc, nop, jalr + 1, nop, c.nop
  };
  for (const auto& kv : want) {
    const RegionStats* g = region(r, kv.first);
    ASSERT_NE(g, nullptr) << kv.first;
    EXPECT_EQ(g->count, 1u) << kv.first;
    EXPECT_EQ(core_cycles(g, "cl0"), kv.second) << kv.first;
  }
  // The counters count from the instruction after the enabling write: 8 nops, then the first
  // read sees 8 cycles and the second 9 instructions (the first read among them).
  EXPECT_NE(r.console.find("counters: cycles 8 instructions 9\n"), std::string::npos) << r.console;
}

// Cluster DMA, 256 B and 16 KB L2->L1 on the core's channel, polled (timing_core.c,
// DMA_BODY). The engine's figures come from GAP8.md's measured transfers less the 27
// cycles of issuing code on the virtual platform (256 B: 78 of 105 cycles, issue 16).
TEST(EmuTiming, DmaExact) {
  std::string elf = emutest::guest_elf("timing_core");
  if (elf.empty()) GTEST_SKIP() << "timing_core.elf not built";
  EmuConfig cfg;
  RunResult r = run_elf(elf, cfg);
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const double bpc = (16384.0 - 256.0) / (2085.0 - 105.0), setup = 78.0 - 256.0 / bpc;
  // Simulated time is in ticks of 1 / (fc_khz x cl_khz) ms: a cluster cycle is fc_khz ticks.
  const int64_t period = std::llround(cfg.fc_mhz * 1000.0);
  auto ticks = [&](double cycles) { return std::llround(cycles * static_cast<double>(period)); };
  for (uint32_t len : {256u, 16384u}) {
    // The engine's time from the cycle of the store that completes the command.
    const int64_t t = ticks(setup) + ticks(len / bpc);
    const int64_t engine = (t + period - 1) / period;  // the first cycle a poll sees it done
    // lw id, 3 sw, li, sll (1 each); polls of 6 cycles (lw, and + load-use, taken bnez)
    // from 3 cycles after the last sw until one sees the transfer done; the last poll
    // (lw, and, bnez not taken) 4; the sw that frees the id 1.
    const int64_t polls = (engine - 3 + 5) / 6;
    const int64_t want = 6 + 6 * polls + 4 + 1;
    const RegionStats* g = region(r, len == 256 ? "dma_256" : "dma_16k");
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(static_cast<int64_t>(core_cycles(g, "cl0")), want) << len;
  }
  const int64_t e256 = (ticks(setup) + ticks(256 / bpc) + period - 1) / period;
  EXPECT_EQ(e256, 78);  // as on the virtual platform
}

// The instruction caches (timing_icache.c): refill = the L2 latency of the first word (16,
// GAP8.md measured) + the 3 other words of the 16-byte line + 1 to write it = 20 cycles,
// GAP8.md's "about 20 cycles more per line" of a cold pass; one refill at a time.
TEST(EmuTiming, IcacheExact) {
  std::string elf = emutest::guest_elf("timing_icache");
  if (elf.empty()) GTEST_SKIP() << "timing_icache.elf not built";
  RunResult r = run_elf(elf, EmuConfig());
  ASSERT_EQ(r.exit_code, 0) << r.message << r.console;
  const uint64_t refill = 16 + 3 + 1, call = 2, ret = 2;
  auto check = [&](const char* name, int core, uint64_t cycles, uint64_t misses) {
    const RegionStats* g = region(r, name);
    ASSERT_NE(g, nullptr) << name;
    const std::string cn = "cl" + std::to_string(core);
    for (const CoreStats& c : g->cores) {
      if (c.name != cn) continue;
      EXPECT_EQ(c.cycles, cycles) << name << " " << cn;
      EXPECT_EQ(c.icache_misses, misses) << name << " " << cn;
      return;
    }
    ADD_FAILURE() << name << ": no " << cn;
  };
  // A hardware loop of 8 lines (li, lp.setup, 29 addi x 10, ret): cold, every line once;
  // warm, none. The code around the call is warm.
  const uint64_t fit = call + 1 + 1 + 29 * 10 + ret;
  check("fit_cold", 0, fit + 8 * refill, 8);
  check("fit_warm", 0, fit, 0);
  // 5 KB (320 lines) run twice: 5 lines on each of the 64 sets of 4 ways, so every fetch
  // of every pass misses (round robin), and so does the line the call returns to.
  const uint64_t pass = 1275 + 1 + 1;                                // addi, the loop's addi, beqz
  const uint64_t thrash = call + 1 + (pass + 2) + (pass + 2) + ret;  // j 2; beqz taken 3
  check("thrash_5k", 0, thrash + (2 * 320 + 1) * refill, 2 * 320 + 1);
  // 8 cores on the same 4 lines, in step: core 0 refills each line, the others wait for
  // that refill; every core takes as long as one alone.
  const uint64_t body = call + 15 + ret;
  for (int i = 0; i < 8; ++i) check("same_code_8", i, body + 4 * refill, i == 0 ? 4 : 0);
  // 8 cores each on its own 4 lines: the 32 refills go one at a time in request order, core
  // by core; between its refills a core runs 4 cycles, less than the 7 others' refills, so
  // core i's line j is there 20 x (8j + i + 1) cycles after the first request, and core i
  // ends 5 cycles (3 addi, ret) after its last line.
  for (int i = 0; i < 8; ++i) {
    check("own_code_8", i, call + refill * (8 * 3 + i + 1) + 3 + ret, 4);
  }
}

TEST(EmuTiming, ClusterBanksDmaBarrier) {
  std::string elf = emutest::guest_elf("timing_cluster");
  if (elf.empty()) GTEST_SKIP() << "timing_cluster.elf not built";
  // The data side alone: instruction fetch is free here (the fetch side: IcacheExact).
  EmuConfig cfg;
  cfg.icache = false;
  RunResult r = run_elf(elf, cfg);
  ASSERT_EQ(r.exit_code, 0) << r.message << r.console;
  // Bank conflicts: 64 loads each on two cores. On two banks: 64 cycles + 2 (call/ret
  // of the loop function). On one bank the cores alternate: about twice as long.
  const RegionStats* diff = region(r, "bank_diff");
  const RegionStats* same = region(r, "bank_same");
  ASSERT_TRUE(diff && same);
  EXPECT_EQ(core_cycles(diff, "cl0"), 66u);
  EXPECT_EQ(core_cycles(diff, "cl1"), 66u);
  for (const char* c : {"cl0", "cl1"}) {
    EXPECT_GE(core_cycles(same, c), 64u + 56u) << c;  // at least 56 of 64 loads lose a cycle
    EXPECT_LE(core_cycles(same, c), 2u * 64u + 2u) << c;
  }
  // Eight cores on one bank: one access per cycle in all, so 8 x 64 loads take about 512
  // cycles and every core, served in turn, finishes near the end (not "every second core
  // loses one cycle").
  const RegionStats* same8 = region(r, "bank_same8");
  ASSERT_NE(same8, nullptr);
  ASSERT_EQ(same8->cores.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const std::string c = "cl" + std::to_string(i);
    EXPECT_GE(core_cycles(same8, c), 8u * 64u - 8u) << c;
    EXPECT_LE(core_cycles(same8, c), 8u * 64u + 16u) << c;
  }
  // DMA, measured on pulp-open (GAP8.md), including the software around it, which costs 27
  // cycles there and fewer here (peripheral accesses of 1 cycle): 15% for the small
  // transfer, 3% for the large ones. The exact figures: DmaExact.
  struct {
    const char* name;
    double cycles, tol;
  } dma[] = {{"dma_in_256", 105, 0.15},
             {"dma_in_16k", 2085, 0.03},
             {"dma_out_16k", 2151, 0.03},
             {"dma_in_2d_8k_64", 1089, 0.03}};
  for (const auto& d : dma) {
    const RegionStats* g = region(r, d.name);
    ASSERT_NE(g, nullptr) << d.name;
    EXPECT_NEAR(static_cast<double>(core_cycles(g, "cl0")), d.cycles, d.cycles * d.tol) << d.name;
  }
  // 8-core barrier: GAP8.md measured about 13 cycles per iteration (RTL 11); the loop adds
  // addi + a taken branch. Tolerance: 11..15 per iteration.
  const RegionStats* bar = region(r, "barrier_x100");
  ASSERT_NE(bar, nullptr);
  ASSERT_EQ(bar->cores.size(), 8u);
  double per = static_cast<double>(bar->cl_cycles) / 100.0;
  EXPECT_GE(per, 11.0);
  EXPECT_LE(per, 15.0);
}

// The FC's own cache: 16 sets x 4 ways, refilled in the FC's L2 latency 6 + 3 + 1 = 10 FC
// cycles. 32 addi, li a7 and ecall (34 words, 9 lines) run once from L2, cold.
TEST(EmuTiming, FcIcacheColdPass) {
  std::vector<uint32_t> w(32, emutest::addi(5, 5, 1));
  w.push_back(emutest::addi(17, 0, 93));
  w.push_back(emutest::kEcall);
  const uint64_t lines = (w.size() * 4 + 15) / 16, fc_refill = 6 + 3 + 1;
  RunResult r = emutest::run_words(w);
  ASSERT_EQ(r.reason, StopReason::kExit) << r.message;
  // The run ends after the ecall's cycle; cores[8] is the FC.
  EXPECT_EQ(r.stats.fc_cycles, w.size() + lines * fc_refill);
  EXPECT_EQ(r.stats.cores[8].icache_misses, lines);
  EXPECT_EQ(r.stats.cores[8].stalls[kStallIcache], lines * fc_refill);
  EmuConfig off;
  off.icache = false;
  EXPECT_EQ(emutest::run_words(w, off).stats.fc_cycles, w.size());
}

// --no-icache: fetch is free, a cold pass costs what a warm one does.
TEST(EmuTiming, NoIcacheFetchIsFree) {
  std::string elf = emutest::guest_elf("timing_icache");
  if (elf.empty()) GTEST_SKIP() << "timing_icache.elf not built";
  EmuConfig cfg;
  cfg.icache = false;
  RunResult r = run_elf(elf, cfg);
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const RegionStats *cold = region(r, "fit_cold"), *warm = region(r, "fit_warm");
  ASSERT_TRUE(cold && warm);
  EXPECT_EQ(core_cycles(cold, "cl0"), core_cycles(warm, "cl0"));
  EXPECT_EQ(core_cycles(cold, "cl0"), 2u + 1 + 1 + 29 * 10 + 2);
  for (const CoreStats& c : r.stats.cores) EXPECT_EQ(c.icache_misses, 0u) << c.name;
}
