// Planners on hand-made cases with known optimal answers, and a property test with random
// lifetimes and sizes for every planner.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "memory/offset_planner.h"
#include "memory/planner.h"
#include "memory/stack_sim.h"
#include "memory/two_stack.h"

namespace at::mem {
namespace {

Buffer buf(const std::string& n, int64_t size, int first, int last) {
  Buffer b;
  b.name = n;
  b.size = size;
  b.first = first;
  b.last = last;
  return b;
}

Plan run(const std::string& planner, const std::vector<Buffer>& b) {
  Plan p;
  std::string err;
  EXPECT_TRUE(make_planner(planner)->plan(b, 0, &p, &err)) << err;
  EXPECT_TRUE(verify_plan(b, p, &err)) << planner << ": " << err;
  return p;
}

TEST(Planner, TableHasEveryPlanner) {
  EXPECT_EQ(planner_names(), (std::vector<std::string>{"two-stack", "one-stack", "offset"}));
  for (const std::string& n : planner_names()) {
    ASSERT_NE(make_planner(n), nullptr);
    EXPECT_EQ(make_planner(n)->name(), n);
  }
  EXPECT_EQ(make_planner("best"), nullptr);
  EXPECT_TRUE(planner_uses_stacks("two-stack"));
  EXPECT_FALSE(planner_uses_stacks("offset"));
}

TEST(Planner, LowerBound) {
  EXPECT_EQ(live_lower_bound({}), 0);
  EXPECT_EQ(live_lower_bound({buf("a", 10, 0, 1), buf("b", 5, 1, 2), buf("c", 7, 2, 2)}), 15);
}

// A freed buffer under a live one keeps its space on one stack; two stacks avoid it.
// Buffers allocated at one step go longest-lived first, so a stack frees from its top.
TEST(Planner, SameStepAllocationsLongestLivedFirst) {
  const std::vector<Buffer> b = {buf("in", 80, 0, 0), buf("out", 160, 0, 4), buf("w", 8, 0, 0),
                                 buf("next", 160, 1, 1)};
  EXPECT_EQ(alloc_order(b), (std::vector<int>{1, 0, 2, 3}));
  Plan one = run("one-stack", b);
  EXPECT_EQ(one.place[1].offset, 0);
  EXPECT_EQ(one.place[0].offset, 160);
  EXPECT_EQ(one.place[3].offset, 160);  // in and w were popped
  EXPECT_EQ(one.peak, 320);
}

TEST(Planner, TwoStacksAvoidTheLeakOfOne) {
  const std::vector<Buffer> b = {buf("a", 100, 0, 1), buf("b", 10, 1, 2), buf("c", 100, 2, 2)};
  Plan one = run("one-stack", b);
  EXPECT_EQ(one.peak, 210);
  EXPECT_EQ(one.place[2].offset, 110);
  Plan two = run("two-stack", b);
  EXPECT_EQ(two.peak, 110);
  EXPECT_TRUE(two.optimal);
  EXPECT_EQ(two.place[0].stack, 0);
  EXPECT_EQ(two.place[1].stack, 1);
  EXPECT_EQ(two.place[2].stack, 0);
  EXPECT_EQ(two.place[1].offset, 100);  // stack 1 starts at stack 0's peak
  Plan off = run("offset", b);
  EXPECT_EQ(off.peak, 110);
  EXPECT_EQ(off.lower_bound, 110);
  EXPECT_DOUBLE_EQ(off.efficiency(), 1.0);
}

// Where the live lower bound cannot be reached by stacks: three long-lived buffers whose
// frees interleave badly for LIFO. Known optimum found by enumerating all assignments.
TEST(Planner, TwoStackMatchesEnumeration) {
  const std::vector<Buffer> b = {buf("a", 40, 0, 3), buf("b", 30, 0, 1), buf("c", 20, 1, 4),
                                 buf("d", 50, 2, 2), buf("e", 10, 3, 4), buf("f", 60, 4, 4)};
  int64_t best = -1;
  for (int m = 0; m < (1 << b.size()); ++m) {
    std::vector<int> s(b.size());
    for (size_t i = 0; i < b.size(); ++i) s[i] = (m >> i) & 1;
    const StackSim sim = simulate_stacks(b, s);
    const int64_t sum = sim.peak[0] + sim.peak[1];
    if (best < 0 || sum < best) best = sum;
  }
  Plan p = run("two-stack", b);
  EXPECT_EQ(p.peak, best);
  EXPECT_TRUE(p.optimal);
}

TEST(Planner, OffsetSharesAddressesOverTime) {
  // a[0,1] 2, b[1,2] 2, c[0,0] 1, d[2,2] 1: optimum 4 = the lower bound.
  const std::vector<Buffer> b = {buf("a", 2, 0, 1), buf("b", 2, 1, 2), buf("c", 1, 0, 0),
                                 buf("d", 1, 2, 2)};
  Plan p = run("offset", b);
  EXPECT_EQ(p.peak, 4);
  EXPECT_TRUE(p.optimal);
}

TEST(Planner, CapacityExceededIsAnError) {
  Plan p;
  std::string err;
  const std::vector<Buffer> b = {buf("a", 100, 0, 0), buf("b", 10, 0, 1)};
  for (const std::string& n : planner_names()) {
    EXPECT_FALSE(make_planner(n)->plan(b, 64, &p, &err));
    EXPECT_NE(err.find("110 bytes of L2"), std::string::npos) << err;
    EXPECT_NE(err.find("capacity of 64 bytes"), std::string::npos) << err;
  }
}

TEST(Planner, MalformedBuffersAreRejected) {
  Plan p;
  std::string err;
  for (const std::string& n : planner_names()) {
    EXPECT_FALSE(make_planner(n)->plan({buf("x", 8, 3, 2)}, 0, &p, &err));
    EXPECT_NE(err.find("'x'"), std::string::npos);
    EXPECT_FALSE(make_planner(n)->plan({buf("y", -8, 0, 2)}, 0, &p, &err));
  }
}

TEST(Planner, VerifyCatchesOverlapAndLifo) {
  const std::vector<Buffer> b = {buf("a", 8, 0, 1), buf("b", 8, 1, 1)};
  Plan p;
  p.planner = "offset";
  p.place = {{0, 0}, {4, 0}};
  p.peak = 12;
  std::string err;
  EXPECT_FALSE(verify_plan(b, p, &err));
  EXPECT_NE(err.find("overlap"), std::string::npos);
  p.planner = "one-stack";
  p.place = {{0, 0}, {16, 0}};
  p.peak = p.stack_peak[0] = 24;
  EXPECT_FALSE(verify_plan(b, p, &err));  // not at the top of the stack
}

std::vector<Buffer> random_buffers(std::mt19937& rng, int n, int steps, int64_t max_size) {
  std::vector<Buffer> b;
  for (int i = 0; i < n; ++i) {
    int f = int(rng() % steps), l = int(rng() % steps);
    if (f > l) std::swap(f, l);
    if (rng() % 3 == 0) l = f;  // many short lifetimes, as weight buffers are
    const int64_t size = int64_t(rng() % (max_size / 8 + 1)) * 8;
    b.push_back(buf("b" + std::to_string(i), size, f, l));
  }
  return b;
}

// Every planner on random instances: valid (no overlap of live buffers, inside the peak,
// LIFO for stacks), never below the lower bound, one-stack >= two-stack, deterministic.
TEST(PlannerProperty, RandomLifetimes) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + int(rng() % (trial < 220 ? 12 : 60));
    const std::vector<Buffer> b = random_buffers(rng, n, 2 + int(rng() % 12), 1000);
    const int64_t lb = live_lower_bound(b);
    int64_t peak_one = 0, peak_two = 0;
    for (const std::string& name : planner_names()) {
      Plan p = run(name, b);
      SCOPED_TRACE(name + " trial " + std::to_string(trial));
      EXPECT_GE(p.peak, lb);
      EXPECT_EQ(p.lower_bound, lb);
      Plan again = run(name, b);
      EXPECT_EQ(again.peak, p.peak);
      for (size_t i = 0; i < b.size(); ++i) EXPECT_EQ(again.place[i].offset, p.place[i].offset);
      if (name == "one-stack") peak_one = p.peak;
      if (name == "two-stack") peak_two = p.peak;
      if (name == "offset") {
        EXPECT_LE(p.peak, peak_two);  // an offset plan can copy any stack plan
      }
    }
    EXPECT_LE(peak_two, peak_one);
  }
}

