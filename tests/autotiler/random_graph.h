// Random graphs for the property tests: 1 to 6 node kernels (conv with optional ReLU and
// max-pool, ReLU, max-pool, add of two same-shaped tensors, linear at the end) and concats
// of 2 to 4 inputs of one map size and frac (earlier tensors, the input, the same tensor
// twice, other concats, or new ReLU and conv branches), random
// shapes, strides, paddings, Q formats and arithmetic mode, with synthetic parameters; plus
// a random L1 budget (8 KB .. 64 KB, capped at the runtime's L1 heap) and core count (1..8).
// Written as graph-file text so the real front end verifies them.
#pragma once

#include <cstdint>
#include <string>

namespace at::test {

struct RandomCase {
  uint32_t seed = 0;
  std::string yaml;
  int64_t l1_budget = 0;
  int cores = 8;
};

RandomCase random_case(uint32_t seed);

}  // namespace at::test
