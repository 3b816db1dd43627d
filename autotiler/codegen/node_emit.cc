#include "codegen/node_emit.h"

#include <algorithm>

namespace at {

std::string net_ident(const Graph& g) {
  // Stems the network's files and include guard must not take: the program's main.c, the C
  // headers the generated sources include with -I on their own folder, and the project
  // headers' include guards (<NET>_H).
  static const char* const kReserved[] = {
      "main",   "assert", "complex", "ctype",      "errno",  "fenv",   "float",  "inttypes",
      "iso646", "limits", "locale",  "math",       "setjmp", "signal", "stdarg", "stdbool",
      "stddef", "stdint", "stdio",   "stdlib",     "string", "tgmath", "time",   "wchar",
      "wctype", "rt_rt",  "bk_bk",   "rt_rt_host", "pmsis"};
  std::string n = c_ident(g.name.empty() ? "net" : g.name);
  for (const char* r : kReserved)
    if (n == r) return n + "_net";
  return n;
}

Names make_names(const Graph& g, const mem::MemoryPlan& mp) {
  Names nm;
  nm.net = net_ident(g);
  nm.NET = upper(nm.net);
  // The header's own L2 macros (network_h.cc) come first, so a buffer never takes them.
  std::vector<std::string> used = {nm.NET + "_L2_BYTES", nm.NET + "_L2_INPUT"};
  for (size_t b = 0; b < mp.buffers.size(); ++b) {
    std::string m = nm.NET + "_L2_" + upper(c_ident(mp.buffers[b].name));
    while (std::find(used.begin(), used.end(), m) != used.end()) m += strf("_%zu", b);
    used.push_back(m);
    nm.buffer_macro.push_back(m);
  }
  for (size_t t = 0; t < g.tensors.size() && t < mp.tensor_buffer.size(); ++t) {
    const bool view = t < mp.slice_of.size() && mp.slice_of[t] >= 0;
    if (!view) {
      nm.tensor_macro.push_back(nm.buffer_macro[size_t(mp.tensor_buffer[t])]);
      continue;
    }
    std::string m = nm.NET + "_L2_" + upper(c_ident(g.tensors[t].name));
    while (std::find(used.begin(), used.end(), m) != used.end()) m += strf("_T%zu", t);
    used.push_back(m);
    nm.tensor_macro.push_back(m);
  }
  for (size_t i = 0; i < g.nodes.size(); ++i)
    nm.node_fn.push_back(strf("node%zu_", i) + c_ident(g.nodes[i].name));
  return nm;
}

int tensor_index(const Graph& g, const std::string& name) {
  for (size_t i = 0; i < g.tensors.size(); ++i)
    if (g.tensors[i].name == name) return int(i);
  return -1;
}

const std::string& tensor_macro(const Graph& g, const mem::MemoryPlan& mp, const Names& nm,
                                const std::string& tensor) {
  const int ti = tensor_index(g, tensor);
  if (size_t(ti) < nm.tensor_macro.size()) return nm.tensor_macro[size_t(ti)];
  return nm.buffer_macro[size_t(mp.tensor_buffer[size_t(ti)])];
}

int64_t bias_in_buffer(const mem::MemoryPlan& mp, int n) {
  if (size_t(n) < mp.bias_offset_in_buffer.size()) return mp.bias_offset_in_buffer[size_t(n)];
  return mp.l3[size_t(n)].bias_offset - mp.l3[size_t(n)].weights_offset;
}

bool weights_chunked(const mem::MemoryPlan& mp, int n) {
  return size_t(n) < mp.stream.size() && mp.stream[size_t(n)].chunks > 1;
}

std::string chunk_weights_expr(const mem::MemoryPlan& mp, int n, const std::string& o0,
                               const std::string& per_out, const std::string& rest,
                               const std::string& cast) {
  const int ch = size_t(n) < mp.stream.size() ? mp.stream[size_t(n)].out_channels_per_chunk : 0;
  return strf("%snet_chunk(%s / %d) + ((int32_t)(%s %% %d) * %s%s)",
              cast.empty() ? "" : ("(" + cast + ")").c_str(), o0.c_str(), ch, o0.c_str(), ch,
              per_out.c_str(), rest.c_str());
}

void define(CWriter& w, const std::string& P, const char* name, int64_t v, const char* what) {
  w.line(strf("#define %s_%s %lld /* %s */", P.c_str(), name, static_cast<long long>(v), what));
}

void emit_l1_buffers(CWriter& w, const Tiling& t) {
  for (const L1Buffer& b : t.buffers) {
    const char* type = !b.ctype.empty()      ? b.ctype.c_str()
                       : b.name == "acc"     ? "int32_t"
                       : b.name == "scratch" ? "uint8_t"
                                             : "int16_t";
    std::string cmt = strf("%s: %lld bytes%s", b.what.c_str(), static_cast<long long>(b.bytes),
                           b.copies > 1 ? ", double-buffered" : "");
    if (b.copies == 1) {
      w.line(strf("%s* const l1_%s = (%s*)(l1 + %lld); /* %s */", type, b.name.c_str(), type,
                  static_cast<long long>(b.offset), cmt.c_str()));
    } else {
      w.line(strf("%s* const l1_%s[2] = {(%s*)(l1 + %lld), (%s*)(l1 + %lld)}; /* %s */", type,
                  b.name.c_str(), type, static_cast<long long>(b.offset), type,
                  static_cast<long long>(b.offset + b.bytes), cmt.c_str()));
    }
  }
}

std::string l1(const Tiling& t, const std::string& name, const std::string& idx) {
  const L1Buffer* b = t.buffer(name);
  if (!b) return "NULL";
  return b->copies > 1 ? "l1_" + name + "[" + idx + "]" : "l1_" + name;
}

void emit_rows_table(CWriter& w, const NodeEmit& e) {
  w.comment(
      "Row tiles: input rows [in_y0, in_y0 + in_rows), with pad_top / pad_bottom virtual zero\n"
      "rows, give conv_rows rows before pooling and output rows [out_y0, out_y0 + out_rows).");
  w.open_scope(strf("static const net_rows_t %s_rows[%s_NH] =", e.p.c_str(), e.P.c_str()));
  w.comment("in_y0, in_rows, pad_top, pad_bottom, conv_rows, out_y0, out_rows");
  for (int i = 0; i < e.t.n_h; ++i) {
    const int o0 = i * e.t.h_tile, o1 = std::min(e.nk.out.h, (i + 1) * e.t.h_tile);
    RowSpan r = row_span(e.nk, o0, o1);
    w.line(strf("{%d, %d, %d, %d, %d, %d, %d},", r.in_y0, r.in_rows, r.pad_top, r.pad_bottom,
                r.conv_rows, o0, o1 - o0));
  }
  w.close_scope(";");
}

void emit_pool_head(CWriter& w, const NodeEmit& e) {
  const NodeKernel& nk = e.nk;
  const Tiling& t = e.t;
  const std::string& P = e.P;
  w.comment(
      e.title +
      strf("\nTiling: %s, %lld bytes of L1.", e.label.c_str(), static_cast<long long>(t.l1_bytes)) +
      "\nSteps: channel tile a, row tile t (innermost); s = a * NH + t.");
  define(w, P, "C", nk.in.c, "channels");
  define(w, P, "H", nk.in.h, "input rows");
  define(w, P, "W", nk.in.w, "input columns");
  define(w, P, "HO", nk.out.h, "output rows");
  define(w, P, "WO", nk.out.w, "output columns");
  define(w, P, "C_T", t.kout_tile, "channels per tile");
  define(w, P, "NC", t.n_kout, "channel tiles");
  define(w, P, "NH", t.n_h, "row tiles");
  define(w, P, "STEPS", t.steps(), "NC * NH");
  define(w, P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
  w.blank();
  emit_rows_table(w, e);
  w.blank();
}

bool rows_contiguous(const NodeKernel& nk, const Tiling& t) {
  if (t.n_h != 1) return false;
  return row_span(nk, 0, nk.out.h).in_rows == nk.in.h;
}

void emit_fetch_rows(CWriter& w, const NodeEmit& e, const std::string& comment,
                     const std::vector<std::string>& head) {
  const char* P = e.P.c_str();
  w.comment(comment);
  w.open_scope(e.api.fetch_head(e.p + "_fetch_in", "const int16_t* in, int16_t* dst, int s"));
  for (const std::string& l : head) w.line(l);
  w.line(strf("const int16_t* src = in + ((int32_t)c0 * %s_H + r->in_y0) * %s_W;", P, P));
  if (rows_contiguous(e.nk, e.t))
    e.api.fetch_return(w, {true, "dst", "src", strf("(uint32_t)(cn * %s_H * %s_W * 2)", P, P)});
  else
    e.api.fetch_return(w,
                       {true, "dst", "src", strf("(uint32_t)(cn * r->in_rows * %s_W * 2)", P),
                        strf("%s_H * %s_W * 2", P, P),
                        strf("\n                          (uint32_t)(r->in_rows * %s_W * 2)", P)});
  w.close_scope();
  w.blank();
}

void emit_node_fn_head(CWriter& w, const NodeEmit& e) {
  w.comment(strf("Node %d %s on cluster core 0.", e.n, c_string(e.nd.name).c_str()));
  w.open_scope(strf("static void %s(void* arg)", e.fn().c_str()));
  w.line("net_ctx_t* ctx = (net_ctx_t*)arg;");
  w.line(strf("const int16_t* in = (const int16_t*)(ctx->l2 + %s); /* %s, %s */",
              e.in_macro(0).c_str(), comment_text(e.nd.inputs[0]).c_str(),
              to_string(e.nk.in).c_str()));
}

void emit_out_and_l1(CWriter& w, const NodeEmit& e) {
  w.line(strf("int16_t* out = (int16_t*)(ctx->l2 + %s); /* %s, %s */", e.out_macro().c_str(),
              comment_text(e.nd.output).c_str(), to_string(e.nk.out).c_str()));
  w.line("uint8_t* const l1 = (uint8_t*)" + e.api.l1_alloc(e.P + "_L1_BYTES") + ";");
  emit_l1_buffers(w, e.t);
  e.api.cluster_task_start(w);
}

void emit_step_state(CWriter& w, const NodeEmit& e, const std::vector<std::string>& dmas,
                     const char* args_type) {
  e.api.dma_vars(w, dmas);
  w.line("int out_busy[2] = {0, 0};");
  w.line(strf("%s args;", args_type));
  w.line("memset(&args, 0, sizeof args);");
  w.blank();
}

void emit_kout_row_loops(CWriter& w, const NodeEmit& e) {
  const char* P = e.P.c_str();
  const std::string& p = e.p;
  if (e.t.in_resident)
    e.api.fetch_now(w, p + "_fetch_in", "in, l1_in, 0", "in_dma");
  else
    e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[0], 0", "in_dma");
  w.open_scope(strf("for (int a = 0; a < %s_NKOUT; a++)", P));
  w.comment("K_out tiles: output channels [o0, o0 + on)");
  w.line(strf("const int o0 = a * %s_KOUT_T;", P));
  w.line(strf("const int on = net_min(%s_KOUT_T, %s_COUT - o0);", P, P));
  if (e.t.wmode == WeightsMode::kPerKout) {
    w.comment("This tile's weights; the next tile's load while this one computes.");
    w.line(net_wait(e, "w_dma"));
    e.api.fetch_call(w, p + "_fetch_w", "w, l1_w[(a + 1) & 1], a + 1", "w_dma",
                     strf("if (a + 1 < %s_NKOUT) ", P));
  }
  w.open_scope(strf("for (int t = 0; t < %s_NH; t++)", P));
  w.comment("Row tiles");
  w.line(strf("const net_rows_t* r = &%s_rows[t];", p.c_str()));
}

void emit_step_fetches(CWriter& w, const NodeEmit& e) {
  const char* P = e.P.c_str();
  const std::string& p = e.p;
  if (!e.t.in_resident) {
    w.comment("This step's input tile; the next one loads while the cores compute.");
    w.line(net_wait(e, "in_dma"));
    e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[(s + 1) & 1], s + 1", "in_dma",
                     strf("if (s + 1 < %s_STEPS) ", P));
  }
  if (e.t.wmode == WeightsMode::kPerStep) {
    w.line(net_wait(e, "w_dma"));
    e.api.fetch_call(w, p + "_fetch_w", "w, l1_w[(s + 1) & 1], s + 1", "w_dma",
                     strf("if (s + 1 < %s_STEPS) ", P));
  }
}

void emit_drain_and_free(CWriter& w, const NodeEmit& e, bool in_dma) {
  w.line(net_wait(e, "out_dma[0]", "if (out_busy[0]) "));
  w.line(net_wait(e, "out_dma[1]", "if (out_busy[1]) "));
  if (in_dma) w.line("(void)in_dma;");
  w.line(e.api.l1_free(e.P + "_L1_BYTES"));
  w.close_scope();
  w.blank();
}

void emit_out_tile(CWriter& w, const NodeEmit& e, const char* idx, const char* c0, const char* cn) {
  const char* P = e.P.c_str();
  const std::string h = strf("out_dma[%s & 1]", idx);
  if (e.t.n_h == 1)
    e.api.dma(w,
              {false, "y", strf("out + (int32_t)%s * %s_HO * %s_WO", c0, P, P),
               strf("(uint32_t)(%s * %s_HO * %s_WO * 2)", cn, P, P)},
              h);
  else
    e.api.dma(
        w,
        {false, "y", strf("out + ((int32_t)%s * %s_HO + r->out_y0) * %s_WO", c0, P, P),
         strf("\n                                    (uint32_t)(%s * r->out_rows * %s_WO * 2)", cn,
              P),
         strf("%s_HO * %s_WO * 2", P, P),
         strf("\n                                    (uint32_t)(r->out_rows * %s_WO * 2)", P)},
        h);
  w.line(strf("out_busy[%s & 1] = 1;", idx));
}

std::string net_wait(const NodeEmit& e, const std::string& h, const std::string& prefix) {
  return prefix + "net_wait(ctx, " + e.api.dma_ref(h) + ");";
}

void emit_bk_call(CWriter& w, const char* kernel, const std::vector<BkArg>& args) {
  for (const BkArg& a : args) w.line(strf("args.%s = %s;", a.field, a.c.c_str()));
  w.line(strf("net_fork(ctx, %s, &args);", kernel));
}

void emit_eltwise_tiles(CWriter& w, const NodeEmit& e, bool two, int elem_bytes, const char* x_type,
                        const std::function<void()>& compute) {
  const Tiling& t = e.t;
  const char* P = e.P.c_str();
  const std::string bytes = elem_bytes == 1 ? "" : strf(" * %d", elem_bytes);
  const std::string first = strf("(uint32_t)net_min(%s_E_T, %s_N)", P, P) + bytes;
  e.api.dma(w, {true, l1(t, "in", "0"), "in", first}, "in_dma");
  if (two) e.api.dma(w, {true, l1(t, "in2", "0"), "in2", first}, "in2_dma");
  w.open_scope(strf("for (int t = 0; t < %s_NT; t++)", P));
  w.comment("Element tiles: [e0, e0 + en)");
  w.line(strf("const int32_t e0 = (int32_t)t * %s_E_T;", P));
  w.line(strf("const int en = net_min(%s_E_T, (int)(%s_N - e0));", P, P));
  w.line(strf("%s* const x = %s;", x_type, l1(t, "in", "t & 1").c_str()));
  w.line(net_wait(e, "in_dma"));
  if (two) w.line(net_wait(e, "in2_dma"));
  if (t.n_h > 1) {
    w.open_scope(strf("if (t + 1 < %s_NT)", P));
    w.comment("The next tile loads while this one computes, once its buffer has drained.");
    w.line(strf("const int32_t e1 = e0 + %s_E_T;", P));
    w.line(strf("const uint32_t bytes = (uint32_t)net_min(%s_E_T, (int)(%s_N - e1))%s;", P, P,
                bytes.c_str()));
    w.line(net_wait(e, "out_dma[(t + 1) & 1]", "if (out_busy[(t + 1) & 1]) "));
    w.line("out_busy[(t + 1) & 1] = 0;");
    e.api.dma(w, {true, "l1_in[(t + 1) & 1]", "in + e1", "bytes"}, "in_dma");
    if (two) e.api.dma(w, {true, "l1_in2[(t + 1) & 1]", "in2 + e1", "bytes"}, "in2_dma");
    w.close_scope();
  }
  compute();
  e.api.dma(w, {false, "x", "out + e0", "(uint32_t)en" + bytes}, "out_dma[t & 1]");
  w.line("out_busy[t & 1] = 1;");
  w.close_scope();
}

void emit_eltwise(CWriter& w, const NodeEmit& e, int inputs, const char* kernel,
                  const std::vector<BkArg>& args) {
  const Tiling& t = e.t;
  const bool two = inputs == 2;
  w.comment(e.title +
            strf("\nTiling: %s, %lld bytes of L1; the result is computed in place in the input "
                 "tile.",
                 e.label.c_str(), static_cast<long long>(t.l1_bytes)));
  define(w, e.P, "N", e.nk.out.elems(), "elements");
  define(w, e.P, "E_T", t.h_tile, "elements per tile");
  define(w, e.P, "NT", t.n_h, "tiles");
  define(w, e.P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
  w.blank();
  emit_node_fn_head(w, e);
  if (two)
    w.line(strf("const int16_t* in2 = (const int16_t*)(ctx->l2 + %s); /* %s */",
                e.in_macro(1).c_str(), comment_text(e.nd.inputs[1]).c_str()));
  emit_out_and_l1(w, e);
  emit_step_state(
      w, e,
      two ? std::vector<std::string>{"in_dma", "in2_dma"} : std::vector<std::string>{"in_dma"},
      "bk_eltwise_args_t");
  emit_eltwise_tiles(w, e, two, 2, "int16_t", [&] { emit_bk_call(w, kernel, args); });
  emit_drain_and_free(w, e, false);
}

}  // namespace at
