// Random graphs over every op of the table, for the IR's property tests: a DAG of 1 to 10
// nodes (conv dense, grouped and depthwise with non-square kernels, strides and asymmetric
// pads; max and average pools with ceil_mode and count_include_pad; the activations; add
// and concat of earlier tensors; slice, flatten, linear, softmax), float32 or fixed16, with
// synthetic parameters, names that need quoting, and the attribute shorthands mixed with
// pairs and quadruples. Written as graph-file text so the real front end verifies them.
#pragma once

#include <cstdint>
#include <string>

namespace at::test {

// dtype: "float32" or "fixed16".
std::string random_ir_graph(uint32_t seed, const std::string& dtype);

}  // namespace at::test

namespace at::test {

// A float32 graph of the ops the int8 code generator runs (dense and depthwise conv,
// max and average pools of any window with padding per side and ceil_mode, the
// activations, add, slice, flatten, linear), for the int8 code generator's property test.
std::string random_int8_codegen_graph(uint32_t seed);

}  // namespace at::test
