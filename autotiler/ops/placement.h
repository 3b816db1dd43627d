// Concat by placement. A node whose body places its inputs (OpDef::places_inputs: concat) has
// an output that is its inputs one after the other; tensors are channel-major [c][h][w], so
// input k is the contiguous block that starts at (the channels before it) * H * W elements.
// Where it can, each input's producer writes straight into that slice: the input is a view
// of the output's L2 buffer and the node moves nothing. Where it cannot, the node copies the
// input into its slice. The decision depends on the graph alone (not on the planner or the
// tiling), so the tiler's cost, the memory plan and the emitted code agree.
//
// An input is copied when it is
//   - the network input (it arrives from L3 or the camera in a buffer of its own);
//   - the same tensor as an earlier input of the node (a tensor has one address);
//   - already a slice of an earlier placing node's output (in graph order);
//   - of another type or scale than the output (int8: the copy requantises or clamps it).
// An output that is itself placed in a later node (nested concats) takes its slices with it:
// they become slices of the outer buffer.
//
// Example: c = concat(a, x, a) of 2x4x4 fixed16 tensors, x the network input: a is placed
// at byte 0 of c; x is copied to byte 64 (the network input); the second a is copied to byte
// 128 (the same tensor as input 0).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at {

struct InputPlacement {
  bool placed = false;  // a view: its producer writes it into the slice
  int64_t offset = 0;   // bytes from the start of the node's output
  int64_t bytes = 0;
  std::string why;  // copied: why it cannot be placed
};

// Per node (graph order), per input for a placing node; empty for the other nodes.
std::vector<std::vector<InputPlacement>> place_inputs(const Graph& g);

// Whether node n places its inputs (its body op's row says so).
bool places_inputs(const Node& n);
// Whether a placing node's inputs are all placed (it runs no kernel); false for none.
bool all_placed(const std::vector<InputPlacement>& inputs);

}  // namespace at
