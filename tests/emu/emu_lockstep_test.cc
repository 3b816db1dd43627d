// The default scheduler (a core runs ahead through its private instructions) against the
// reference order (--lockstep, one instruction at a time): every guest program of the build
// and hand-written runs where one core stops the machine, faults or rewrites code while
// another is ahead give the same console, stop, statistics and trace, byte for byte.
#include <dirent.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "emu_test_util.h"
#include "machine.h"

using namespace gap8emu;
using namespace emutest;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Everything a run reports, as one string: stop, console and the --stats document.
std::string report(const RunResult& r) {
  return std::to_string(r.exit_code) + "\n" + r.message + "\n" + r.console + "\n" + stats_json(r);
}

struct Both {
  std::string ahead, lockstep, trace_ahead, trace_lockstep;
};

template <typename Run>
Both run_both(Run run, bool trace) {
  Both b;
  for (int m = 0; m < 2; ++m) {
    EmuConfig cfg;
    cfg.lockstep = m == 1;
    const std::string tf = testing::TempDir() + "lockstep_test_" + std::to_string(getpid()) +
                           (m ? "_l" : "_a") + ".json";
    if (trace) cfg.trace_file = tf;
    const std::string rep = report(run(cfg));
    (m ? b.lockstep : b.ahead) = rep;
    if (trace) {
      (m ? b.trace_lockstep : b.trace_ahead) = slurp(tf);
      std::remove(tf.c_str());
    }
  }
  return b;
}

std::vector<uint32_t> cat(std::vector<uint32_t> a, const std::vector<uint32_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

uint32_t b_type(int32_t off, uint32_t rs2, uint32_t rs1, uint32_t f3) {
  const uint32_t u = static_cast<uint32_t>(off);
  return (((u >> 12) & 1) << 31) | (((u >> 5) & 0x3f) << 25) | (rs2 << 20) | (rs1 << 15) |
         (f3 << 12) | (((u >> 1) & 0xf) << 8) | (((u >> 11) & 1) << 7) | 0x63;
}
uint32_t bne(uint32_t rs1, uint32_t rs2, int32_t off) {
  return b_type(off, rs2, rs1, 1);
}
constexpr uint32_t kWfi = 0x10500073;
constexpr uint32_t kNop = 0x00000013;

// A program at 0x1C000000: the FC starts cluster cores 0 and 1 (boot address 0x1C000000,
// first PC +0x80) and sleeps; at +0x80 each core branches to its code by core id: core 0's
// at +0x100, core 1's at +0x400.
std::vector<uint32_t> two_cores(const std::vector<uint32_t>& core0,
                                const std::vector<uint32_t>& core1) {
  std::vector<uint32_t> w;
  for (int i = 0; i < 2; ++i) {
    w = cat(w, li(5, 0x10200040 + 4 * i));
    w = cat(w, li(6, 0x1C000000));
    w.push_back(sw(6, 5, 0));
  }
  w = cat(w, li(5, 0x10200008));
  w.push_back(addi(6, 0, 3));
  w.push_back(sw(6, 5, 0));
  w.push_back(kWfi);
  w.push_back(jal(0, -4));
  w.resize(0x80 / 4, kNop);
  // +0x80: t3 = core id; core 1 jumps to +0x400, core 0 to +0x100.
  w.push_back(i_type(0xF14, 0, 2, 28, 0x73));  // csrr t3, mhartid
  w.push_back(i_type(31, 28, 7, 28, 0x13));    // andi t3, t3, 31
  const uint32_t here = static_cast<uint32_t>(w.size() * 4);
  w.push_back(bne(28, 0, static_cast<int32_t>(0x400 - here)));
  w.push_back(jal(0, static_cast<int32_t>(0x100 - (here + 4))));
  w.resize(0x100 / 4, kNop);
  w = cat(w, core0);
  EXPECT_LE(w.size(), 0x400u / 4);
  w.resize(0x400 / 4, kNop);
  return cat(w, core1);
}

// Core 1: a long private loop (t0 = n down to 0, t1 counting), then a store and sleep.
std::vector<uint32_t> private_loop(uint32_t n) {
  auto w = li(5, n);
  w.push_back(addi(6, 6, 1));   // loop: t1++
  w.push_back(addi(5, 5, -1));  // t0--
  w.push_back(bne(5, 0, -8));
  w = cat(w, li(7, 0x1C010000));
  w.push_back(sw(6, 7, 0));
  w.push_back(kWfi);
  return w;
}

// Core 0: k loads from L2 (each a shared access: in order with core 1), then `last`.
std::vector<uint32_t> loads_then(uint32_t k, const std::vector<uint32_t>& last) {
  auto w = li(7, 0x1C010000);
  w = cat(w, li(5, k));
  w.push_back(lw(6, 7, 0));  // loop
  w.push_back(addi(5, 5, -1));
  w.push_back(bne(5, 0, -8));
  return cat(w, last);
}

void expect_same(const Both& b) {
  EXPECT_EQ(b.ahead, b.lockstep);
  EXPECT_EQ(b.trace_ahead, b.trace_lockstep);
}

}  // namespace

