// What the parser knows about where things are in the file, beyond the IR's own locs, so the
// verifier can point at the exact item it rejects. Internal to the front end.
#pragma once

#include <vector>

#include "ir/graph.h"

namespace at::front {

struct NodeSource {
  std::vector<Loc> input_locs;  // one per Node::inputs entry
  Loc output_loc;               // the output tensor's name
  bool output_frac_given = false;
  int output_frac = 0;
  Loc output_frac_loc;
  bool output_dtype_given = false;
  DType output_dtype = DType::kFixed16;
  Loc output_dtype_loc;
  bool output_scale_given = false;
  float output_scale = 0;
  Loc output_scale_loc;
  int cout = 0;  // conv `out` or linear `out`; 0 for the other kinds
  Loc body_loc;  // the `body` key, for composition errors without an op to point at
  Loc weights_frac_loc, bias_frac_loc;
  Loc weights_key_loc, bias_key_loc;  // the `weights` and `bias` keys
};

struct SourceMap {
  std::vector<NodeSource> nodes;  // like Graph::nodes
  bool outputs_given = false;
  std::vector<Loc> output_locs;  // like Graph::outputs when given
  Loc nodes_loc;
};

}  // namespace at::front
