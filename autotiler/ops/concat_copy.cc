#include "ops/concat_copy.h"

#include <algorithm>

#include "ops/common.h"
#include "ops/placement.h"
#include "quant/multiplier.h"
#include "tiling/build.h"

namespace at {

namespace {

long long ll(int64_t v) {
  return static_cast<long long>(v);
}

// The elements of each input the node copies; unknown: the whole output in one piece.
std::vector<int64_t> copied(const NodeKernel& nk) {
  if (nk.copy_elems.empty()) return {nk.out.elems()};
  return nk.copy_elems;
}

int64_t largest(const NodeKernel& nk) {
  const std::vector<int64_t> c = copied(nk);
  return *std::max_element(c.begin(), c.end());
}

bool is8(DType t) {
  return t == DType::kInt8 || t == DType::kUint8;
}

}  // namespace

void concat_copies(const Graph& g, int n, NodeKernel* nk) {
  const Node& nd = g.nodes[size_t(n)];
  const std::vector<InputPlacement> pl = place_inputs(g)[size_t(n)];
  const Tensor* out = g.tensor(nd.output);
  nk->copy_elems.clear();
  nk->copy_requant.clear();
  for (size_t k = 0; k < nd.inputs.size() && k < pl.size(); ++k) {
    const Tensor* t = g.tensor(nd.inputs[k]);
    const bool copy = !pl[k].placed && t;
    nk->copy_elems.push_back(copy ? t->shape.elems() : 0);
    nk->copy_requant.push_back(copy && out && is8(t->dtype) &&
                               (t->dtype != out->dtype || t->scale != out->scale));
  }
}

std::vector<Tiling> concat_tilings(const NodeKernel& nk) {
  const int64_t m = largest(nk);
  std::vector<Tiling> v;
  if (m == 0) {
    v.push_back(Tiling{});
    v.back().h_tile = 0;
    return v;
  }
  const int align = 4 / nk.elem_bytes();  // elements of a word
  for (int c : tile_sizes(int(m))) {
    const int e = c == m ? c : int(std::min<int64_t>(m, (c + align - 1) / align * align));
    if (!v.empty() && v.back().h_tile == e) continue;
    Tiling t;
    t.h_tile = e;
    v.push_back(t);
  }
  return v;
}

bool complete_concat(const NodeKernel& nk, const CostTable& tab, double fixed, double per_elem,
                     Tiling* t) {
  const int64_t m = largest(nk);
  t->scheme = Scheme::kSpatial;
  t->kin_tile = t->kout_tile = 1;
  t->n_kin = t->n_kout = 1;
  t->wmode = WeightsMode::kNone;
  t->in_resident = true;
  if (m == 0) {  // every input placed: no kernel, no L1
    if (t->h_tile != 0) return false;
    t->n_h = 0;
    t->cost = TileCost{};
    return true;
  }
  if (t->h_tile < 1 || t->h_tile > m) return false;
  t->n_h = ceil_div(m, t->h_tile);
  const int eb = nk.elem_bytes();
  add_buffer(t, "in", "input tile, copied into its slice", int64_t(t->h_tile) * eb,
             t->n_h > 1 ? 2 : 1);
  if (nk.int8) t->buffers.back().ctype = "uint8_t";
  // Per copied input, as tiling/build.h's element-wise cost with one input: the next tile
  // loads while this one (requantised, int8) goes back to L2.
  TileCost c;
  const std::vector<int64_t> cp = copied(nk);
  for (size_t k = 0; k < cp.size(); ++k) {
    if (cp[k] == 0) continue;
    const bool rq = k < nk.copy_requant.size() && nk.copy_requant[k];
    std::vector<int> sizes;
    for (const Part& p : parts(int(cp[k]), t->h_tile))
      sizes.insert(sizes.end(), size_t(p.count), p.size);
    auto dma = [&](size_t i) {
      return i < sizes.size() ? dma_engine_cycles(tab, int64_t(sizes[i]) * eb, 0) : 0.0;
    };
    c.dma_exposed += dma(0) + dma(sizes.size() - 1);
    for (size_t i = 0; i < sizes.size(); ++i) {
      const double comp = rq ? fixed + per_elem * ceil_div(sizes[i], t->cores) : 0.0;
      c.compute += comp;
      if (rq) {
        c.features.v[0] += 1;
        c.features.v[1] += ceil_div(sizes[i], t->cores);
      }
      c.fixed += tab.step + 2 * tab.dma_setup;
      c.dma_exposed += std::max(0.0, dma(i + 1) + (i > 0 ? dma(i - 1) : 0.0) - comp);
    }
  }
  c.fixed += tab.node;
  t->cost = c;
  return true;
}

std::string concat_label(const Tiling& t) {
  if (t.n_h == 0) return " placed";
  return tiles("elems", t.h_tile, t.n_h);
}

namespace {

// The placement of every input, one line each, for the node's comment.
std::string input_lines(const NodeEmit& e) {
  const std::vector<InputPlacement>& pl = e.mp.placement[size_t(e.n)];
  std::string s;
  for (size_t k = 0; k < pl.size() && k < e.nd.inputs.size(); ++k) {
    const Tensor* t = e.g.tensor(e.nd.inputs[k]);
    s += strf("\ninput %zu %s (%s): bytes [%lld, %lld) of the output, ", k,
              c_string(e.nd.inputs[k]).c_str(), t ? to_string(t->shape).c_str() : "?",
              ll(pl[k].offset), ll(pl[k].offset + pl[k].bytes)) +
         (pl[k].placed ? std::string("placed: its producer writes it there")
                       : "copied: " + pl[k].why);
  }
  return s;
}

// <p>_copy(ctx, l1_in, src, dst, n[, rq]): n elements from src into dst (both L2) through the
// L1 tiles, requantised by rq (int8) unless NULL.
void emit_copy_fn(CWriter& w, const NodeEmit& e, bool requant) {
  const char* P = e.P.c_str();
  const char* T = e.nk.int8 ? "uint8_t" : "int16_t";
  const int eb = e.nk.elem_bytes();
  const bool two = e.t.n_h > 1;
  w.comment(
      strf("Copies n elements of an input from L2 into its slice of the output, through "
           "L1 in\ntiles of %s_E_T elements%s.",
           P, two ? "; the next tile loads while this one goes back" : "") +
      (requant ? "\nrq, unless NULL: the requantisation of every tile in L1 (bk8_act)." : ""));
  w.open_scope(
      strf("static void %s_copy(net_ctx_t* ctx, %s* const* l1_in, const %s* src, %s* dst, "
           "int32_t n%s)",
           e.p.c_str(), T, T, T, requant ? ", const bk8_act_args_t* rq" : ""));
  w.line(strf("const int nt = (int)((n + %s_E_T - 1) / %s_E_T);", P, P));
  e.api.dma_vars(w, {"in_dma"});
  w.line("int out_busy[2] = {0, 0};");
  if (requant) w.line("bk8_act_args_t args;");
  e.api.dma(w, {true, "l1_in[0]", "src", strf("(uint32_t)net_min(%s_E_T, (int)n) * %d", P, eb)},
            "in_dma");
  w.open_scope("for (int t = 0; t < nt; t++)");
  w.comment("Element tiles: [e0, e0 + en)");
  w.line(strf("const int32_t e0 = (int32_t)t * %s_E_T;", P));
  w.line(strf("const int en = net_min(%s_E_T, (int)(n - e0));", P));
  w.line(strf("%s* const x = l1_in[%s];", T, two ? "t & 1" : "0"));
  w.line(net_wait(e, "in_dma"));
  if (two) {
    w.open_scope("if (t + 1 < nt)");
    w.comment("The next tile loads once its buffer has drained.");
    w.line(strf("const int32_t e1 = e0 + %s_E_T;", P));
    w.line(strf("const uint32_t bytes = (uint32_t)net_min(%s_E_T, (int)(n - e1)) * %d;", P, eb));
    w.line(net_wait(e, "out_dma[(t + 1) & 1]", "if (out_busy[(t + 1) & 1]) "));
    w.line("out_busy[(t + 1) & 1] = 0;");
    e.api.dma(w, {true, "l1_in[(t + 1) & 1]", "src + e1", "bytes"}, "in_dma");
    w.close_scope();
  }
  if (requant) {
    w.open_scope("if (rq)");
    w.line("args = *rq;");
    w.line("args.in = x;");
    w.line("args.out = x;");
    w.line("args.n = (uint32_t)en;");
    w.line("net_fork(ctx, bk8_act, &args);");
    w.close_scope();
  }
  e.api.dma(w, {false, "x", "dst + e0", strf("(uint32_t)en * %d", eb)}, "out_dma[t & 1]");
  w.line("out_busy[t & 1] = 1;");
  w.close_scope();
  w.line(net_wait(e, "out_dma[0]", "if (out_busy[0]) "));
  w.line(net_wait(e, "out_dma[1]", "if (out_busy[1]) "));
  w.line("(void)in_dma;");
  w.close_scope();
  w.blank();
}

}  // namespace

void emit_concat(CWriter& w, const NodeEmit& e) {
  const std::vector<InputPlacement>& pl = e.mp.placement[size_t(e.n)];
  if (all_placed(pl)) {
    w.comment(e.title +
              "\nNo kernel: the producers write every input into its slice of the output "
              "(concat by\nplacement)." +
              input_lines(e));
    w.blank();
    return;
  }
  const bool q8 = e.nk.int8;
  const char* T = q8 ? "uint8_t" : "int16_t";
  const Tensor* out = e.g.tensor(e.nd.output);
  bool requant = false;
  for (size_t k = 0; k < pl.size(); ++k)
    requant = requant || (k < e.nk.copy_requant.size() && e.nk.copy_requant[k]);
  w.comment(e.title +
            strf("\nTiling: %s, %lld bytes of L1.\nThe inputs not placed are copied into "
                 "their slices through L1.",
                 e.label.c_str(), ll(e.t.l1_bytes)) +
            input_lines(e));
  define(w, e.P, "E_T", e.t.h_tile, "elements per tile");
  define(w, e.P, "L1_BYTES", e.t.l1_bytes, "L1 block of this node");
  w.blank();
  emit_copy_fn(w, e, requant);
  w.comment(strf("Node %d %s on cluster core 0.", e.n, c_string(e.nd.name).c_str()));
  w.open_scope(strf("static void %s(void* arg)", e.fn().c_str()));
  w.line("net_ctx_t* ctx = (net_ctx_t*)arg;");
  w.line(strf("%s* const out = (%s*)(ctx->l2 + %s); /* %s, %s */", T, T, e.out_macro().c_str(),
              comment_text(e.nd.output).c_str(), to_string(e.nk.out).c_str()));
  w.line("uint8_t* const l1 = (uint8_t*)" + e.api.l1_alloc(e.P + "_L1_BYTES") + ";");
  emit_l1_buffers(w, e.t);
  e.api.cluster_task_start(w);
  const std::string bufs = e.t.n_h > 1 ? "l1_in" : "&l1_in";
  for (size_t k = 0; k < pl.size() && k < e.nd.inputs.size(); ++k) {
    if (pl[k].placed) continue;
    const Tensor* in = e.g.tensor(e.nd.inputs[k]);
    const int64_t n = in->shape.elems();
    const int64_t at = pl[k].offset / e.nk.elem_bytes();
    const bool rq = k < e.nk.copy_requant.size() && e.nk.copy_requant[k];
    w.comment(strf("Input %zu %s (%s): to elements [%lld, %lld) of the output.", k,
                   c_string(e.nd.inputs[k]).c_str(), pl[k].why.c_str(), ll(at), ll(at + n)));
    std::string tail;
    if (rq) {
      const double r = double(in->scale) / double(out->scale);
      const quant::Multiplier m = quant::multiplier_shift(r);
      const std::string a = strf("rq%zu", k);
      w.open_scope("");
      w.line(strf("bk8_act_args_t %s;", a.c_str()));
      w.line(strf("memset(&%s, 0, sizeof %s);", a.c_str(), a.c_str()));
      w.line(strf("%s.kind = BK8_ACT_REQUANT;", a.c_str()));
      w.line(strf("%s.in_unsigned = %d; /* %s */", a.c_str(), in->dtype == DType::kUint8 ? 1 : 0,
                  to_string(in->dtype)));
      w.line(strf("%s.m = %d; /* r = s_in / s_out = %.9g */", a.c_str(), m.m, r));
      w.line(strf("%s.sh = %d;", a.c_str(), m.n));
      w.line(strf("%s.lo = %d;", a.c_str(), e.nk.lo));
      w.line(strf("%s.hi = %d;", a.c_str(), e.nk.hi));
      tail = ", &" + a;
    } else if (requant) {
      tail = ", NULL";
    }
    w.line(strf("%s_copy(ctx, %s, (const %s*)(ctx->l2 + %s), out + %lld, %lld%s);", e.p.c_str(),
                bufs.c_str(), T, e.in_macro(k).c_str(), ll(at), ll(n), tail.c_str()));
    if (rq) w.close_scope();
  }
  w.line(e.api.l1_free(e.P + "_L1_BYTES"));
  w.close_scope();
  w.blank();
}

}  // namespace at
