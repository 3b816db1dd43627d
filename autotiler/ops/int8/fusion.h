// The int8 fusion rule of tiling/fuse8.h: a max_pool, relu or clip node c that alone reads
// node p's output at the same scale merges into p when p's int8 kernel row takes c's op as
// an epilogue and the merged clamp is exactly the two nodes' (p's output type does not cut
// c's range).
#pragma once

#include "ir/graph.h"

namespace at::int8 {

bool is8(const Tensor& t);
// Whether c (reading p's output, which nothing else reads) merges into p.
bool can_fuse(const Graph& g, const Node& p, const Node& c);
// p with c's body op as an epilogue, writing c's output; named "p+c".
void fuse_into(Node* p, const Node& c);

}  // namespace at::int8
