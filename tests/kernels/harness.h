// Shared helpers of the kernel tests: running a kernel on a team, random data, tiling
// helpers.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "rt/rt.h"

namespace bktest {

// Runs fn(arg) on a team of n cluster cores, as generated code does (FC -> cluster core 0
// -> fork).
void run_team(int n, rt_fn_t fn, void* arg);

// Random int16 values: mostly in [-range, range], sometimes over the whole int16 range.
inline std::vector<int16_t> random_vec(std::mt19937& rng, size_t n, int range) {
  std::uniform_int_distribution<int> d(-range, range);
  std::vector<int16_t> v(n);
  for (auto& x : v) x = int16_t(d(rng));
  return v;
}

inline int rnd(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace bktest
