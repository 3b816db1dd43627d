#include "tiling/tiling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "bk/bk.h"

namespace at {

const char* to_string(Scheme s) {
  return s == Scheme::kFeature ? "feature" : "spatial";
}

const char* to_string(WeightsMode w) {
  switch (w) {
    case WeightsMode::kNone:
      return "none";
    case WeightsMode::kResident:
      return "resident";
    case WeightsMode::kPerKout:
      return "per_kout";
    case WeightsMode::kPerStep:
      return "per_step";
  }
  return "?";
}

const L1Buffer* Tiling::buffer(const std::string& n) const {
  for (const L1Buffer& b : buffers)
    if (b.name == n) return &b;
  return nullptr;
}

std::string Tiling::label() const {
  std::string s = to_string(scheme);
  switch (kind) {
    case KernelKind::kConv:
      s += " h=" + std::to_string(h_tile) + "/" + std::to_string(n_h) +
           " kin=" + std::to_string(kin_tile) + "/" + std::to_string(n_kin) +
           " kout=" + std::to_string(kout_tile) + "/" + std::to_string(n_kout) +
           " w=" + to_string(wmode);
      break;
    case KernelKind::kPool:
      s += " h=" + std::to_string(h_tile) + "/" + std::to_string(n_h) +
           " c=" + std::to_string(kout_tile) + "/" + std::to_string(n_kout);
      break;
    case KernelKind::kLinear:
      s += " in=" + std::to_string(kin_tile) + "/" + std::to_string(n_kin) +
           " out=" + std::to_string(kout_tile) + "/" + std::to_string(n_kout);
      break;
    case KernelKind::kRelu:
    case KernelKind::kAdd:
      s += " elems=" + std::to_string(h_tile) + "/" + std::to_string(n_h);
      break;
  }
  return s;
}

int64_t TilingPlan::l1_peak() const {
  int64_t m = 0;
  for (const NodeTiling& n : nodes) m = std::max(m, n.best.l1_bytes);
  return m;
}

double TilingPlan::predicted_cycles() const {
  double s = 0;
  for (const NodeTiling& n : nodes) s += n.best.cost.total();
  return s;
}

namespace {

int ceil_div(int64_t a, int64_t b) {
  return int((a + b - 1) / b);
}
int64_t align_up(int64_t v) {
  return (v + kL1Align - 1) / kL1Align * kL1Align;
}

// Tile sizes worth trying for a dimension of size d: the smallest size for each tile count.
std::vector<int> tile_sizes(int d) {
  std::vector<int> v;
  for (int n = 1; n <= d; ++n) {
    int t = ceil_div(d, n);
    if (v.empty() || v.back() != t) v.push_back(t);
  }
  return v;  // descending
}

// The (size, count) pairs of a dimension d cut in tiles of t: the full ones and the rest.
struct Part {
  int size;
  int count;
};
std::vector<Part> parts(int d, int t) {
  std::vector<Part> p;
  if (d / t > 0) p.push_back({t, d / t});
  if (d % t) p.push_back({d % t, 1});
  return p;
}

void add_buffer(Tiling* t, const char* name, const std::string& what, int64_t bytes, int copies) {
  if (bytes <= 0) return;
  L1Buffer b;
  b.name = name;
  b.what = what;
  b.bytes = align_up(bytes);
  b.copies = copies;
  t->buffers.push_back(b);
}

void layout(Tiling* t) {
  int64_t off = 0;
  for (L1Buffer& b : t->buffers) {
    b.offset = off;
    off += b.bytes * b.copies;
  }
  t->l1_bytes = off;
}

// Largest input stripe (rows) over the row tiles, and the largest conv row count.
void max_rows(const NodeKernel& nk, int h_tile, int n_h, int* in_rows, int* conv_rows) {
  *in_rows = 0;
  *conv_rows = 0;
  for (int i = 0; i < n_h; ++i) {
    RowSpan r = row_span(nk, i * h_tile, std::min(nk.out.h, (i + 1) * h_tile));
    *in_rows = std::max(*in_rows, r.in_rows);
    *conv_rows = std::max(*conv_rows, r.conv_rows);
  }
}

uint32_t conv_scratch(const NodeKernel& nk, const Tiling& t, int in_rows, int conv_rows) {
  bk_conv_args_t a = {};
  a.cin = uint16_t(t.kin_tile);
  a.in_h = uint16_t(in_rows);
  a.in_w = uint16_t(nk.in.w);
  a.cout = uint16_t(t.kout_tile);
  a.out_h = uint16_t(conv_rows);
  a.out_w = uint16_t(nk.conv_out.w);
  a.k = uint8_t(nk.k);
  a.stride = uint8_t(nk.stride);
  a.pad_top = a.pad_bottom = a.pad_left = a.pad_right = uint8_t(nk.pad);
  a.shift = uint8_t(nk.shift);
  a.mode = nk.mode == Mode::kInt32 ? BK_MODE_INT32 : BK_MODE_PER_INPUT_CHANNEL;
  a.scheme = t.scheme == Scheme::kFeature ? BK_SCHEME_FEATURE : BK_SCHEME_SPATIAL;
  a.first = 1;
  a.last = uint8_t(t.n_kin == 1);
  a.relu = uint8_t(nk.relu);
  a.pool_k = uint8_t(nk.pool_k);
  a.pool_stride = uint8_t(nk.pool_stride);
  a.nb_cores = uint8_t(t.cores);
  return bk_conv_buffer_size(&a);
}

uint32_t linear_scratch(const NodeKernel&, const Tiling& t) {
  bk_linear_args_t a = {};
  a.nin = uint32_t(t.kin_tile);
  a.w_stride = uint32_t(t.kin_tile);
  a.nout = uint16_t(t.kout_tile);
  a.scheme = t.scheme == Scheme::kFeature ? BK_LINEAR_OVER_OUTPUTS : BK_LINEAR_OVER_INPUTS;
  a.first = 1;
  a.last = uint8_t(t.n_kin == 1);
  a.nb_cores = uint8_t(t.cores);
  return bk_linear_buffer_size(&a);
}

// Compute cycles of one fork on a tile (the slowest core, the fork included); *f gets the
// fork's counts (see ComputeFeatures).
double dot(const double* coef, int n, const ComputeFeatures& f) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += coef[i] * f.v[i];
  return s;
}

double conv_compute(const NodeKernel& nk, const CostTable& tab, Scheme s, int cores, int kout_n,
                    int out_rows, int conv_rows, int in_rows, int kin_n, ComputeFeatures* f) {
  const ConvCoef& c = conv_coef(tab, nk.k, nk.stride, nk.in.c, nk.mode);
  const int64_t wc = nk.conv_out.w;
  int64_t outs_core, blocked_core;  // blocked: channels per core rounded up to 4
  int64_t pooled_core = 0;
  auto block4 = [](int64_t ch) { return (ch + 3) / 4 * 4; };
  if (s == Scheme::kFeature) {
    const int64_t co = ceil_div(kout_n, cores);
    outs_core = co * conv_rows * wc;
    blocked_core = block4(co) * conv_rows * wc;
    pooled_core = nk.pool_k ? co * out_rows * nk.out.w : 0;
  } else if (nk.pool_k) {
    const int64_t pr = ceil_div(out_rows, cores);
    const int64_t cr = std::min<int64_t>(conv_rows, (pr - 1) * nk.pool_stride + nk.pool_k);
    outs_core = kout_n * cr * wc;
    blocked_core = block4(kout_n) * cr * wc;
    pooled_core = kout_n * pr * nk.out.w;
  } else {
    outs_core = int64_t(kout_n) * ceil_div(conv_rows, cores) * wc;
    blocked_core = block4(kout_n) * ceil_div(conv_rows, cores) * wc;
  }
  *f = ComputeFeatures{};
  f->v[0] = 1;
  f->v[1] = double(outs_core) * kin_n * nk.k * nk.k;
  f->v[2] = double(outs_core);
  f->v[3] = double(outs_core) * kin_n;
  f->v[4] = double(int64_t(kin_n) * in_rows * nk.in.w) / cores;
  f->v[5] = double(pooled_core);
  f->v[6] = double(blocked_core) * kin_n * nk.k * nk.k;
  const double coef[7] = {c.fixed,  c.per_mac,    c.per_out,        c.per_out_cin,
                          c.per_in, c.per_pooled, c.per_blocked_mac};
  return dot(coef, 7, *f);
}

double linear_compute(const CostTable& tab, Scheme s, int cores, int kout_n, int kin_n,
                      ComputeFeatures* f) {
  *f = ComputeFeatures{};
  f->v[0] = 1;
  if (s == Scheme::kFeature) {
    const double o = ceil_div(kout_n, cores);
    f->v[1] = o * kin_n;
    f->v[2] = o;
  } else {
    f->v[1] = double(kout_n) * ceil_div(kin_n, cores);
    f->v[2] = double(kout_n) * cores;
  }
  const double coef[3] = {tab.linear_fixed, tab.linear_per_mac, tab.linear_per_out};
  return dot(coef, 3, *f);
}

void add_features(ComputeFeatures* sum, const ComputeFeatures& f, double n) {
  for (int i = 0; i < kMaxFeatures; ++i) sum->v[i] += n * f.v[i];
}

struct Xfer {
  int64_t bytes = 0, lines = 0;
};
// A strided block of `lines` lines of `line` bytes; contiguous when full == true.
Xfer xfer(int64_t lines, int64_t line, bool contiguous) {
  return contiguous ? Xfer{lines * line, 0} : Xfer{lines * line, lines > 1 ? lines : 0};
}

// Cost of a conv / pool / linear node from its step structure.
void cost_steps(const NodeKernel& nk, const CostTable& tab, Tiling* t) {
  TileCost c;
  const int P = t->cores;
  auto dma = [&](const Xfer& x) { return dma_engine_cycles(tab, x.bytes, x.lines); };
  const int64_t kk = int64_t(nk.k) * nk.k;
  const bool linear = nk.kind == KernelKind::kLinear;
  const bool pool = nk.kind == KernelKind::kPool;
  const int cin = linear ? int(nk.nin()) : nk.in.c;
  const int cout = linear ? int(nk.out.elems()) : nk.out.c;
  const int hout = linear ? 1 : nk.out.h;
  // Head: everything loaded before the first step is exposed.
  const int64_t wsize = linear ? 1 : kk;
  int transfers = 0;
  if (nk.has_bias) {
    c.dma_exposed += dma(Xfer{int64_t(cout) * 2, 0});
    ++transfers;
  }
  if (t->wmode == WeightsMode::kResident) {
    c.dma_exposed += dma(Xfer{int64_t(cout) * cin * wsize * 2, t->n_kin > 1 ? cout * t->n_kin : 0});
    transfers += t->n_kin;
  }
  for (const Part& po : parts(cout, t->kout_tile)) {
    for (const Part& ph : parts(hout, t->h_tile)) {
      RowSpan rs;
      if (!linear) rs = row_span(nk, 0, ph.size);
      // Representative stripe: a middle tile reads its whole receptive field.
      int in_rows = linear ? 1 : std::min(nk.in.h, rs.in_rows + rs.pad_top + rs.pad_bottom);
      for (const Part& pi : parts(pool ? 1 : cin, pool ? 1 : t->kin_tile)) {
        const int64_t n = int64_t(po.count) * ph.count * pi.count;
        const int kin_n = pool ? po.size : pi.size;
        double comp;
        ComputeFeatures f;
        Xfer in, w, out;
        if (linear) {
          comp = linear_compute(tab, t->scheme, P, po.size, pi.size, &f);
          in = Xfer{int64_t(pi.size) * 2, 0};
          w = xfer(po.size, int64_t(pi.size) * 2, t->n_kin == 1);
          out = Xfer{int64_t(po.size) * 2, 0};
        } else if (pool) {
          const int64_t per_core = t->scheme == Scheme::kFeature
                                       ? int64_t(ceil_div(po.size, P)) * ph.size * nk.out.w
                                       : int64_t(po.size) * ceil_div(ph.size, P) * nk.out.w;
          f.v[0] = 1;
          f.v[1] = double(per_core);
          comp = tab.pool_fixed + tab.pool_per_out * double(per_core);
          in = xfer(po.size, int64_t(in_rows) * nk.in.w * 2, in_rows == nk.in.h);
          out = xfer(po.size, int64_t(ph.size) * nk.out.w * 2, ph.size == nk.out.h);
        } else {
          comp = conv_compute(nk, tab, t->scheme, P, po.size, ph.size, rs.conv_rows, in_rows, kin_n,
                              &f);
          in = xfer(kin_n, int64_t(in_rows) * nk.in.w * 2, in_rows == nk.in.h);
          w = xfer(po.size, int64_t(kin_n) * kk * 2, t->n_kin == 1);
          out = xfer(po.size, int64_t(ph.size) * nk.out.w * 2, ph.size == nk.out.h);
        }
        // DMA issued during a step: the next input tile, the next weights, the previous
        // output tile (once per n_kin steps).
        double d = 0;
        double xf = 0;
        if (!t->in_resident) {
          d += dma(in);
          xf += 1;
        }
        if (t->wmode == WeightsMode::kPerStep) {
          d += dma(w);
          xf += 1;
        } else if (t->wmode == WeightsMode::kPerKout) {
          d += dma(w) / double(t->n_h * t->n_kin);
          xf += 1.0 / double(t->n_h * t->n_kin);
        }
        d += dma(out) / double(pool ? 1 : t->n_kin);
        xf += 1.0 / double(pool ? 1 : t->n_kin);
        c.compute += double(n) * comp;
        add_features(&c.features, f, double(n));
        c.dma_exposed += double(n) * std::max(0.0, d - comp);
        c.fixed += double(n) * (tab.step + xf * tab.dma_setup);
      }
    }
  }
  // Head: the first input tile and weights; tail: the last output tile.
  {
    const int kin0 = pool ? t->kout_tile : t->kin_tile;
    Xfer in0, w0, out0;
    if (linear) {
      in0 = Xfer{int64_t(kin0) * 2, 0};
      w0 = xfer(t->kout_tile, int64_t(kin0) * 2, t->n_kin == 1);
      out0 = Xfer{int64_t(t->kout_tile) * 2, 0};
    } else {
      RowSpan rs = row_span(nk, 0, std::min(hout, t->h_tile));
      in0 = xfer(kin0, int64_t(rs.in_rows) * nk.in.w * 2, rs.in_rows == nk.in.h);
      w0 = xfer(t->kout_tile, int64_t(kin0) * kk * 2, t->n_kin == 1);
      out0 = xfer(t->kout_tile, int64_t(t->h_tile) * nk.out.w * 2, t->h_tile == nk.out.h);
    }
    c.dma_exposed += dma(in0) + dma(out0);
    if (t->wmode == WeightsMode::kPerKout || t->wmode == WeightsMode::kPerStep)
      c.dma_exposed += dma(w0);
    transfers += 2;
  }
  c.fixed += transfers * tab.dma_setup;
  t->cost = c;
}

void cost_eltwise(const NodeKernel& nk, const CostTable& tab, Tiling* t) {
  TileCost c;
  const int64_t n = nk.out.elems();
  const int inputs = nk.kind == KernelKind::kAdd ? 2 : 1;
  const double per_elem = nk.kind == KernelKind::kAdd ? tab.add_per_elem : tab.relu_per_elem;
  const double fixed = nk.kind == KernelKind::kAdd ? tab.add_fixed : tab.relu_fixed;
  for (const Part& p : parts(int(n), t->h_tile)) {
    const double comp = fixed + per_elem * ceil_div(p.size, t->cores);
    const double in = dma_engine_cycles(tab, int64_t(p.size) * 2 * inputs, 0);
    const double out = dma_engine_cycles(tab, int64_t(p.size) * 2, 0);
    c.compute += p.count * comp;
    c.features.v[0] += p.count;
    c.features.v[1] += double(p.count) * ceil_div(p.size, t->cores);
    // The next tile's inputs overlap this tile's compute; the output of a tile must drain
    // before its buffer is refilled, so it is not hidden (two buffers, not three).
    c.dma_exposed += p.count * (std::max(0.0, in - comp) + out);
    c.fixed += p.count * (tab.step + (inputs + 1) * tab.dma_setup);
  }
  c.dma_exposed += dma_engine_cycles(tab, int64_t(std::min<int64_t>(n, t->h_tile)) * 2 * inputs, 0);
  t->cost = c;
}

}  // namespace

