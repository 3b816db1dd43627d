// Weights and biases of a graph: read from files (raw little-endian int16 without a header,
// or .npy of the parameter's type) or generated from a seed (synthetic), with size and
// optional checksum verification.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::ref {

// Each parameter's values in the vector of its dtype; the others stay empty.
struct NodeParams {
  std::vector<int16_t> weights, bias;    // fixed16
  std::vector<float> weights_f, bias_f;  // float32
  std::vector<int8_t> weights_i8;        // int8 weights
  std::vector<int32_t> bias_i32;         // int32 bias
};
struct WeightSet {
  std::vector<NodeParams> nodes;  // indexed like graph.nodes
};

// Files are read from dir, or when it is empty from the graph's weights folder (the graph
// file's `weights`); both may be missing when every parameter is synthetic. A file that
// starts with NumPy's magic is a .npy of exactly the parameter's count and type (int16 for
// fixed16); any other file is raw little-endian int16 (fixed16 only). Errors name the file,
// expected and actual sizes. A parameter with a checksum in the graph (key `sum`, the sum of
// the values read as unsigned 16-bit words) is verified (fixed16 only).
// Synthetic values are the generator's integers (docs/graph-format.md), for float32
// parameters divided by 256.
bool load_weights(const Graph& g, const std::string& dir, WeightSet* w, std::string* err);

// The deterministic generator of synthetic parameters (docs/graph-format.md, "synthetic"):
// SplitMix64 seeded with seed; value i = lo + (next() mod (hi - lo + 1)).
std::vector<int16_t> synthetic_values(uint32_t seed, int lo, int hi, int64_t count);

}  // namespace at::ref
