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

void emit_eltwise8(CWriter& w, const NodeEmit& e, int inputs, const char* kernel,
                   const char* args_type, const std::vector<BkArg>& args, int64_t in_offset,
                   const std::vector<std::string>& prelude, const std::string& table) {
  const Tiling& t = e.t;
  const bool two = inputs == 2;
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
  emit_eltwise_tiles(w, e, two, 1, "uint8_t", [&] {
    if (!kernel) return;
    emit_bk_call(w, kernel, args);
  });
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