// Small instances: the two-stack search equals enumeration of every assignment.
TEST(PlannerProperty, TwoStackIsExactOnSmallInstances) {
  std::mt19937 rng(777);
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 1 + int(rng() % 11);
    const std::vector<Buffer> b = random_buffers(rng, n, 2 + int(rng() % 8), 500);
    int64_t best = -1;
    for (int m = 0; m < (1 << n); ++m) {
      std::vector<int> s(n);
      for (int i = 0; i < n; ++i) s[i] = (m >> i) & 1;
      const StackSim sim = simulate_stacks(b, s);
      if (best < 0 || sim.peak[0] + sim.peak[1] < best) best = sim.peak[0] + sim.peak[1];
    }
    Plan p = run("two-stack", b);
    EXPECT_EQ(p.peak, best) << "trial " << trial;
    EXPECT_TRUE(p.optimal);
  }
}

// Small instances: the exact offset search is no worse than first fit in any order.
TEST(PlannerProperty, OffsetExactBeatsEveryFirstFitOrder) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + int(rng() % 7);
    const std::vector<Buffer> b = random_buffers(rng, n, 2 + int(rng() % 6), 400);
    std::vector<int> perm(n);
    for (int i = 0; i < n; ++i) perm[i] = i;
    int64_t best = -1;
    do {
      std::vector<int64_t> off(n, 0);
      int64_t peak = 0;
      for (int x = 0; x < n; ++x) {
        const int i = perm[x];
        int64_t o = 0;
        for (bool moved = true; moved;) {
          moved = false;
          for (int y = 0; y < x; ++y) {
            const int j = perm[y];
            if (b[i].first <= b[j].last && b[j].first <= b[i].last && b[i].size && b[j].size &&
                o < off[j] + b[j].size && off[j] < o + b[i].size) {
              o = off[j] + b[j].size;
              moved = true;
            }
          }
        }
        off[i] = o;
        peak = std::max(peak, o + b[i].size);
      }
      if (best < 0 || peak < best) best = peak;
    } while (std::next_permutation(perm.begin(), perm.end()));
    Plan p = run("offset", b);
    EXPECT_TRUE(p.optimal) << "trial " << trial;
    EXPECT_LE(p.peak, best) << "trial " << trial;
  }
}

