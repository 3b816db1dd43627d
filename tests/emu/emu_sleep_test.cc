// The FC's `wfi` sleeps until an FC event (a SoC device's completion, the SoC event unit's
// software event); every core asleep with nothing pending is a deadlock (exit code 105)
// whose message names each sleeping core with the PC it waits at.
#include <gtest/gtest.h>

#include <cmath>

#include "emu_test_util.h"

using namespace gap8emu;
using namespace emutest;

namespace {

constexpr uint32_t kWfi = 0x10500073;
constexpr int kFc = 8;  // the FC's entry in RunStats::cores (cl0..cl7, fc)
constexpr uint32_t kBase = 0x1C000000;
constexpr uint32_t kClusterEntry = kBase + 0x80;  // boot address 0x1C000000 -> pc +0x80

std::vector<uint32_t> cat(std::vector<uint32_t> a, const std::vector<uint32_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// FC code that starts cluster core 0 at kClusterEntry, then `fc_rest`; the cluster code
// follows at +0x80.
std::vector<uint32_t> with_cluster(const std::vector<uint32_t>& fc_rest,
                                   const std::vector<uint32_t>& cl) {
  auto w = cat(li(5, 0x10200040), li(6, kBase));  // boot address of core 0
  w.push_back(sw(6, 5, 0));
  w = cat(w, li(5, 0x10200008));  // fetch enable
  w.push_back(addi(6, 0, 1));
  w.push_back(sw(6, 5, 0));
  w = cat(w, fc_rest);
  EXPECT_LE(w.size(), 32u);
  w.resize(32, addi(0, 0, 0));
  return cat(w, cl);
}

uint32_t pc_of(size_t word) {
  return kBase + static_cast<uint32_t>(4 * word);
}

}  // namespace

TEST(EmuSleep, FcWfiWithNothingPendingIsADeadlock) {
  RunResult r = run_words({addi(10, 0, 1), kWfi, addi(10, 0, 2)});
  EXPECT_EQ(r.reason, StopReason::kDeadlock);
  EXPECT_EQ(r.exit_code, 105);
  EXPECT_EQ(r.message,
            "fc pc=0x1c000004 `wfi`: deadlock: every core is asleep and no event is pending "
            "(asleep: fc pc=0x1c000004)");
  EXPECT_EQ(r.stats.cores[kFc].instructions, 2u);  // the FC does not spin
}

TEST(EmuSleep, SleepingFcAndClusterDeadlockNamesEveryCore) {
  // Core 0 waits in the event unit with an empty mask (nothing can wake it), the FC in wfi.
  std::vector<uint32_t> cl = li(5, 0x10204000);
  cl.push_back(lw(6, 5, 0x38));
  auto fc = std::vector<uint32_t>{kWfi};
  auto w = with_cluster(fc, cl);
  RunResult r = run_words(w);
  EXPECT_EQ(r.exit_code, 105) << r.message;
  char expect[256];
  std::snprintf(expect, sizeof expect,
                "cl0 pc=0x%08x `lw t1, 56(t0)`: deadlock: every core is asleep and no event is "
                "pending (asleep: cl0 pc=0x%08x, fc pc=0x%08x)",
                kClusterEntry + 8, kClusterEntry + 8, pc_of(9));
  EXPECT_EQ(r.message, expect);
}

TEST(EmuSleep, PendingDeviceEventsAreNotADeadlock) {
  // A uDMA transfer without anyone waiting for it in the event unit: the FC in wfi wakes at
  // its end (FC event), then exits. Timing: done = issue + 72 FC cycles + (6 + n) bytes at
  // 333 MB/s; the FC resumes 8 cycles (Timing::wake) after the cycle of the event.
  constexpr uint32_t n = 1000;
  auto w = cat(li(5, 0x1A102000 + 0x180), li(6, 0x1C001000));
  w.push_back(sw(6, 5, 0));  // RX L2 address
  w = cat(w, li(6, n));
  w.push_back(sw(6, 5, 4));  // size
  w.push_back(addi(6, 0, 0x10));
  const size_t start = w.size();
  w.push_back(sw(6, 5, 8));  // start
  w.push_back(kWfi);
  w = cat(w, exit_with(0));
  EmuConfig cfg;
  cfg.icache = false;  // the figures below leave out the FC's instruction fetch
  RunResult r = run_words(w, cfg);
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const CoreStats& fc = r.stats.cores[kFc];
  EXPECT_EQ(fc.instructions, w.size());
  // Cycles: each instruction 1, the SoC peripheral stores 2 (one extra) each.
  const uint64_t issue = start + 2;  // the start store's cycle (earlier stores: +1 each)
  const double ticks_per_byte = 250.0 * 175.0 * 1e9 / 333e6 / 175000.0;  // FC cycles
  const uint64_t done_ticks =
      (issue + 1 - 1) * 175000 + 72 * 175000 +
      static_cast<uint64_t>(std::llround((6 + n) * ticks_per_byte * 175000.0));
  const uint64_t resume = (done_ticks + 175000 - 1) / 175000 + 1 + 8;
  EXPECT_EQ(fc.cycles, resume + 4);  // then li (2), addi, ecall
  EXPECT_GT(fc.stalls[kStallEventWait], 700u);
}

TEST(EmuSleep, ClusterSoftwareEventWakesTheFc) {
  // Core 0 raises the SoC event unit's software event, then sleeps; the FC, in wfi, wakes
  // and exits with 5.
  std::vector<uint32_t> cl = li(5, 0x1A106000);
  cl.push_back(sw(0, 5, 0));
  cl.push_back(kWfi);
  auto fc = cat({kWfi}, exit_with(5));
  RunResult r = run_words(with_cluster(fc, cl));
  EXPECT_EQ(r.exit_code, 5) << r.message;
  EXPECT_EQ(r.stats.cores[kFc].instructions, 9u + 1u + 4u);  // start, wfi, exit
}

TEST(EmuSleep, AnEventBeforeTheWfiEndsItAtOnce) {
  // The FC raises the software event itself, so its wfi returns at once (no lost wake-up).
  auto w = li(5, 0x1A106000);
  w.push_back(sw(0, 5, 0));
  w.push_back(kWfi);
  w.push_back(kWfi);  // nothing pending any more: deadlock here
  RunResult r = run_words(w);
  EXPECT_EQ(r.exit_code, 105) << r.message;
  EXPECT_NE(r.message.find("(asleep: fc pc=0x1c000010)"), std::string::npos) << r.message;
}
