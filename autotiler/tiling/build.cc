#include "tiling/build.h"

#include <algorithm>

namespace at {

int ceil_div(int64_t a, int64_t b) {
  return int((a + b - 1) / b);
}

namespace {
int64_t align_up(int64_t v) {
  return (v + kL1Align - 1) / kL1Align * kL1Align;
}
}  // namespace

std::vector<int> tile_sizes(int d) {
  std::vector<int> v;
  for (int n = 1; n <= d; ++n) {
    int t = ceil_div(d, n);
    if (v.empty() || v.back() != t) v.push_back(t);
  }
  return v;
}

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

void max_rows(const NodeKernel& nk, int h_tile, int n_h, int* in_rows, int* conv_rows) {
  *in_rows = 0;
  *conv_rows = 0;
  for (int i = 0; i < n_h; ++i) {
    RowSpan r = row_span(nk, i * h_tile, std::min(nk.out.h, (i + 1) * h_tile));
    *in_rows = std::max(*in_rows, r.in_rows);
    *conv_rows = std::max(*conv_rows, r.conv_rows);
  }
}

WeightsMode conv_weights_mode(const Tiling& t) {
  if (t.n_kout == 1 && (t.n_kin == 1 || t.n_h > 1)) return WeightsMode::kResident;
  return t.n_kin == 1 ? WeightsMode::kPerKout : WeightsMode::kPerStep;
}

std::vector<Tiling> row_channel_tilings(const NodeKernel& nk, bool kin_split) {
  std::vector<Tiling> v;
  for (Scheme s : {Scheme::kSpatial, Scheme::kFeature})
    for (int h : s == Scheme::kFeature ? std::vector<int>{nk.out.h} : tile_sizes(nk.out.h))
      for (int ko : tile_sizes(nk.out.c))
        for (int ki : kin_split ? tile_sizes(nk.in.c) : std::vector<int>{nk.in.c}) {
          Tiling t;
          t.scheme = s;
          t.h_tile = h;
          t.kout_tile = ko;
          t.kin_tile = ki;
          v.push_back(t);
        }
  return v;
}

std::vector<Tiling> channel_tilings(const NodeKernel& nk) {
  std::vector<Tiling> v;
  for (int c : tile_sizes(nk.in.c)) {
    Tiling t;
    t.scheme = Scheme::kFeature;
    t.kout_tile = c;
    v.push_back(t);
  }
  return v;
}

bool complete_channel_tiles(const NodeKernel& nk, Tiling* t) {
  const int c = nk.in.c;
  if (t->kout_tile < 1 || t->kout_tile > c) return false;
  t->scheme = Scheme::kFeature;
  t->h_tile = t->n_h = 1;
  t->kin_tile = t->kout_tile;
  t->n_kin = 1;
  t->n_kout = ceil_div(c, t->kout_tile);
  t->in_resident = t->n_kout == 1;
  t->wmode = WeightsMode::kNone;
  return true;
}

std::string tiles(const char* dim, int tile, int count) {
  return std::string(" ") + dim + "=" + std::to_string(tile) + "/" + std::to_string(count);
}

double dot(const double* coef, int n, const ComputeFeatures& f) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += coef[i] * f.v[i];
  return s;
}

namespace {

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

}  // namespace

void cost_steps(const NodeKernel& nk, const CostTable& tab, bool kin_is_kout, StepCompute compute,
                Tiling* t, bool w_pieces) {
  TileCost c;
  auto dma = [&](const Xfer& x) { return dma_engine_cycles(tab, x.bytes, x.lines); };
  const int64_t kk = nk.taps();
  const int64_t eb = nk.elem_bytes();  // activations and weights
  const int cin = nk.in.c, cout = nk.out.c, hout = nk.out.h;
  // Head: everything loaded before the first step is exposed.
  int transfers = 0;
  if (nk.has_bias) {
    c.dma_exposed += dma(Xfer{int64_t(cout) * (nk.int8 ? 9 : 2), 0});  // int8: bias, M, n
    ++transfers;
  }
  if (t->wmode == WeightsMode::kResident) {
    const bool gather = t->n_kin > 1 && !w_pieces;
    c.dma_exposed += dma(Xfer{int64_t(cout) * cin * kk * eb, gather ? cout * t->n_kin : 0});
    transfers += gather ? t->n_kin : 1;
  }
  const int out_drains = kin_is_kout ? 1 : t->n_kin;
  for (const Part& po : parts(cout, t->kout_tile)) {
    for (const Part& ph : parts(hout, t->h_tile)) {
      const RowSpan rs = row_span(nk, 0, ph.size);
      // Representative stripe: a middle tile reads its whole receptive field.
      const int in_rows = std::min(nk.in.h, rs.in_rows + rs.pad_top + rs.pad_bottom);
      for (const Part& pi : parts(kin_is_kout ? 1 : cin, kin_is_kout ? 1 : t->kin_tile)) {
        const int64_t n = int64_t(po.count) * ph.count * pi.count;
        const int kin_n = kin_is_kout ? po.size : pi.size;
        ComputeFeatures f;
        const StepWork work{t->scheme,    t->cores, po.size, ph.size,
                            rs.conv_rows, in_rows,  kin_n,   t->steps()};
        const double comp = compute(nk, tab, work, &f);
        const Xfer in = xfer(kin_n, int64_t(in_rows) * nk.in.w * eb, in_rows == nk.in.h);
        const Xfer w = xfer(po.size, int64_t(kin_n) * kk * eb, t->n_kin == 1 || w_pieces);
        const Xfer out = xfer(po.size, int64_t(ph.size) * nk.out.w * eb, ph.size == nk.out.h);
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
        d += dma(out) / double(out_drains);
        xf += 1.0 / double(out_drains);
        c.compute += double(n) * comp;
        add_features(&c.features, f, double(n));
        c.dma_exposed += double(n) * std::max(0.0, d - comp);
        c.fixed += double(n) * (tab.step + xf * tab.dma_setup);
      }
    }
  }
  // Head: the first input tile and weights; tail: the last output tile.
  {
    const int kin0 = kin_is_kout ? t->kout_tile : t->kin_tile;
    const RowSpan rs = row_span(nk, 0, std::min(hout, t->h_tile));
    const Xfer in0 = xfer(kin0, int64_t(rs.in_rows) * nk.in.w * eb, rs.in_rows == nk.in.h);
    const Xfer w0 = xfer(t->kout_tile, int64_t(kin0) * kk * eb, t->n_kin == 1 || w_pieces);
    const Xfer out0 = xfer(t->kout_tile, int64_t(t->h_tile) * nk.out.w * eb, t->h_tile == nk.out.h);
    c.dma_exposed += dma(in0) + dma(out0);
    if (t->wmode == WeightsMode::kPerKout || t->wmode == WeightsMode::kPerStep)
      c.dma_exposed += dma(w0);
    transfers += 2;
  }
  c.fixed += transfers * tab.dma_setup + tab.node;
  t->cost = c;
}

