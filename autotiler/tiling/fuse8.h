// The int8 graphs' node fusion before tiling: a max_pool, relu or clip node that alone reads
// a conv's (or an add's) output at the same scale becomes an epilogue of that node, when its
// kernel row takes it (OpDef::epilogues of ops/int8/) and the merged node's clamp is exactly
// the two nodes' (the producer's type does not cut the consumer's range). The requantisation
// is non-decreasing, so pooling and clamping the conv's sums gives the same bits as the two
// nodes (docs/int8.md, "Fusion"): the integer reference agrees on the fused graph.
// PULP-DroNet v2: conv1 + its max-pool (the fast one-channel 5x5/2 + pool path) and every
// Clip(0, 6) whose scale is its conv's.
#pragma once

#include <vector>

#include "ir/graph.h"

namespace at {

// The fused graph of g (g itself when nothing fuses or g is not int8); origin[i]: the
// node of g that node i of the result comes from (its weights and bias).
Graph fuse_int8_epilogues(const Graph& g, std::vector<int>* origin);

}  // namespace at
