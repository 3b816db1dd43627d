// Guest programs of tests/guest/isa run on the emulator: every implemented instruction
// (RV32IMC, Zicsr, Xpulp) against hand-computed results, the uDMA, determinism.
#include <gtest/gtest.h>

#include "emu_test_util.h"

using namespace gap8emu;

namespace {

RunResult run_guest(const std::string& name, EmuConfig cfg = EmuConfig()) {
  return run_elf(emutest::guest_elf(name), cfg);
}

#define NEED(name)                      \
  if (emutest::guest_elf(name).empty()) \
  GTEST_SKIP() << "guest program " name ".elf not built (set GAP8_GUEST_DIR, AT_GUEST=ON)"

}  // namespace

TEST(EmuGuest, Rv32imcZicsr) {
  NEED("isa_rv32");
  RunResult r = run_guest("isa_rv32");
  EXPECT_EQ(r.reason, StopReason::kExit) << r.message;
  EXPECT_EQ(r.exit_code, 0) << r.console;
  EXPECT_NE(r.console.find("PASSED 82/82"), std::string::npos) << r.console;
}

TEST(EmuGuest, Xpulp) {
  NEED("isa_xpulp");
  RunResult r = run_guest("isa_xpulp");
  EXPECT_EQ(r.reason, StopReason::kExit) << r.message;
  EXPECT_EQ(r.exit_code, 0) << r.console;
  EXPECT_NE(r.console.find("PASSED 143/143"), std::string::npos) << r.console;
}

TEST(EmuGuest, Rv32OnPulpOpen) {
  NEED("isa_rv32");
  EmuConfig cfg;
  cfg.platform = "pulp-open";
  RunResult r = run_guest("isa_rv32", cfg);
  EXPECT_EQ(r.exit_code, 0) << r.message << r.console;
}

TEST(EmuGuest, UdmaHyperRam) {
  NEED("udma");
  EmuConfig cfg;
  for (int i = 0; i < (1 << 20); ++i) cfg.l3_data.push_back(static_cast<uint8_t>(i * 13));
  RunResult r = run_guest("udma", cfg);
  EXPECT_EQ(r.exit_code, 0) << r.message << r.console;
  ASSERT_EQ(r.stats.regions.size(), 1u);
  // 72 FC cycles of set-up, then 6 + 4096 bytes at 333 MB/s on a 250 MHz FC: 3152 cycles,
  // plus the polling loop's granularity.
  EXPECT_NEAR(static_cast<double>(r.stats.regions[0].fc_cycles), 3152.0, 3152 * 0.02);
}

TEST(EmuGuest, SameInputsSameCyclesAndOutputs) {
  NEED("timing_cluster");
  RunResult a = run_guest("timing_cluster"), b = run_guest("timing_cluster");
  EXPECT_EQ(a.exit_code, 0) << a.message << a.console;
  EXPECT_EQ(stats_json(a), stats_json(b));
  EXPECT_EQ(a.console, b.console);
}

TEST(EmuGuest, ClusterWorkloadMatchesReference) {
  NEED("bench_cluster");
  RunResult r = run_guest("bench_cluster");
  EXPECT_EQ(r.exit_code, 0) << r.message;
  // Each core: sum over 2000 repetitions of sum_i lo(w_i)*lo(w_i+1) + hi*hi, with
  // w_i = i * 0x00010003 + core (16-bit lanes, 32-bit accumulator, wrapping).
  uint32_t total = 0;
  for (uint32_t core = 0; core < 8; ++core) {
    uint32_t acc = 0;
    for (int rep = 0; rep < 2000; ++rep) {
      for (uint32_t i = 0; i < 512; i += 2) {
        uint32_t a = i * 0x00010003u + core, b = (i + 1) * 0x00010003u + core;
        acc += static_cast<uint32_t>(static_cast<int16_t>(a) * static_cast<int16_t>(b) +
                                     static_cast<int16_t>(a >> 16) * static_cast<int16_t>(b >> 16));
      }
    }
    total += acc;
  }
  char want[32];
  std::snprintf(want, sizeof want, "cluster checksum 0x%08x", total);
  EXPECT_NE(r.console.find(want), std::string::npos) << r.console << " want " << want;
}