// An independent, deliberately naive check of a plan (it shares no code with verify_plan
// or the stack simulation): at every step, the live buffers are pairwise disjoint in L2 and
// inside [0, peak); for stack planners, allocating in the documented event order, each
// buffer sits exactly on its stack's top, where the top is the highest end among the buffers
// on that stack allocated before it that are still held (not yet popped: since each step
// boundary it or a buffer pushed after it stayed live).
std::string naive_check(const std::vector<Buffer>& b, const Plan& p, bool stacks) {
  const size_t n = b.size();
  if (p.place.size() != n) return "placement count";
  int steps = 0;
  for (const Buffer& x : b) steps = std::max(steps, x.last + 1);
  for (int s = 0; s < steps; ++s)
    for (size_t i = 0; i < n; ++i) {
      if (b[i].first > s || s > b[i].last || b[i].size == 0) continue;
      const int64_t oi = p.place[i].offset;
      if (oi < 0 || oi + b[i].size > p.peak) return b[i].name + " outside the peak";
      for (size_t j = i + 1; j < n; ++j) {
        if (b[j].first > s || s > b[j].last || b[j].size == 0) continue;
        const int64_t oj = p.place[j].offset;
        if (oi < oj + b[j].size && oj < oi + b[i].size)
          return b[i].name + " and " + b[j].name + " overlap at step " + std::to_string(s);
      }
    }
  if (!stacks) return "";
  // Event order: by first step, then the one freed last first, then by index.
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    if (b[x].first != b[y].first) return b[x].first < b[y].first;
    if (b[x].last != b[y].last) return b[x].last > b[y].last;
    return x < y;
  });
  int64_t peak[2] = {0, 0};
  for (size_t x = 0; x < n; ++x) {
    const size_t i = order[x];
    const int k = p.place[i].stack;
    if (k != 0 && k != 1) return "bad stack";
    const int64_t base = k ? p.stack_peak[0] : 0;
    int64_t top = base;
    for (size_t y = 0; y < x; ++y) {
      const size_t j = order[y];
      if (p.place[j].stack != k) continue;
      // j is popped at the end of a step once it and everything pushed on its stack after
      // it are dead: held unless that happened at some step boundary s' before i's step.
      bool held = true;
      for (int s2 = b[j].first + 1; s2 <= b[i].first && held; ++s2) {
        bool alive = false;
        for (size_t z = y; z < x && !alive; ++z)
          alive = p.place[order[z]].stack == k && b[order[z]].first < s2 && b[order[z]].last >= s2;
        held = alive;
      }
      if (held) top = std::max(top, p.place[j].offset + b[j].size);
    }
    if (p.place[i].offset != top)
      return b[i].name + " not on its stack's top (" + std::to_string(p.place[i].offset) + " vs " +
             std::to_string(top) + ")";
    peak[k] = std::max(peak[k], top + b[i].size - base);
  }
  if (peak[0] != p.stack_peak[0] || peak[1] != p.stack_peak[1] ||
      p.peak != p.stack_peak[0] + p.stack_peak[1])
    return "stack peaks";
  return "";
}

