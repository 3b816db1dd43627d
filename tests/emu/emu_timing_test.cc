// Timing micro-benchmarks (tests/guest/isa/timing_*.c) against the RI5CY timing table and
// the measured figures of GAP8.md. Pipeline cases are exact; cluster cases have a stated
// tolerance.
#include <gtest/gtest.h>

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
  // name -> expected cycles of the body on cluster core 0 (data in L1, code in L2).
  const std::map<std::string, uint64_t> want = {
      {"ld_indep", 64},            // 64 loads, no use: 1 each
      {"ld_dep", 96},              // 32 x (load 1 + use stall 1 + addi 1)
      {"br_taken", 96},            // 32 taken branches to aligned targets: 3 each
      {"br_not_taken", 32},        // 1 each
      {"br_taken_unaligned", 80},  // 16 x (taken to a target at 2 mod 4: 4, c.nop 1)
      {"jal", 32},                 // 16 x 2
      {"hwloop", 201},             // lp.setupi 1 + 100 x 2 body, zero overhead
      {"mulh", 80},                // 16 x 5
      {"div_1", 273},              // 8 x (3 + clz(1) = 34) + 1 (li)
      {"div_65536", 144},          // 8 x (3 + clz(0x10000) = 18)
      {"csr", 32},                 // 8 x 4
      {"l2_load", 128},            // 8 x 16 (cluster -> L2)
      {"jalr_dep", 32},            // 8 x (auipc 1 + jalr 2 + 1 dependent)
      {"misaligned_l1", 16},       // 8 x 2 transactions
      {"mac_dot", 32},             // 16 x (pv.sdotsp.h 1 + p.mac 1)
  };
  for (const auto& kv : want) {
    const RegionStats* g = region(r, kv.first);
    ASSERT_NE(g, nullptr) << kv.first;
    EXPECT_EQ(core_cycles(g, "cl0"), kv.second) << kv.first;
  }
}

TEST(EmuTiming, ClusterBanksDmaBarrier) {
  std::string elf = emutest::guest_elf("timing_cluster");
  if (elf.empty()) GTEST_SKIP() << "timing_cluster.elf not built";
  RunResult r = run_elf(elf, EmuConfig());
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
  // DMA, measured on pulp-open (GAP8.md), including the software around it: 15% for the
  // small transfer (the programming and polling weigh ~10 cycles), 3% for the large ones.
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
