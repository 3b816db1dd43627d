// The integer reference executor of int8 graphs: runs a verified int8 graph node by node
// with each op's int8 reference (OpDef::reference_int8, built on ref/int8_ops.h), bit-exact.
// The oracle the int8 kernels and generated int8 networks are checked against.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "ref/weights.h"

namespace at::ref {

struct Int8Result {
  std::vector<std::vector<int32_t>> outputs;  // per node, node order: int8 or uint8 values
};

// input: the input tensor's 8-bit values (camera pixels as they are for a uint8 input); w:
// the int8 weights and int32 biases (NodeParams::weights_i8, bias_i32).
bool run_int8(const Graph& g, const WeightSet& w, const std::vector<int32_t>& input, Int8Result* r,
              std::string* err);

// scale * q of every value.
std::vector<float> dequantize(const std::vector<int32_t>& q, const Tensor& t);
// clamp(round_half_away(x / scale)) to the tensor's type: a real-valued input.
std::vector<int32_t> quantize_input(const std::vector<float>& x, const Tensor& t);

// True if every tensor of g is int8 or uint8 (an int8 graph).
bool is_int8_graph(const Graph& g);

}  // namespace at::ref
