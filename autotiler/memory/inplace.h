// Pass (part of plan_memory, PlanOptions::inplace_eltwise): an element-wise node (ReLU,
// add) writes its output over an input that dies at that node, so the two tensors share
// one L2 buffer. Results stay bit-exact: each output element depends only on the same
// element of the inputs, and a tile is read into L1 before its result is written back.
//
// Example, DroNet after reordering (conv4 runs before relu1): relu1 overwrites conv1's
// output (160,000 bytes saved at relu1's step), add1 overwrites conv3's output.
#pragma once

#include <functional>
#include <string>

#include "ir/graph.h"

namespace at::mem {

// Whether the node applies only element-wise basic kernels (relu, add).
bool is_elementwise(const Node& n);

// Index into n.inputs of the input n may overwrite, or -1: n is element-wise, the input is
// as large as the output (bytes) and dies_here(input name) holds (n is its last consumer,
// it is neither the network input nor a network output).
int inplace_input(const Graph& g, const Node& n,
                  const std::function<bool(const std::string&)>& dies_here);

}  // namespace at::mem
