// The reference executor: runs a verified graph node by node with the reference ops
// (ref/ops.h), bit-exact, in each node's arithmetic mode. The oracle for every later test.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "ref/weights.h"

namespace at::ref {

struct RefResult {
  std::vector<std::vector<int16_t>> outputs;  // per node, node order
  std::vector<uint32_t> checksums;            // per node: sum of the output's uint16 values
};
bool run_reference(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
                   RefResult* r, std::string* err);

}  // namespace at::ref