// Every planner, random lifetimes and sizes, checked by the naive checker above; and the
// checker itself catches a moved buffer (so the property cannot pass vacuously).
TEST(PlannerProperty, RandomLifetimesNaiveCheck) {
  std::mt19937 rng(2468);
  int caught = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + int(rng() % 24);
    const std::vector<Buffer> b = random_buffers(rng, n, 2 + int(rng() % 10), 800);
    for (const std::string& name : planner_names()) {
      Plan p = run(name, b);
      const bool stacks = planner_uses_stacks(name);
      EXPECT_EQ(naive_check(b, p, stacks), "") << name << " trial " << trial;
      // Move one non-empty buffer onto another one live at the same time (or up by 8 on a
      // stack): the checker must object.
      for (size_t i = 0; i < b.size(); ++i) {
        if (b[i].size == 0) continue;
        Plan bad = p;
        bool moved = false;
        for (size_t j = 0; j < b.size() && !moved; ++j)
          if (j != i && b[j].size && b[i].first <= b[j].last && b[j].first <= b[i].last &&
              p.place[j].offset != p.place[i].offset) {
            bad.place[i].offset = p.place[j].offset;
            moved = true;
          }
        if (!moved && stacks) {
          bad.place[i].offset += 8;
          bad.peak += 8;
          moved = true;
        }
        if (!moved) continue;
        EXPECT_NE(naive_check(b, bad, stacks), "") << name << " trial " << trial;
        std::string e;
        EXPECT_FALSE(verify_plan(b, bad, &e)) << name << " trial " << trial;
        ++caught;
        break;
      }
    }
  }
  EXPECT_GT(caught, 300);
}

// Past the exact limit the stack planner still returns a valid plan, quickly.
TEST(PlannerProperty, LargeInstances) {
  std::mt19937 rng(4242);
  const std::vector<Buffer> b = random_buffers(rng, 600, 200, 4000);
  for (const std::string& name : planner_names()) {
    Plan p = run(name, b);
    EXPECT_GE(p.peak, p.lower_bound);
  }
}

}  // namespace
}  // namespace at::mem
