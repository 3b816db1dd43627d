// Weights and biases of a graph: read from files (raw little-endian int16, no header) or
// generated from a seed (synthetic), with size and optional checksum verification.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::ref {

struct NodeParams {
  std::vector<int16_t> weights, bias;  // empty when the node has none
};
struct WeightSet {
  std::vector<NodeParams> nodes;  // indexed like graph.nodes
};

// dir may be empty when every parameter is synthetic; errors name the file, expected and
// actual bytes. A parameter with a checksum in the graph (key `sum`) is verified.
bool load_weights(const Graph& g, const std::string& dir, WeightSet* w, std::string* err);

// The deterministic generator of synthetic parameters (docs/graph-format.md, "synthetic"):
// SplitMix64 seeded with seed; value i = lo + (next() mod (hi - lo + 1)).
std::vector<int16_t> synthetic_values(uint32_t seed, int lo, int hi, int64_t count);

}  // namespace at::ref