// The run-ahead scheduler's order: after a run the first key leaves and the core's new key
// enters; the result must be the sorted keys, whatever their values and ties.
TEST(Lockstep, SortedOrderKeepsTheKeysSorted) {
  std::mt19937_64 rng(16);
  for (int n = 1; n <= kNumCores; ++n) {
    for (int iter = 0; iter < 20000; ++iter) {
      // Small ranges make ties and equal keys common; a sleeping core's key is near the top.
      const uint64_t range = iter % 3 == 0 ? 4 : iter % 3 == 1 ? 64 : ~0ull;
      auto draw = [&] {
        const uint64_t v = rng() % 8 == 0 ? (~0ull << 4) | (rng() & 15) : rng();
        return range == ~0ull ? v : v % range;
      };
      std::vector<uint64_t> key(static_cast<size_t>(n));
      for (uint64_t& k : key) k = draw();
      std::sort(key.begin(), key.end());
      const uint64_t k = draw();
      std::vector<uint64_t> want(key.begin() + 1, key.end());
      want.push_back(k);
      std::sort(want.begin(), want.end());
      replace_first_key(key.data(), n, k);
      ASSERT_EQ(key, want) << "n=" << n << " iteration " << iter;
    }
  }
}

TEST(Lockstep, ExitWhileAnotherCoreIsAhead) {
  auto exit_reg = cat(li(5, 0x1A1040A0), li(6, 0x80000003));
  exit_reg.push_back(sw(6, 5, 0));
  auto w = two_cores(loads_then(50, exit_reg), private_loop(100000));
  const Both b = run_both([&](EmuConfig cfg) { return run_words(w, cfg); }, true);
  EXPECT_NE(b.lockstep.find("\"exit_code\": 3"), std::string::npos) << b.lockstep;
  expect_same(b);
}

TEST(Lockstep, FaultWhileAnotherCoreIsAhead) {
  auto w = two_cores(loads_then(37, {0xffffffff}), private_loop(100000));
  const Both b = run_both([&](EmuConfig cfg) { return run_words(w, cfg); }, true);
  EXPECT_NE(b.lockstep.find("illegal instruction"), std::string::npos) << b.lockstep;
  expect_same(b);
}

TEST(Lockstep, MaxCyclesWhileCoresRunAhead) {
  auto w = two_cores(loads_then(1000000, {}), private_loop(1000000));
  const Both b = run_both(
      [&](EmuConfig cfg) {
        cfg.max_cycles = 20011;
        return run_words(w, cfg);
      },
      true);
  EXPECT_NE(b.lockstep.find("max-cycles"), std::string::npos) << b.lockstep;
  expect_same(b);
}

TEST(Lockstep, StackOverflowMetAheadFaultsInOrder) {
  // Core 1 declares a stack limit (debug device), then lowers sp in a private loop until it
  // passes the limit; core 0 keeps loading from L2 meanwhile.
  std::vector<uint32_t> c1 = cat(li(5, 0x1A1F0000), li(6, 0x1C07F000));
  c1.push_back(sw(6, 5, 12));
  c1 = cat(c1, li(2, 0x1C07F000 + 16 * 700));  // 700 steps above the limit
  c1.push_back(addi(2, 2, -16));               // loop
  c1.push_back(jal(0, -4));
  auto w = two_cores(loads_then(1000000, {}), c1);
  const Both b = run_both([&](EmuConfig cfg) { return run_words(w, cfg); }, true);
  EXPECT_NE(b.lockstep.find("stack overflow"), std::string::npos) << b.lockstep;
  expect_same(b);
}

TEST(Lockstep, CodeRewrittenUnderACoreRunningAhead) {
  // Core 0 overwrites the first instruction of core 1's loop (t1++) with `addi t0, zero, 1`,
  // which ends the loop: how many iterations core 1 made depends on the exact order.
  const uint32_t loop_at = 0x1C000000 + 0x400 + 8;  // after li t0
  auto c0 = loads_then(300, {});
  c0 = cat(c0, li(5, loop_at));
  c0 = cat(c0, li(6, addi(5, 0, 1)));
  c0.push_back(sw(6, 5, 0));
  c0 = cat(c0, loads_then(100, {}));
  c0 = cat(c0, li(5, 0x1A1040A0));
  c0 = cat(c0, li(6, 0x80000000));
  c0.push_back(sw(6, 5, 0));
  auto w = two_cores(c0, private_loop(100000));
  const Both b = run_both([&](EmuConfig cfg) { return run_words(w, cfg); }, true);
  expect_same(b);
}

// Every guest program of the build: tests/guest/*/*.elf (the ISA and timing programs, the
// runtime's, the kernels' check and benchmarks, DroNet's generated program, the app).
TEST(Lockstep, GuestCorpusIdentical) {
  const char* dir = std::getenv("GAP8_GUEST_DIR");
  if (!dir || !*dir) GTEST_SKIP() << "no guest build (set GAP8_GUEST_DIR, AT_GUEST=ON)";
  std::vector<std::string> elfs;
  const std::string root = std::string(dir) + "/tests/guest/";
  if (DIR* d = opendir(root.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string sub = root + e->d_name + "/";
      if (e->d_name[0] == '.') continue;
      if (DIR* s = opendir(sub.c_str())) {
        while (dirent* f = readdir(s)) {
          const std::string n = f->d_name;
          if (n.size() > 4 && n.compare(n.size() - 4, 4, ".elf") == 0) elfs.push_back(sub + n);
        }
        closedir(s);
      }
    }
    closedir(d);
  }
  if (elfs.empty()) GTEST_SKIP() << "no guest programs under " << root << " (AT_GUEST=OFF)";
  ASSERT_GE(elfs.size(), 20u) << root;
  for (const std::string& elf : elfs) {
    // Timelines of the long programs would be hundreds of MB: their statistics suffice.
    const bool big = elf.find("dronet") != std::string::npos ||
                     elf.find("bk_bench_conv.elf") != std::string::npos ||
                     elf.find("bk_bench_conv_unpacked") != std::string::npos;
    const Both b = run_both([&](EmuConfig cfg) { return run_elf(elf, cfg); }, !big);
    EXPECT_EQ(b.ahead, b.lockstep) << elf;
    EXPECT_EQ(b.trace_ahead, b.trace_lockstep) << elf;
  }
}
