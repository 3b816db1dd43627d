// Pass: choose the execution order among the valid (topological) orders of a graph so that
// the most bytes live at once (feature maps plus the running node's weights+bias) is
// least. Results stay bit-exact: only the order of independent nodes changes.
//
// Exact dynamic programming over the sets of nodes already run (the live bytes depend only
// on that set), for graphs of at most 64 nodes and a bounded number of such sets; beyond,
// the graph order is kept. Every suffix of the chosen order has its least peak too (so later
// peaks drop even when an earlier one dominates); among equal choices the lowest node index
// runs first, and the graph order is kept unless the result is strictly better.
//
// Example, DroNet: the 1x1 shortcut conv (layer 4) reads layer 0's pre-ReLU output; run
// first after layer 0, it lets that 160,000-byte map die before the ReLU's consumers run:
// order 0,4,1,2,3,5,... lowers the live peak from 378,496 to 360,000 bytes (and running
// conv10 before conv9 lowers conv9's step from 341,888 to 332,800 bytes).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::mem {

// Most bytes live at one step when running g's nodes in order (sizes rounded to align).
// inplace: count element-wise nodes as writing over an input that dies there (inplace.h).
int64_t order_live_peak(const Graph& g, const std::vector<int>& order, int64_t align,
                        bool inplace = false);

// Fills order (order[step] = node index). Fails only on a graph with a cycle or an unknown
// tensor.
bool choose_order(const Graph& g, int64_t align, std::vector<int>* order, std::string* err,
                  bool inplace = false);

// The same graph with its nodes in the given order (tensors: the input first, then the
// node outputs in the new node order), so passes that follow node order follow it too.
Graph reorder_graph(const Graph& g, const std::vector<int>& order);

}  // namespace at::mem
