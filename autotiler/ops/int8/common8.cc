#include "ops/int8/common8.h"

#include <algorithm>

#include "ref/int8_ops.h"
#include "tiling/build.h"

namespace at::int8 {

std::string typed(bool is_unsigned, const Shape& s) {
  return std::string(is_unsigned ? "uint8 " : "int8 ") + to_string(s);
}

void fuse_clamp(const Op& op, NodeKernel* nk) {
  ref::int8::Clamp c{nk->lo, nk->hi};
  if (op.kind == OpKind::kRelu) c = ref::int8::with_relu(c);
  if (op.kind == OpKind::kClip) c = ref::int8::with_clip(c, op.lo, op.hi, nk->out_scale);
  nk->lo = c.lo;
  nk->hi = c.hi;
}

void emit_array(CWriter& w, const char* type, const std::string& name,
                const std::vector<int64_t>& v, const std::string& what) {
  w.line(strf("static const %s %s[%zu] = { /* %s */", type, name.c_str(), v.size(), what.c_str()));
  for (size_t i = 0; i < v.size(); i += 8) {
    std::string l = "   ";
    for (size_t j = i; j < std::min(v.size(), i + 8); ++j)
      l += strf(" %lld%s,", static_cast<long long>(v[j]),
                std::string(type) == "uint32_t" ? "u" : "");
    w.line(l);
  }
  w.line("};");
}

void emit_requant_arrays(CWriter& w, const std::string& p,
                         const std::vector<quant::Multiplier>& m) {
  std::vector<int64_t> mv, nv;
  for (const quant::Multiplier& x : m) {
    mv.push_back(x.m);
    nv.push_back(x.n);
  }
  emit_array(w, "int32_t", p + "_m", mv,
             "requantisation multipliers M[c] (int32): r[c] = M[c] * 2^-n[c]");
  emit_array(w, "uint8_t", p + "_n", nv, "requantisation shifts n[c] (uint8)");
}

std::vector<quant::Multiplier> channel_multipliers(const Node& nd, const NodeKernel& nk, int cout) {
  const std::vector<float>& sw = nd.weights->scale;
  std::vector<quant::Multiplier> m(static_cast<size_t>(cout));
  for (int co = 0; co < cout; ++co) {
    const double s = double(sw.size() == 1 ? sw[0] : sw[size_t(co)]);
    m[size_t(co)] = quant::multiplier_shift(nk.in_scale * s / nk.out_scale);
  }
  return m;
}

void emit_fn_head(CWriter& w, const NodeEmit& e) {
  const char* t = ctype(e.nk.in_unsigned);
  w.comment(strf("Node %d %s on cluster core 0.", e.n, c_string(e.nd.name).c_str()));
  w.open_scope(strf("static void %s(void* arg)", e.fn().c_str()));
  w.line("net_ctx_t* ctx = (net_ctx_t*)arg;");
  w.line(strf("const %s* in = (const %s*)(ctx->l2 + %s); /* %s, %s */", t, t, e.in_macro(0).c_str(),
              comment_text(e.nd.inputs[0]).c_str(), typed(e.nk.in_unsigned, e.nk.in).c_str()));
}

void emit_out_and_l1_8(CWriter& w, const NodeEmit& e) {
  const char* t = ctype(e.nk.out_unsigned);
  w.line(strf("%s* out = (%s*)(ctx->l2 + %s); /* %s, %s */", t, t, e.out_macro().c_str(),
              comment_text(e.nd.output).c_str(), typed(e.nk.out_unsigned, e.nk.out).c_str()));
  w.line("uint8_t* const l1 = (uint8_t*)" + e.api.l1_alloc(e.P + "_L1_BYTES") + ";");
  emit_l1_buffers(w, e.t);
  e.api.cluster_task_start(w);
}

void emit_out_tile8(CWriter& w, const NodeEmit& e, const char* idx, const char* c0,
                    const char* cn) {
  const char* P = e.P.c_str();
  const std::string h = strf("out_dma[%s & 1]", idx);
  if (e.t.n_h == 1)
    e.api.dma(w,
              {false, "y", strf("out + (int32_t)%s * %s_HO * %s_WO", c0, P, P),
               strf("(uint32_t)(%s * %s_HO * %s_WO)", cn, P, P)},
              h);
  else
    e.api.dma(
        w,
        {false, "y", strf("out + ((int32_t)%s * %s_HO + r->out_y0) * %s_WO", c0, P, P),
         strf("\n                                    (uint32_t)(%s * r->out_rows * %s_WO)", cn, P),
         strf("%s_HO * %s_WO", P, P),
         strf("\n                                    (uint32_t)(r->out_rows * %s_WO)", P)},
        h);
  w.line(strf("out_busy[%s & 1] = 1;", idx));
}

std::vector<Tiling> eltwise_tilings8(const NodeKernel& nk) {
  const int n_el = int(nk.out.elems());
  std::vector<Tiling> v;
  for (int c : tile_sizes(n_el)) {
    const int e = c == n_el ? c : std::min(n_el, (c + 3) / 4 * 4);  // word-aligned tiles
    if (!v.empty() && v.back().h_tile == e) continue;
    Tiling t;
    t.h_tile = e;
    v.push_back(t);
  }
  return v;
}

bool complete_eltwise8(const NodeKernel& nk, const CostTable& tab, int inputs, double fixed,
                       double per_elem, Tiling* t) {
  const int64_t n = nk.out.elems();
  if (t->h_tile < 1 || t->h_tile > n) return false;
  t->scheme = Scheme::kSpatial;
  t->n_h = ceil_div(n, t->h_tile);
  t->kin_tile = t->kout_tile = 1;
  t->n_kin = t->n_kout = 1;
  t->in_resident = t->n_h == 1;
  t->wmode = WeightsMode::kNone;
  const int copies = t->n_h > 1 ? 2 : 1;
  add_buffer(t, "in", "input tile (bytes), result computed in place", t->h_tile, copies);
  t->buffers.back().ctype = "uint8_t";
  if (inputs == 2) {
    add_buffer(t, "in2", "second input tile (bytes)", t->h_tile, copies);
    t->buffers.back().ctype = "uint8_t";
  }
  // As tiling/build.h's element-wise cost with 1-byte elements: per tile the kernel's
  // fixed + per-element cost, the DMA of the next tile overlapped.
  TileCost c;
  std::vector<int> sizes;
  for (const Part& p : parts(int(n), t->h_tile)) sizes.insert(sizes.end(), size_t(p.count), p.size);
  auto in = [&](size_t k) {
    return k < sizes.size() ? dma_engine_cycles(tab, int64_t(sizes[k]) * inputs, 0) : 0.0;
  };
  auto out = [&](size_t k) { return dma_engine_cycles(tab, int64_t(sizes[k]), 0); };
  if (!sizes.empty()) c.dma_exposed += in(0) + out(sizes.size() - 1);
  for (size_t k = 0; k < sizes.size(); ++k) {
    const double comp = fixed + per_elem * ceil_div(sizes[k], t->cores);
    c.compute += comp;
    c.features.v[0] += 1;
    c.features.v[1] += ceil_div(sizes[k], t->cores);
    c.fixed += tab.step + (inputs + 1) * tab.dma_setup;
    c.dma_exposed += std::max(0.0, in(k + 1) + (k > 0 ? out(k - 1) : 0.0) - comp);
  }
  t->cost = c;
  return true;
}

void emit_eltwise8(CWriter& w, const NodeEmit& e, int inputs, const char* kernel,
                   const char* args_type, const std::vector<BkArg>& args, int64_t in_offset,
                   const std::vector<std::string>& prelude, const std::string& table) {
  const Tiling& t = e.t;
  const bool two = inputs == 2;
  const char* P = e.P.c_str();
  w.comment(e.title + strf("\nTiling: %s, %lld bytes of L1; %s", e.label.c_str(),
                           static_cast<long long>(t.l1_bytes),
                           kernel ? "the result is computed in place in the input tile."
                                  : "the bytes go through L1 unchanged."));
  define(w, e.P, "N", e.nk.out.elems(), "elements (bytes)");
  define(w, e.P, "E_T", t.h_tile, "elements per tile");
  define(w, e.P, "NT", t.n_h, "tiles");
  define(w, e.P, "L1_BYTES", t.l1_bytes, "L1 block of this node");
  w.blank();
  for (const std::string& l : prelude) w.line(l);
  if (!prelude.empty()) w.blank();
  emit_fn_head(w, e);
  if (in_offset) w.line(strf("in += %lld; /* the slice's first element */", (long long)in_offset));
  if (two) {
    const char* t2 = ctype(e.nk.in2_unsigned);
    w.line(strf("const %s* in2 = (const %s*)(ctx->l2 + %s); /* %s, %s */", t2, t2,
                e.in_macro(1).c_str(), comment_text(e.nd.inputs[1]).c_str(),
                typed(e.nk.in2_unsigned, e.nk.out).c_str()));
  }
  emit_out_and_l1_8(w, e);
  e.api.dma_vars(
      w, two ? std::vector<std::string>{"in_dma", "in2_dma"} : std::vector<std::string>{"in_dma"});
  w.line("int out_busy[2] = {0, 0};");
  if (kernel) {
    w.line(strf("%s args;", args_type));
    w.line("memset(&args, 0, sizeof args);");
  }
  w.blank();
  if (!table.empty()) {
    w.line(strf("memcpy(l1_table, %s, sizeof %s); /* the cores read it at random */", table.c_str(),
                table.c_str()));
  }
  e.api.dma(w, {true, l1(t, "in", "0"), "in", strf("(uint32_t)net_min(%s_E_T, %s_N)", P, P)},
            "in_dma");
  if (two)
    e.api.dma(w, {true, l1(t, "in2", "0"), "in2", strf("(uint32_t)net_min(%s_E_T, %s_N)", P, P)},
              "in2_dma");
  w.open_scope(strf("for (int t = 0; t < %s_NT; t++)", P));
  w.comment("Element tiles: [e0, e0 + en)");
  w.line(strf("const int32_t e0 = (int32_t)t * %s_E_T;", P));
  w.line(strf("const int en = net_min(%s_E_T, (int)(%s_N - e0));", P, P));
  w.line(strf("uint8_t* const x = %s;", l1(t, "in", "t & 1").c_str()));
  w.line(net_wait(e, "in_dma"));
  if (two) w.line(net_wait(e, "in2_dma"));
  if (t.n_h > 1) {
    w.open_scope(strf("if (t + 1 < %s_NT)", P));
    w.comment("The next tile loads while this one computes, once its buffer has drained.");
    w.line(strf("const int32_t e1 = e0 + %s_E_T;", P));
    w.line(strf("const uint32_t bytes = (uint32_t)net_min(%s_E_T, (int)(%s_N - e1));", P, P));
    w.line(net_wait(e, "out_dma[(t + 1) & 1]", "if (out_busy[(t + 1) & 1]) "));
    w.line("out_busy[(t + 1) & 1] = 0;");
    e.api.dma(w, {true, "l1_in[(t + 1) & 1]", "in + e1", "bytes"}, "in_dma");
    if (two) e.api.dma(w, {true, "l1_in2[(t + 1) & 1]", "in2 + e1", "bytes"}, "in2_dma");
    w.close_scope();
  }
  if (kernel) {
    for (const BkArg& a : args) w.line(strf("args.%s = %s;", a.field, a.c.c_str()));
    w.line(strf("net_fork(ctx, %s, &args);", kernel));
  }
  e.api.dma(w, {false, "x", "out + e0", "(uint32_t)en"}, "out_dma[t & 1]");
  w.line("out_busy[t & 1] = 1;");
  w.close_scope();
  emit_drain_and_free(w, e, false);
}

}  // namespace at::int8

