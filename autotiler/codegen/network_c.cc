#include "codegen/network_c.h"

#include "codegen/c_writer.h"
#include "codegen/l3_layout.h"
#include "codegen/network_fn.h"
#include "ops/op.h"

namespace at {

namespace {

// "---- node 3 "conv3": conv 3x3/2 pad 1 + relu, 32x50x50 -> 32x25x25"
std::string title(const Node& nd, int n, const NodeKernel& nk) {
  std::string s;
  for (const Op& op : nd.ops) {
    if (!s.empty()) s += " + ";
    s += to_string(op.kind);
    s += op_def(op.kind).note(op);
  }
  if (nk.int8)
    return strf("---- node %d %s: ", n, c_string(nd.name).c_str()) + s + ", " +
           (nk.in_unsigned ? "uint8 " : "int8 ") + to_string(nk.in) + " -> " +
           (nk.out_unsigned ? "uint8 " : "int8 ") + to_string(nk.out);
  return strf("---- node %d %s: ", n, c_string(nd.name).c_str()) + s + ", " + to_string(nk.in) +
         " -> " + to_string(nk.out);
}

}  // namespace

std::string emit_network_c(const NetCtx& c) {
  const Graph& g = c.g;
  const std::string& N = c.names.NET;
  const std::string& n = c.names.net;
  CWriter w = start_file(c.opt,
                         "\nOne function per node kernel (tile loops, double-buffered DMA, a fork "
                         "of the basic\nkernel per tile) and the network function.");
  const Api& api = c.api();
  w.line("#include <string.h>");
  w.blank();
  w.line("#include \"bk/bk.h\"");
  if (c.int8()) w.line("#include \"bk/bk8.h\"");
  if (api.pmsis()) w.line("#include \"bsp/ram.h\"");
  w.line(strf("#include \"%s.h\"", n.c_str()));
  w.line(strf("#include \"%s\"", api.header()));
  w.blank();
  w.line(
      strf("#define NET_CORES %d /* cluster cores every basic kernel is forked on */", c.tp.cores));
  w.blank();
  // L2 buffers.
  w.comment(strf("L2 buffers (%s plan, %lld bytes in all): offsets in the L2 block.",
                 c.mp.plan.planner.c_str(), static_cast<long long>(c.mp.plan.peak)));
  for (size_t b = 0; b < c.mp.buffers.size(); ++b) {
    const mem::Buffer& buf = c.mp.buffers[b];
    const mem::Placement& pl = c.mp.plan.place[b];
    const char* kind = buf.kind == mem::BufferKind::kWeights ? "weights + bias"
                       : buf.kind == mem::BufferKind::kInput ? "network input"
                                                             : "feature map";
    w.line(strf("#define %s %lldu /* %s, %s, %lld bytes, stack %d, steps %d..%d */",
                c.names.buffer_macro[b].c_str(), static_cast<long long>(pl.offset),
                comment_text(c_string(buf.name)).c_str(), kind, static_cast<long long>(buf.size),
                pl.stack, buf.first, buf.last));
  }
  for (size_t t = 0; t < g.tensors.size(); ++t) {
    if (t >= c.mp.slice_of.size() || c.mp.slice_of[t] < 0) continue;
    w.line(strf("#define %s %lldu /* %s, slice of %s at +%lld, %lld bytes */",
                c.names.tensor_macro[t].c_str(),
                static_cast<long long>(mem::tensor_address(c.mp, int(t))),
                comment_text(c_string(g.tensors[t].name)).c_str(),
                comment_text(c_string(g.tensors[size_t(c.mp.slice_of[t])].name)).c_str(),
                static_cast<long long>(c.mp.tensor_offset[t]),
                static_cast<long long>(g.tensors[t].bytes())));
  }
  w.blank();
  emit_l3_defines(w, c);
  w.comment("State shared by the FC and cluster core 0 during one layer.");
  w.open_scope("typedef struct");
  w.line("uint8_t* l2;        /* the network's L2 block */");
  w.line("uint32_t dma_stall; /* cycles core 0 waited for DMA */");
  w.line("uint32_t compute;   /* cycles in forks */");
  w.close_scope(" net_ctx_t;");
  w.blank();
  w.comment("One row tile of a conv or pool node (see the tables below).");
  w.open_scope("typedef struct");
  w.line("uint16_t in_y0, in_rows, pad_top, pad_bottom, conv_rows, out_y0, out_rows;");
  w.close_scope(" net_rows_t;");
  w.blank();
  w.line("static inline int net_min(int a, int b) { return a < b ? a : b; }");
  w.blank();
  api.net_helpers(w);
  emit_stream_support(w, c.mp, api);
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const NodeTiling& nt = c.tp.nodes[i];
    NodeEmit e{g,
               c.mp,
               c.names,
               int(i),
               g.nodes[i],
               nt.nk,
               nt.best,
               strf("N%zu", i),
               strf("n%zu", i),
               title(g.nodes[i], int(i), nt.nk),
               nt.best.label(),
               api};
    kernel_def(nt.nk.kind, nt.nk.int8).emit(w, e);
  }
  // Names and outputs.
  w.open_scope(strf("const char* const %s_layer_names[%s_NB_LAYERS] =", n.c_str(), N.c_str()));
  for (const Node& nd : g.nodes) w.line(c_string(nd.name) + ",");
  w.close_scope(";");
  w.open_scope(strf("const char* const %s_output_names[%s_NB_OUTPUTS] =", n.c_str(), N.c_str()));
  for (const std::string& o : g.outputs) w.line(c_string(o) + ",");
  w.close_scope(";");
  w.open_scope(strf("const uint32_t %s_output_offsets[%s_NB_OUTPUTS] =", n.c_str(), N.c_str()));
  for (const std::string& o : g.outputs) w.line(tensor_macro(g, c.mp, c.names, o) + ",");
  w.close_scope(";");
  w.open_scope(strf("const uint32_t %s_output_elems[%s_NB_OUTPUTS] =", n.c_str(), N.c_str()));
  for (const std::string& o : g.outputs)
    w.line(strf("%lldu,", static_cast<long long>(g.tensor(o)->shape.elems())));
  w.close_scope(";");
  if (c.int8()) {
    // Which 8-bit tensors are signed: the program reads each as int8_t or uint8_t.
    w.open_scope(strf("const uint8_t %s_layer_signed[%s_NB_LAYERS] =", n.c_str(), N.c_str()));
    for (const Node& nd : g.nodes)
      w.line(strf("%d, /* %s */", g.tensor(nd.output)->dtype == DType::kInt8,
                  to_string(g.tensor(nd.output)->dtype)));
    w.close_scope(";");
    w.open_scope(strf("const uint8_t %s_output_signed[%s_NB_OUTPUTS] =", n.c_str(), N.c_str()));
    for (const std::string& o : g.outputs)
      w.line(
          strf("%d, /* %s */", g.tensor(o)->dtype == DType::kInt8, to_string(g.tensor(o)->dtype)));
    w.close_scope(";");
  }
  w.blank();
  // The network function (network_fn.h).
  emit_network_fn(w, NetworkFnInput{g, c.tp, c.mp, n, c.names.buffer_macro, c.names.tensor_macro,
                                    c.names.node_fn, api});
  return w.str();
}

}  // namespace at