bool complete_tiling(const NodeKernel& nk, const TilingOptions& opt, Tiling* t) {
  const CostTable& tab = opt.table ? *opt.table : default_cost_table();
  t->node = nk.node;
  t->kind = nk.kind;
  t->cores = opt.cores;
  t->buffers.clear();
  t->scratch = 0;
  const int64_t kk = int64_t(nk.k) * nk.k;
  switch (nk.kind) {
    case KernelKind::kConv: {
      const int cin = nk.in.c, cout = nk.out.c;
      if (t->h_tile < 1 || t->h_tile > nk.out.h || t->kin_tile < 1 || t->kin_tile > cin ||
          t->kout_tile < 1 || t->kout_tile > cout)
        return false;
      t->n_h = ceil_div(nk.out.h, t->h_tile);
      t->n_kin = ceil_div(cin, t->kin_tile);
      t->n_kout = ceil_div(cout, t->kout_tile);
      if (t->scheme == Scheme::kFeature && t->n_h != 1) return false;
      if (nk.pool_k && t->n_kin != 1) return false;  // fused pooling needs whole channels
      t->in_resident = t->n_h == 1 && t->n_kin == 1;
      if (t->n_kout == 1 && (t->n_kin == 1 || t->n_h > 1))
        t->wmode = WeightsMode::kResident;
      else if (t->n_kin == 1)
        t->wmode = WeightsMode::kPerKout;
      else
        t->wmode = WeightsMode::kPerStep;
      int in_rows, conv_rows;
      max_rows(nk, t->h_tile, t->n_h, &in_rows, &conv_rows);
      add_buffer(t, "in", "input tile [kin][rows][w]", int64_t(t->kin_tile) * in_rows * nk.in.w * 2,
                 t->in_resident ? 1 : 2);
      if (t->wmode == WeightsMode::kResident)
        add_buffer(t, "w", "weights, all of them, [kin tile][cout][kin][k][k]",
                   int64_t(cout) * cin * kk * 2, 1);
      else if (t->wmode == WeightsMode::kPerKout)
        add_buffer(t, "w", "weights of a K_out tile [kout][cin][k][k]",
                   int64_t(t->kout_tile) * cin * kk * 2, 2);
      else
        add_buffer(t, "w", "weights of a step [kout][kin][k][k]",
                   int64_t(t->kout_tile) * t->kin_tile * kk * 2, 2);
      if (nk.has_bias) add_buffer(t, "bias", "bias [cout]", int64_t(cout) * 2, 1);
      add_buffer(t, "out", "output tile [kout][rows][w]",
                 int64_t(t->kout_tile) * t->h_tile * nk.out.w * 2, t->n_kout * t->n_h > 1 ? 2 : 1);
      if (nk.mode == Mode::kInt32 && t->n_kin > 1)
        add_buffer(t, "acc", "int32 partial sums [kout][conv rows][w]",
                   int64_t(t->kout_tile) * conv_rows * nk.conv_out.w * 4, 1);
      t->scratch = conv_scratch(nk, *t, in_rows, conv_rows);
      add_buffer(t, "scratch", "kernel scratch (bk_conv_buffer_size)", t->scratch, 1);
      layout(t);
      cost_steps(nk, tab, t);
      return true;
    }
    case KernelKind::kPool: {
      const int c = nk.out.c;
      if (t->h_tile < 1 || t->h_tile > nk.out.h || t->kout_tile < 1 || t->kout_tile > c)
        return false;
      t->kin_tile = t->kout_tile;
      t->n_kin = 1;
      t->n_h = ceil_div(nk.out.h, t->h_tile);
      t->n_kout = ceil_div(c, t->kout_tile);
      if (t->scheme == Scheme::kFeature && t->n_h != 1) return false;
      t->in_resident = t->steps() == 1;
      t->wmode = WeightsMode::kNone;
      int in_rows, conv_rows;
      max_rows(nk, t->h_tile, t->n_h, &in_rows, &conv_rows);
      add_buffer(t, "in", "input tile [c][rows][w]", int64_t(t->kout_tile) * in_rows * nk.in.w * 2,
                 t->in_resident ? 1 : 2);
      add_buffer(t, "out", "output tile [c][rows][w]",
                 int64_t(t->kout_tile) * t->h_tile * nk.out.w * 2, t->steps() > 1 ? 2 : 1);
      layout(t);
      cost_steps(nk, tab, t);
      return true;
    }
    case KernelKind::kLinear: {
      const int nin = int(nk.nin()), nout = int(nk.out.elems());
      if (t->kin_tile < 1 || t->kin_tile > nin || t->kout_tile < 1 || t->kout_tile > nout)
        return false;
      t->h_tile = t->n_h = 1;
      t->n_kin = ceil_div(nin, t->kin_tile);
      t->n_kout = ceil_div(nout, t->kout_tile);
      t->in_resident = t->n_kin == 1;
      t->wmode = t->steps() == 1 ? WeightsMode::kResident : WeightsMode::kPerStep;
      add_buffer(t, "in", "input slice [in]", int64_t(t->kin_tile) * 2, t->in_resident ? 1 : 2);
      add_buffer(t, "w", "weights [out][in]", int64_t(t->kout_tile) * t->kin_tile * 2,
                 t->steps() > 1 ? 2 : 1);
      if (nk.has_bias) add_buffer(t, "bias", "bias [out]", int64_t(nout) * 2, 1);
      add_buffer(t, "out", "outputs [out]", int64_t(t->kout_tile) * 2, t->n_kout > 1 ? 2 : 1);
      if (t->n_kin > 1)
        add_buffer(t, "acc", "int32 partial sums [out]", int64_t(t->kout_tile) * 4, 1);
      t->scratch = linear_scratch(nk, *t);
      add_buffer(t, "scratch", "kernel scratch (bk_linear_buffer_size)", t->scratch, 1);
      layout(t);
      cost_steps(nk, tab, t);
      return true;
    }
    case KernelKind::kRelu:
    case KernelKind::kAdd: {
      const int64_t n = nk.out.elems();
      if (t->h_tile < 1 || t->h_tile > n) return false;
      t->scheme = Scheme::kSpatial;
      t->n_h = ceil_div(n, t->h_tile);
      t->kin_tile = t->kout_tile = 1;
      t->n_kin = t->n_kout = 1;
      t->in_resident = t->n_h == 1;
      t->wmode = WeightsMode::kNone;
      const int copies = t->n_h > 1 ? 2 : 1;
      add_buffer(t, "in", "input tile, result computed in place", int64_t(t->h_tile) * 2, copies);
      if (nk.kind == KernelKind::kAdd)
        add_buffer(t, "in2", "second input tile", int64_t(t->h_tile) * 2, copies);
      layout(t);
      cost_eltwise(nk, tab, t);
      return true;
    }
  }
  return false;
}