namespace {

void cost_eltwise(const NodeKernel& nk, const CostTable& tab, int inputs, double fixed,
                  double per_elem, int elem_bytes, Tiling* t) {
  TileCost c;
  const int64_t n = nk.out.elems();
  std::vector<int> sizes;  // the tiles in order
  for (const Part& p : parts(int(n), t->h_tile)) {
    const double comp = fixed + per_elem * ceil_div(p.size, t->cores);
    c.compute += p.count * comp;
    c.features.v[0] += p.count;
    c.features.v[1] += double(p.count) * ceil_div(p.size, t->cores);
    c.fixed += p.count * (tab.step + (inputs + 1) * tab.dma_setup);
    sizes.insert(sizes.end(), size_t(p.count), p.size);
  }
  // Two buffers: while tile k computes, the engine brings tile k+1's inputs into the other
  // buffer and drains tile k-1's output from it (the one DMA engine serialises them); what
  // exceeds the compute is exposed. The first tile's inputs and the last tile's output are
  // exposed whole.
  auto in = [&](size_t k) {
    return k < sizes.size() ? dma_engine_cycles(tab, int64_t(sizes[k]) * elem_bytes * inputs, 0)
                            : 0.0;
  };
  auto out = [&](size_t k) { return dma_engine_cycles(tab, int64_t(sizes[k]) * elem_bytes, 0); };
  if (!sizes.empty()) c.dma_exposed += in(0) + out(sizes.size() - 1);
  c.fixed += tab.node;
  for (size_t k = 0; k < sizes.size(); ++k) {
    const double comp = fixed + per_elem * ceil_div(sizes[k], t->cores);
    c.dma_exposed += std::max(0.0, in(k + 1) + (k > 0 ? out(k - 1) : 0.0) - comp);
  }
  t->cost = c;
}

}  // namespace

std::vector<Tiling> eltwise_tilings(const NodeKernel& nk, int elem_bytes) {
  const int n_el = int(nk.out.elems());
  const int a = 4 / elem_bytes;  // word-aligned tiles
  std::vector<Tiling> v;
  for (int c : tile_sizes(n_el)) {
    const int e = c == n_el ? c : std::min(n_el, (c + a - 1) / a * a);
    if (!v.empty() && v.back().h_tile == e) continue;
    Tiling t;
    t.h_tile = e;
    v.push_back(t);
  }
  return v;
}

bool complete_eltwise(const NodeKernel& nk, const CostTable& tab, int inputs, double fixed,
                      double per_elem, Tiling* t, int elem_bytes) {
  const int64_t n = nk.out.elems();
  if (t->h_tile < 1 || t->h_tile > n) return false;
  t->scheme = Scheme::kSpatial;
  t->n_h = ceil_div(n, t->h_tile);
  t->kin_tile = t->kout_tile = 1;
  t->n_kin = t->n_kout = 1;
  t->in_resident = t->n_h == 1;
  t->wmode = WeightsMode::kNone;
  const int copies = t->n_h > 1 ? 2 : 1;
  const int64_t bytes = int64_t(t->h_tile) * elem_bytes;
  add_buffer(t, "in", "input tile, result computed in place", bytes, copies);
  if (elem_bytes == 1) t->buffers.back().ctype = "uint8_t";
  if (inputs == 2) {
    add_buffer(t, "in2", "second input tile", bytes, copies);
    if (elem_bytes == 1) t->buffers.back().ctype = "uint8_t";
  }
  cost_eltwise(nk, tab, inputs, fixed, per_elem, elem_bytes, t);
  return true;
}

std::string eltwise_label(const Tiling& t) {
  return tiles("elems", t.h_tile, t.n_h);
}

}  // namespace at
