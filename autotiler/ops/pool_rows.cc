#include "ops/pool_rows.h"

#include "ops/common.h"
#include "ops/int8/common8.h"

namespace at {

int64_t pool_outputs_per_core(const NodeKernel& nk, const StepWork& s) {
  return s.scheme == Scheme::kFeature
             ? int64_t(ceil_div(s.kout_n, s.cores)) * s.out_rows * nk.out.w
             : int64_t(s.kout_n) * ceil_div(s.out_rows, s.cores) * nk.out.w;
}

bool complete_pool_rows(const NodeKernel& nk, const CostTable& tab, StepCompute compute,
                        Tiling* t) {
  const int c = nk.out.c;
  if (t->h_tile < 1 || t->h_tile > nk.out.h || t->kout_tile < 1 || t->kout_tile > c) return false;
  t->kin_tile = t->kout_tile;
  t->n_kin = 1;
  t->n_h = ceil_div(nk.out.h, t->h_tile);
  t->n_kout = ceil_div(c, t->kout_tile);
  if (t->scheme == Scheme::kFeature && t->n_h != 1) return false;
  t->in_resident = t->steps() == 1;
  t->wmode = WeightsMode::kNone;
  int in_rows, conv_rows;
  max_rows(nk, t->h_tile, t->n_h, &in_rows, &conv_rows);
  const int64_t eb = nk.elem_bytes();
  const char* bytes = nk.int8 ? " (bytes)" : "";
  add_buffer(t, "in", std::string("input tile [c][rows][w]") + bytes,
             int64_t(t->kout_tile) * in_rows * nk.in.w * eb, t->in_resident ? 1 : 2);
  if (nk.int8) t->buffers.back().ctype = int8::ctype(nk.in_unsigned);
  add_buffer(t, "out", std::string("output tile [c][rows][w]") + bytes,
             int64_t(t->kout_tile) * t->h_tile * nk.out.w * eb, t->steps() > 1 ? 2 : 1);
  if (nk.int8) t->buffers.back().ctype = int8::ctype(nk.out_unsigned);
  cost_steps(nk, tab, true, compute, t);
  return true;
}

std::string pool_rows_label(const Tiling& t) {
  return tiles("h", t.h_tile, t.n_h) + tiles("c", t.kout_tile, t.n_kout);
}

void emit_pool_rows(CWriter& w, const NodeEmit& e, const PoolStep& step) {
  const NodeKernel& nk = e.nk;
  const Tiling& t = e.t;
  const std::string& P = e.P;
  const std::string& p = e.p;
  const std::vector<std::string> head = {
      strf("const int c0 = (s / %s_NH) * %s_C_T;", P.c_str(), P.c_str()),
      strf("const int cn = net_min(%s_C_T, %s_C - c0);", P.c_str(), P.c_str()),
      strf("const net_rows_t* r = &%s_rows[s %% %s_NH];", p.c_str(), P.c_str())};
  const char* fetch = "Starts the DMA of step s's input tile (channel tile a, rows of row tile t).";
  if (nk.int8) {
    int8::emit_fetch_rows8(w, e, fetch, head);
    int8::emit_fn_head(w, e);
    int8::emit_out_and_l1_8(w, e);
  } else {
    emit_fetch_rows(w, e, fetch, head);
    emit_node_fn_head(w, e);
    emit_out_and_l1(w, e);
  }
  emit_step_state(w, e, {"in_dma"}, step.args_type);
  for (const std::string& l : step.first_step) w.line(l);
  if (t.in_resident)
    e.api.fetch_now(w, p + "_fetch_in", "in, l1_in, 0", "in_dma");
  else
    e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[0], 0", "in_dma");
  w.open_scope(strf("for (int a = 0; a < %s_NC; a++)", P.c_str()));
  w.comment("Channel tiles: channels [c0, c0 + cn)");
  w.line(strf("const int c0 = a * %s_C_T;", P.c_str()));
  w.line(strf("const int cn = net_min(%s_C_T, %s_C - c0);", P.c_str(), P.c_str()));
  w.open_scope(strf("for (int t = 0; t < %s_NH; t++)", P.c_str()));
  w.comment("Row tiles");
  w.line(strf("const net_rows_t* r = &%s_rows[t];", p.c_str()));
  w.line(strf("const int s = a * %s_NH + t; /* step */", P.c_str()));
  w.line(strf("%s* const y = %s;", nk.int8 ? int8::ctype(nk.out_unsigned) : "int16_t",
              l1(t, "out", "s & 1").c_str()));
  if (!t.in_resident) {
    w.line(net_wait(e, "in_dma"));
    e.api.fetch_call(w, p + "_fetch_in", "in, l1_in[(s + 1) & 1], s + 1", "in_dma",
                     strf("if (s + 1 < %s_STEPS) ", P.c_str()));
  }
  w.line(net_wait(e, "out_dma[s & 1]", "if (out_busy[s & 1]) "));
  emit_bk_call(w, step.kernel, step.args);
  if (nk.int8)
    int8::emit_out_tile8(w, e, "s", "c0", "cn");
  else
    emit_out_tile(w, e, "s", "c0", "cn");
  w.close_scope();
  w.close_scope();
  emit_drain_and_free(w, e, true);
}

}  // namespace at