namespace {

// Best first: predicted cycles, then fewer L1 bytes, then a fixed order of the parameters.
bool better(const Tiling& a, const Tiling& b) {
  const double ca = a.measured >= 0 ? a.measured : a.cost.total();
  const double cb = b.measured >= 0 ? b.measured : b.cost.total();
  if (ca != cb) return ca < cb;
  return std::make_tuple(a.l1_bytes, int(a.scheme), -a.h_tile, -a.kout_tile, -a.kin_tile) <
         std::make_tuple(b.l1_bytes, int(b.scheme), -b.h_tile, -b.kout_tile, -b.kin_tile);
}

}  // namespace

bool enumerate_tilings(const Graph& g, int n, const TilingOptions& opt, NodeTiling* out,
                       std::string* err) {
  *out = NodeTiling{};
  if (!classify_node(g, n, &out->nk, err)) return false;
  const NodeKernel& nk = out->nk;
  int64_t smallest = -1;
  auto consider = [&](Tiling t) {
    if (!complete_tiling(nk, opt, &t)) return;
    ++out->considered;
    if (smallest < 0 || t.l1_bytes < smallest) smallest = t.l1_bytes;
    if (t.l1_bytes <= opt.l1_budget) out->candidates.push_back(std::move(t));
  };
  switch (nk.kind) {
    case KernelKind::kConv:
      for (Scheme s : {Scheme::kSpatial, Scheme::kFeature})
        for (int h : s == Scheme::kFeature ? std::vector<int>{nk.out.h} : tile_sizes(nk.out.h))
          for (int ko : tile_sizes(nk.out.c))
            for (int ki : nk.pool_k ? std::vector<int>{nk.in.c} : tile_sizes(nk.in.c)) {
              Tiling t;
              t.scheme = s;
              t.h_tile = h;
              t.kout_tile = ko;
              t.kin_tile = ki;
              consider(t);
            }
      break;
    case KernelKind::kPool:
      for (Scheme s : {Scheme::kSpatial, Scheme::kFeature})
        for (int h : s == Scheme::kFeature ? std::vector<int>{nk.out.h} : tile_sizes(nk.out.h))
          for (int c : tile_sizes(nk.out.c)) {
            Tiling t;
            t.scheme = s;
            t.h_tile = h;
            t.kout_tile = c;
            consider(t);
          }
      break;
    case KernelKind::kLinear:
      for (Scheme s : {Scheme::kSpatial, Scheme::kFeature})
        for (int ko : tile_sizes(int(nk.out.elems())))
          for (int ki : tile_sizes(int(nk.nin()))) {
            Tiling t;
            t.scheme = s;
            t.kout_tile = ko;
            t.kin_tile = ki;
            consider(t);
          }
      break;
    case KernelKind::kRelu:
    case KernelKind::kAdd: {
      const int n_el = int(nk.out.elems());
      std::vector<int> sizes;
      for (int c : tile_sizes(n_el)) {
        int e = c == n_el ? c : std::min(n_el, (c + 1) / 2 * 2);  // even: 4-byte aligned tiles
        if (sizes.empty() || sizes.back() != e) sizes.push_back(e);
      }
      for (int e : sizes) {
        Tiling t;
        t.h_tile = e;
        consider(t);
      }
      break;
    }
  }
  if (out->candidates.empty()) {
    const Node& nd = g.nodes[size_t(n)];
    std::string file = nd.loc.file.empty() ? g.file : nd.loc.file;
    *err = file + ":" + std::to_string(nd.loc.line) + ":" + std::to_string(nd.loc.col) +
           ": error: node '" + nd.name + "' fits no tiling in L1: the smallest footprint is " +
           std::to_string(smallest) + " bytes, the budget " + std::to_string(opt.l1_budget) +
           " bytes";
    return false;
  }
  std::stable_sort(out->candidates.begin(), out->candidates.end(), better);
  out->best = out->candidates.front();
  return true;
}

