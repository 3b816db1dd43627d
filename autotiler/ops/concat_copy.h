// The concat node's kernel, for fixed16 (ops/concat.cc) and int8 (ops/int8/concat8.cc). Its
// producers write the placed inputs into their slices of the output (ops/placement.h); the
// node copies the others, each through L1 in tiles of E_T elements, the next tile's DMA
// overlapping the current one's write-back. An int8 input of another scale or type than the
// output is requantised in L1 on the way (bk8_act, the int8 reference's concat bit for bit).
// A concat whose inputs are all placed runs no kernel: its node function is a comment.
//
// Example: cat = concat(a, x) with x the network input, fixed16 2x4x4 each: a is placed at
// element 0 of cat, x is copied by cat's node function to element 32 (n<i>_copy(ctx, l1_in,
// x, out + 32, 32)).
#pragma once

#include <string>
#include <vector>

#include "codegen/c_writer.h"
#include "codegen/node_emit.h"
#include "tiling/cost_model.h"
#include "tiling/node_kernel.h"
#include "tiling/tiling.h"

namespace at {

// For check_kernel: what node n copies (NodeKernel::copy_elems, copy_requant).
void concat_copies(const Graph& g, int n, NodeKernel* nk);

// Tiles of E_T elements, 4-byte aligned unless one tile holds the largest copied input; a
// concat that copies nothing has one tiling of no tiles.
std::vector<Tiling> concat_tilings(const NodeKernel& nk);
// The L1 buffer and the cost: DMA in and out per tile; fixed + per_elem * elements per core
// for each fork of a requantising copy (int8).
bool complete_concat(const NodeKernel& nk, const CostTable& tab, double fixed, double per_elem,
                     Tiling* t);
std::string concat_label(const Tiling& t);
// The node function (a comment alone when nothing is copied) and its copy helper.
void emit_concat(CWriter& w, const NodeEmit& e);

}  // namespace at
