// The verifier: everything the YAML structure cannot say. Names and edges (unique names,
// no dangling or forward/cyclic references), kernel compositions, kernel parameters against
// the input shapes, fractional bits and shifts, 32-bit sizes. It also infers every node's
// output tensor (shape, frac) and shift, appending the tensors to g->tensors.
#pragma once

#include "front/diag.h"
#include "front/source_map.h"
#include "ir/graph.h"

namespace at::front {

bool verify_graph(Graph* g, const SourceMap& src, Diag* d);

}  // namespace at::front
