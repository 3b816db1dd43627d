// Per-node counts for reports and cost models: MACs, parameters, bytes, shapes.
//
// MACs as the paper and DRONET.md count them: a conv costs cin*k*k per element of the
// conv's own output (before any pooling epilogue; padding taps included), a linear layer
// nin per output. Pool, ReLU and add count 0.
#pragma once

#include <cstdint>
#include <string>

#include "ir/graph.h"

namespace at {

struct NodeStats {
  int64_t macs = 0, params = 0, weight_bytes = 0, out_bytes = 0;
  Shape in, out;  // in: the first input's shape
};
NodeStats node_stats(const Graph& g, const Node& n);

// Sums over all nodes; conv_macs counts conv nodes only.
struct GraphStats {
  int64_t macs = 0, conv_macs = 0, params = 0, weight_bytes = 0, out_bytes = 0;
};
GraphStats graph_stats(const Graph& g);

// A node kernel in one short word for tables: ops joined by '+', e.g.
// "bias+conv5x5/2p2+pool2x2", "add+relu", "linear" (stride shown when not 1, for a pool
// when not its window; padding when not 0).
std::string describe(const Node& n);

}  // namespace at
