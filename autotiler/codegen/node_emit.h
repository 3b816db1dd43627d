// What an op's node function is emitted from (ops/<op>.cc, OpDef::emit), and the pieces the
// node functions share: the macros of the node's constants, its L1 buffers, its row-tile
// table, its L2 tensors and weights as the memory plan places them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "codegen/api.h"
#include "codegen/bk_call.h"
#include "codegen/c_writer.h"
#include "ir/graph.h"
#include "memory/memory_plan.h"
#include "tiling/tiling.h"

namespace at {

// The names of the generated network: its C identifier, the macro of every L2 buffer and
// the function of every node.
struct Names {
  std::string net;                        // dronet
  std::string NET;                        // DRONET
  std::vector<std::string> buffer_macro;  // per memory-plan buffer
  std::vector<std::string> node_fn;       // per node: node3_conv3
  // Per graph tensor, the macro of its L2 address: its buffer's, or for a view (a slice of
  // a concat's output, memory_plan.h) one of its own.
  std::vector<std::string> tensor_macro;
};
// The network's C name (files <net>.h, <net>.c, functions <net>_*): the graph's name as an
// identifier, never one that collides with the program's other files or headers.
std::string net_ident(const Graph& g);
Names make_names(const Graph& g, const mem::MemoryPlan& mp);

int tensor_index(const Graph& g, const std::string& name);
// The macro of the L2 buffer holding a tensor.
const std::string& tensor_macro(const Graph& g, const mem::MemoryPlan& mp, const Names& nm,
                                const std::string& tensor);
// Where the bias starts inside node n's weights+bias buffer in L2.
int64_t bias_in_buffer(const mem::MemoryPlan& mp, int n);
// Whether node n's weights come to L2 in chunks (memory/weight_streaming.h).
bool weights_chunked(const mem::MemoryPlan& mp, int n);
// The expression node n's weight fetch uses for the weights of output channel `o0`
// (a C expression of type int), input-channel offset expression `rest` (taps, added):
// "net_chunk(o0 / CH) + (int32_t)(o0 % CH) * <per_out> + rest" for a chunked node; cast: a
// pointer type the slot is read as ("const int8_t*": per_out counts bytes), or empty.
std::string chunk_weights_expr(const mem::MemoryPlan& mp, int n, const std::string& o0,
                               const std::string& per_out, const std::string& rest,
                               const std::string& cast = "");

struct NodeEmit {
  const Graph& g;
  const mem::MemoryPlan& mp;
  const Names& names;
  int n;
  const Node& nd;
  const NodeKernel& nk;
  const Tiling& t;
  std::string P, p;  // the node's macro and static prefixes: N3, n3
  // "---- node 3 "conv3": conv 3x3/2 pad 1 + relu, 32x50x50 -> 32x25x25" and t.label().
  std::string title, label;
  const Api& api;  // the runtime calls' text (codegen/api.h)

  const std::string& fn() const { return names.node_fn[size_t(n)]; }
  const std::string& in_macro(size_t k) const { return tensor_macro(g, mp, names, nd.inputs[k]); }
  const std::string& out_macro() const { return tensor_macro(g, mp, names, nd.output); }
  const std::string& weights_macro() const {
    return names.buffer_macro[size_t(mp.weight_buffer[size_t(n)])];
  }
};

// "#define N3_<name> <v> /* what */"
void define(CWriter& w, const std::string& P, const char* name, int64_t v, const char* what);
// Declares the node's L1 pointers, one comment each.
void emit_l1_buffers(CWriter& w, const Tiling& t);
// The expression of L1 buffer `name` (copy idx when double-buffered), or NULL.
std::string l1(const Tiling& t, const std::string& name, const std::string& idx);
// The row-tile table of a node with rows (net_rows_t <p>_rows[NH]).
void emit_rows_table(CWriter& w, const NodeEmit& e);
// A pooling node's head (max-pool, Fixed16 or int8): its comment, the shape and tiling
// defines and the row-tile table.
void emit_pool_head(CWriter& w, const NodeEmit& e);
// Input rows cover the whole map in one piece (a contiguous 1D transfer per channel block).
bool rows_contiguous(const NodeKernel& nk, const Tiling& t);
// <p>_fetch_in(in, dst, s): the DMA of step s's input tile, channels [c0, c0 + cn) over
// the rows of row tile r; head: the C lines that define c0, cn and r.
void emit_fetch_rows(CWriter& w, const NodeEmit& e, const std::string& comment,
                     const std::vector<std::string>& head);
// The node function's opening: its comment, `ctx` and the first input `in`.
void emit_node_fn_head(CWriter& w, const NodeEmit& e);
// The output pointer `out` and the node's L1 block with its buffers.
void emit_out_and_l1(CWriter& w, const NodeEmit& e);
// The node function's DMA ids (each of `dmas`, and the two output transfers with their busy
// flags) and its basic-kernel argument struct of type args_type, zeroed.
void emit_step_state(CWriter& w, const NodeEmit& e, const std::vector<std::string>& dmas,
                     const char* args_type);
// The node function's end: the output DMAs drained, L1 freed.
void emit_drain_and_free(CWriter& w, const NodeEmit& e, bool in_dma);
// A conv node function's first input tile (its DMA started, or done when resident), then its
// loops over K_out tiles a (channels [o0, o0 + on); weights per K_out
// tile waited for, the next tile's started) and row tiles t (r); both scopes left open.
void emit_kout_row_loops(CWriter& w, const NodeEmit& e);
// Step s's transfers in those loops: its input tile waited for and the next step's started
// (unless resident), and likewise its weights when they come per step.
void emit_step_fetches(CWriter& w, const NodeEmit& e);
// "out_dma[<i> & 1] = ..." of a [cn][rows][WO] output tile back to L2.
void emit_out_tile(CWriter& w, const NodeEmit& e, const char* idx, const char* c0, const char* cn);

// "net_wait(ctx, <handle h>);" with prefix (e.g. "if (out_busy[o & 1]) ").
std::string net_wait(const NodeEmit& e, const std::string& h, const std::string& prefix = "");

// A basic kernel's call: its argument assignments, then the fork on the team.
void emit_bk_call(CWriter& w, const char* kernel, const std::vector<BkArg>& args);

// The tile loop of an element-wise node: tile t's inputs in l1_in[t & 1] (and l1_in2), the
// next tile's fetched while compute() writes its call, the result x (type x_type) in place
// back to out + e0; elem_bytes per element.
void emit_eltwise_tiles(CWriter& w, const NodeEmit& e, bool two, int elem_bytes, const char* x_type,
                        const std::function<void()>& compute);

// An element-wise node (relu, add): tiles of contiguous elements, computed in place in the
// input tile; `kernel` is the basic kernel, args its arguments (ops/<op>.cc).
void emit_eltwise(CWriter& w, const NodeEmit& e, int inputs, const char* kernel,
                  const std::vector<BkArg>& args);

}  // namespace at
