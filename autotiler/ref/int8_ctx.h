// What an op's int8 reference (OpDef::reference_int8) sees, and the scale arithmetic every
// op shares: the scales of its input and output, the output's clamp, per-channel multipliers.
// docs/arithmetic.md, "int8 arithmetic", is the definition.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "quant/multiplier.h"
#include "ref/int8_ops.h"

namespace at {

struct Int8Ctx {
  const Node& n;
  const std::vector<int8_t>& weights;  // [out][in / group][kh][kw] or [out][in]
  const std::vector<int32_t>& bias;    // empty: none
  int cout = 0;                        // channels of the node's output
  const Tensor* out = nullptr;         // the node's output tensor: its type and scale
  std::function<const std::vector<int32_t>*(size_t k)> input;
  std::function<const Tensor*(size_t k)> tensor;  // the node's k-th input tensor
};

namespace ref::int8 {

bool is_unsigned(const Tensor& t);
// The scale an op's input values have: the node's k-th input's for the body (and
// prologues), the node's output scale for an epilogue (it works on the body's result).
double in_scale(const Op& op, const Int8Ctx& c, size_t k = 0);
double out_scale(const Int8Ctx& c);
// The output type's range (the node's output tensor).
Clamp out_clamp(const Int8Ctx& c);
// multiplier_shift(s_in * sw[c] / s_out) for every output channel (docs/arithmetic.md).
std::vector<quant::Multiplier> channel_multipliers(const Int8Ctx& c, double s_in);

}  // namespace ref::int8
}  // namespace at
