// What the int8 kernel rows (ops/int8/, docs/int8.md) share: the row table, the C types of
// 8-bit tensors, the requantisation constants as C arrays, and the pieces of an int8 node
// function (its head, the output tile's DMA, the element-wise tile loop).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "ops/common.h"
#include "ops/op.h"
#include "quant/multiplier.h"
#include "tiling/build.h"

namespace at::int8 {

// The int8 kernel row of op k, or nullptr (ops/int8/table.cc).
const OpDef* kernel_row(OpKind k);

// "int8_t" or "uint8_t".
inline const char* ctype(bool is_unsigned) {
  return is_unsigned ? "uint8_t" : "int8_t";
}
// "uint8 1x200x200".
std::string typed(bool is_unsigned, const Shape& s);

// The clamp a fused ReLU / Clip epilogue leaves (op: the epilogue, nk->out_scale set).
void fuse_clamp(const Op& op, NodeKernel* nk);

// "static const int32_t <p>_m[n] = {...}; /* what */" (values 8 to a line).
void emit_array(CWriter& w, const char* type, const std::string& name,
                const std::vector<int64_t>& v, const std::string& what);
// The per-channel multipliers and shifts of r[c], as the arrays <p>_m and <p>_n.
void emit_requant_arrays(CWriter& w, const std::string& p, const std::vector<quant::Multiplier>& m);
// r[c] = s_in * sw[c] / s_out of node nd's weights.
std::vector<quant::Multiplier> channel_multipliers(const Node& nd, const NodeKernel& nk, int cout);

// The node function's opening: its comment, ctx, the first input `in` of its type.
void emit_fn_head(CWriter& w, const NodeEmit& e);
// The output pointer `out` and the node's L1 block with its buffers.
void emit_out_and_l1_8(CWriter& w, const NodeEmit& e);
// "out_dma[<idx> & 1] = ..." of a [cn][out_rows][WO] byte tile y back to L2.
void emit_out_tile8(CWriter& w, const NodeEmit& e, const char* idx, const char* c0, const char* cn);

// An element-wise int8 node: byte tiles in L1, in place in the input tile; kernel NULL: a
// copy (flatten, slice: the input from byte in_offset). prelude: lines before the node
// function; table: an L2 array the kernel reads from the L1 buffer "table".
void emit_eltwise8(CWriter& w, const NodeEmit& e, int inputs, const char* kernel,
                   const char* args_type, const std::vector<BkArg>& args, int64_t in_offset,
                   const std::vector<std::string>& prelude = {}, const std::string& table = "");

}  // namespace at::int8

namespace at::int8 {

// A cost row of the int8 kernels by name (CostTable::rows, "int8 <what>"), or defaults
// while the table has none (the figures of docs/int8.md's first measurements).
std::vector<double> cost_row8(const CostTable& tab, const std::string& name,
                              const std::vector<double>& defaults);
// The row's coefficients for calibration (added with the defaults when missing).
std::vector<double*> cost_row8_ptrs(CostTable* tab, const std::string& name,
                                    const std::vector<double>& defaults);

}  // namespace at::int8

namespace at::int8 {

// <p>_fetch_in(in, dst, s): the DMA of step s's input tile of bytes, channels [c0, c0 + cn)
// over the rows of row tile r; head: the C lines that define c0, cn and r.
void emit_fetch_rows8(CWriter& w, const NodeEmit& e, const std::string& comment,
                      const std::vector<std::string>& head);

}  // namespace at::int8