namespace at::int8 {

std::vector<double> cost_row8(const CostTable& tab, const std::string& name,
                              const std::vector<double>& defaults) {
  auto it = tab.rows.find(name);
  return it != tab.rows.end() && it->second.size() == defaults.size() ? it->second : defaults;
}

std::vector<double*> cost_row8_ptrs(CostTable* tab, const std::string& name,
                                    const std::vector<double>& defaults) {
  std::vector<double>& r = tab->rows[name];
  if (r.size() != defaults.size()) r = defaults;
  std::vector<double*> p;
  for (double& v : r) p.push_back(&v);
  return p;
}

}  // namespace at::int8

namespace at::int8 {

void emit_fetch_rows8(CWriter& w, const NodeEmit& e, const std::string& comment,
                      const std::vector<std::string>& head) {
  const char* P = e.P.c_str();
  const char* t = ctype(e.nk.in_unsigned);
  w.comment(comment);
  w.open_scope(e.api.fetch_head(e.p + "_fetch_in", strf("const %s* in, %s* dst, int s", t, t)));
  for (const std::string& l : head) w.line(l);
  w.line(strf("const %s* src = in + ((int32_t)c0 * %s_H + r->in_y0) * %s_W;", t, P, P));
  if (rows_contiguous(e.nk, e.t))
    e.api.fetch_return(w, {true, "dst", "src", strf("(uint32_t)(cn * %s_H * %s_W)", P, P)});
  else
    e.api.fetch_return(w, {true, "dst", "src", strf("(uint32_t)(cn * r->in_rows * %s_W)", P),
                           strf("%s_H * %s_W", P, P),
                           strf("\n                          (uint32_t)(r->in_rows * %s_W)", P)});
  w.close_scope();
  w.blank();
}

}  // namespace at::int8