bool tile_graph(const Graph& g, const TilingOptions& opt, TilingPlan* out, std::string* err) {
  *out = TilingPlan{};
  out->l1_budget = opt.l1_budget;
  out->cores = opt.cores;
  for (size_t n = 0; n < g.nodes.size(); ++n) {
    NodeTiling nt;
    if (!enumerate_tilings(g, int(n), opt, &nt, err)) return false;
    out->nodes.push_back(std::move(nt));
  }
  if (opt.measure_k <= 0) return true;
  if (!opt.measurer) {
    *err = "internal: --measure needs a measurer (the emulator)";
    return false;
  }
  // Run k: every node with its k-th candidate (its last one when it has fewer).
  size_t most = 0;
  for (const NodeTiling& n : out->nodes) most = std::max(most, n.candidates.size());
  const size_t runs = std::min(most, size_t(opt.measure_k));
  for (size_t k = 0; k < runs; ++k) {
    TilingPlan trial = *out;
    for (NodeTiling& n : trial.nodes) n.best = n.candidates[std::min(k, n.candidates.size() - 1)];
    std::vector<double> cyc;
    if (!opt.measurer->measure(g, trial, &cyc, err)) return false;
    if (cyc.size() != out->nodes.size()) {
      *err = "internal: the measurer returned " + std::to_string(cyc.size()) + " node cycles";
      return false;
    }
    for (size_t i = 0; i < out->nodes.size(); ++i)
      if (k < out->nodes[i].candidates.size()) out->nodes[i].candidates[k].measured = cyc[i];
  }
  for (NodeTiling& n : out->nodes) {
    const size_t k = std::min(n.candidates.size(), runs);
    std::stable_sort(n.candidates.begin(), n.candidates.begin() + long(k), better);
    n.best = n.candidates.front();
  }
  return true;
}

namespace {
std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
}  // namespace

std::string describe(const Graph& g, const TilingPlan& p, bool candidates) {
  std::string s;
  s += "tiling: " + std::to_string(p.cores) + " cores, L1 budget " + std::to_string(p.l1_budget) +
       " bytes\n";
  s += "node  name                 kernel    tiling                                          L1 "
       "bytes  predicted cycles\n";
  for (size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeTiling& n = p.nodes[i];
    char line[256];
    std::snprintf(line, sizeof line, "%-5zu %-20s %-9s %-47s %8lld %17.0f\n", i,
                  g.nodes[i].name.c_str(), to_string(n.nk.kind), n.best.label().c_str(),
                  static_cast<long long>(n.best.l1_bytes), n.best.cost.total());
    s += line;
  }
  s += "total predicted cycles: " + fmt("%.0f", p.predicted_cycles()) +
       ", L1 peak: " + std::to_string(p.l1_peak()) + " bytes\n";
  for (size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeTiling& n = p.nodes[i];
    s += "\nnode " + std::to_string(i) + " '" + g.nodes[i].name + "': " + n.best.label() + "\n";
    s += "  cycles: compute " + fmt("%.0f", n.best.cost.compute) + ", DMA exposed " +
         fmt("%.0f", n.best.cost.dma_exposed) + ", fixed " + fmt("%.0f", n.best.cost.fixed);
    if (n.best.measured >= 0) s += ", measured " + fmt("%.0f", n.best.measured);
    s += "\n";
    for (const L1Buffer& b : n.best.buffers)
      s += "  L1 " + b.name + ": " + std::to_string(b.bytes) + " x " + std::to_string(b.copies) +
           " at " + std::to_string(b.offset) + " (" + b.what + ")\n";
    s += "  candidates: " + std::to_string(n.considered) + " considered, " +
         std::to_string(n.candidates.size()) + " fit\n";
    if (candidates)
      for (const Tiling& t : n.candidates) {
        char line[256];
        std::snprintf(line, sizeof line, "    %-47s %8lld bytes %12.0f cycles%s\n",
                      t.label().c_str(), static_cast<long long>(t.l1_bytes), t.cost.total(),
                      t.measured >= 0 ? fmt("  measured %.0f", t.measured).c_str() : "");
        s += line;
      }
  }
  return s;
}

}  // namespace at
