#include "flow/calibrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>

#include "flow/compile.h"
#include "flow/run.h"
#include "front/parse.h"
#include "ops/op.h"
#include "ref/int8_executor.h"
#include "tiling/fuse8.h"
#include "tiling/tiling.h"

namespace at {

std::string calibration_graph(const std::string& mode) {
  // Shapes like DroNet's, smaller: a one-channel 5x5/2 conv with pooling, 3x3 at strides 1
  // and 2, 1x1 shortcuts at strides 1 and 2, 5x5 over many channels, relu, add, pool, linear;
  // and the shapes the kernels run on other paths or cost otherwise (bk_conv_path), each with
  // its own cost row: one-channel convs without pooling (1x1, 3x3, 5x5 at strides 1 and 2)
  // and with other pooled shapes, 5x5/2 and pooled 3x3/2 over many channels.
  int seed = 0;
  auto p = [&](const char* key, int frac) {
    return std::string("    ") + key + ": {synthetic: {seed: " + std::to_string(++seed) +
           ", range: [-256, 255]}, frac: " + std::to_string(frac) + "}\n";
  };
  auto conv = [&](const std::string& name, const std::string& in, int k, int s, int pad, int out,
                  const std::string& epi) {
    return "  - name: " + name + "\n    inputs: [" + in + "]\n    output: {name: " + name +
           ", frac: 10}\n    prologue: [set_bias]\n    body: [conv: {k: " + std::to_string(k) +
           ", stride: " + std::to_string(s) + ", pad: " + std::to_string(pad) +
           ", out: " + std::to_string(out) + "}]\n" +
           (epi.empty() ? std::string() : "    epilogue: [" + epi + "]\n") + p("weights", 10) +
           p("bias", 10);
  };
  std::string y = "name: calibrate_" + mode + "\nmode: " + mode +
                  "\ninput: {name: x, shape: [1, 96, 96], frac: 10}\nnodes:\n";
  y += conv("c0", "x", 5, 2, 2, 16, "max_pool: {k: 2, stride: 2}");  // [16, 24, 24]
  y += "  - name: r0\n    inputs: [c0]\n    output: r0\n    body: [relu]\n";
  y += conv("c1", "r0", 3, 1, 1, 16, "relu");  // [16, 24, 24]
  y += conv("c2", "c1", 3, 2, 1, 32, "");      // [32, 12, 12]
  y += conv("c3", "c0", 1, 2, 0, 32, "");      // [32, 12, 12]
  y += "  - name: a0\n    inputs: [c2, c3]\n    output: a0\n    body: [add]\n";
  y += conv("c4", "a0", 3, 1, 1, 32, "relu");  // [32, 12, 12]
  y += conv("c5", "c4", 1, 1, 0, 16, "");      // [16, 12, 12]
  y += conv("c6", "r0", 5, 1, 2, 8, "");       // [8, 24, 24]
  y += "  - name: p0\n    inputs: [c5]\n    output: p0\n    body: [max_pool: {k: 2, stride: 2}]\n";
  y += "  - name: l0\n    inputs: [p0]\n    output: {name: l0, frac: 10}\n"
       "    body: [linear: {out: 8}]\n" +
       p("weights", 10) + p("bias", 10);
  const std::string pool = "max_pool: {k: 2, stride: 2}";
  y += conv("c7", "x", 5, 1, 2, 2, "");      // [2, 96, 96]
  y += conv("c8", "x", 5, 2, 2, 8, "");      // [8, 48, 48]
  y += conv("c9", "x", 3, 1, 1, 2, "");      // [2, 96, 96]
  y += conv("c10", "x", 3, 2, 1, 8, "");     // [8, 48, 48]
  y += conv("c11", "x", 1, 1, 0, 2, "");     // [2, 96, 96]
  y += conv("c12", "x", 1, 2, 0, 8, "");     // [8, 48, 48]
  y += conv("c13", "x", 3, 2, 1, 8, pool);   // [8, 24, 24]
  y += conv("c14", "x", 5, 1, 2, 4, pool);   // [4, 48, 48]
  y += conv("c15", "r0", 5, 2, 2, 16, "");   // [16, 12, 12]
  y += conv("c16", "c6", 3, 2, 1, 8, pool);  // [8, 6, 6]
  y += "outputs: [c6, l0, c7, c8, c9, c10, c11, c12, c13, c14, c15, c16]\n";
  return y;
}

SpreadConv spread_conv(uint32_t seed) {
  uint64_t s = seed * 0x9E3779B97F4A7C15ull + 1;
  auto pick = [&](int n) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    return int(s % uint64_t(n));
  };
  static const int ks[] = {1, 3, 5};
  static const int cins[] = {1, 2, 3, 4, 5, 7, 8, 12, 16, 24, 32, 48, 64, 96, 128};
  static const int couts[] = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 128};
  static const int cores[] = {8, 8, 8, 4, 2};
  const int k = ks[pick(3)], stride = 1 + pick(2);
  const int cin = cins[pick(15)];
  int cout = couts[pick(13)];
  const bool pool = pick(4) == 0, relu = pick(2) == 0, i32 = pick(2) == 0;
  const int pad = pick(3) == 0 ? 0 : k / 2;
  const bool large = pick(2) == 0;
  int hw = large ? 24 + 8 * pick(10) : 4 + pick(13);
  auto out = [&](int h) { return (h + 2 * pad - k) / stride + 1; };
  // Bounded work (an emulator run of seconds) and a pooled layer's whole-channel input
  // rows within L1.
  auto fits = [&](int h) {
    const int64_t o = out(h);
    if (pool && int64_t(cin) * (k + stride) * h * 2 > 16 * 1024) return false;
    if ((int64_t(cin) * h * h + cout * o * o) * 2 > 192 * 1024) return false;
    return int64_t(cout) * o * o * cin * k * k <= 4000000;
  };
  // The weights whole in L2 with room to spare, and the maps too.
  while (cout > 1 && int64_t(cout) * cin * k * k * 2 > 160 * 1024) cout /= 2;
  while (hw > 4 && !fits(hw)) hw -= hw > 16 ? 8 : 2;
  while (out(hw) < (pool ? 2 : 1)) ++hw;
  SpreadConv c;
  c.cores = cores[pick(5)];
  std::string epi;
  if (relu) epi += "relu";
  if (pool) epi += std::string(epi.empty() ? "" : ", ") + "max_pool: {k: 2, stride: 2}";
  auto yaml = [&]() {
    return "name: spread_" + std::to_string(seed) +
           "\nmode: " + (i32 ? "int32" : "per_input_channel") + "\ninput: {name: x, shape: [" +
           std::to_string(cin) + ", " + std::to_string(hw) + ", " + std::to_string(hw) +
           "], frac: 8}\nnodes:\n  - name: conv\n    inputs: [x]\n    output: {name: y, frac: 8}\n"
           "    prologue: [set_bias]\n    body: [conv: {k: " +
           std::to_string(k) + ", stride: " + std::to_string(stride) +
           ", pad: " + std::to_string(pad) + ", out: " + std::to_string(cout) + "}]\n" +
           (epi.empty() ? "" : "    epilogue: [" + epi + "]\n") +
           "    weights: {synthetic: {seed: 1, range: [-64, 63]}, frac: 8}\n"
           "    bias: {synthetic: {seed: 2, range: [-64, 63]}, frac: 8}\noutputs: [y]\n";
  };
  // A layer that fits no tiling in L1 (a pooled one keeps its input channels whole) gets
  // narrower maps, then fewer output channels.
  for (;;) {
    c.yaml = yaml();
    Graph g;
    TilingPlan plan;
    TilingOptions o;
    o.cores = c.cores;
    std::string err;
    if (parse_graph_text(c.yaml, "spread.yaml", &g, &err) && tile_graph(g, o, &plan, &err)) break;
    if (hw > 8 && out(hw - 2) >= (pool ? 2 : 1))
      hw -= hw > 16 ? 8 : 2;
    else if (cout > 1)
      cout /= 2;
    else
      break;
  }
  return c;
}

namespace {

struct Sample {
  NodeKernel nk;
  ComputeFeatures f;
  double compute;                  // measured cycles in forks
  double overhead;                 // measured cycles outside forks, DMA waits and L3
  double dma_stall;                // measured DMA waits
  double dma_predicted;            // the model's exposed DMA (engine rates from GAP8.md)
  double steps, transfers, nodes;  // the model's counts
  double l3_cycles, l3_bytes;
};

// Non-negative least squares by elimination of negative coefficients: fits y ~ X c over
// the columns in `use`, returns false when there are too few samples.
bool fit(const std::vector<std::vector<double>>& X, const std::vector<double>& y, int n,
         std::vector<double>* c) {
  c->assign(size_t(n), 0.0);
  std::vector<bool> use(size_t(n), true);
  for (int col = 0; col < n; ++col) {
    bool any = false;
    for (const auto& row : X) any = any || row[size_t(col)] != 0;
    use[size_t(col)] = any;
  }
  for (int iter = 0; iter <= n; ++iter) {
    std::vector<int> cols;
    for (int i = 0; i < n; ++i)
      if (use[size_t(i)]) cols.push_back(i);
    const size_t m = cols.size();
    if (m == 0) return true;
    if (X.size() < m) return false;
    // Normal equations on columns scaled to unit maximum (conditioning).
    std::vector<double> scale(m, 0.0);
    for (size_t j = 0; j < m; ++j)
      for (const auto& row : X) scale[j] = std::max(scale[j], std::fabs(row[size_t(cols[j])]));
    std::vector<std::vector<double>> A(m, std::vector<double>(m + 1, 0.0));
    for (size_t r = 0; r < X.size(); ++r)
      for (size_t i = 0; i < m; ++i) {
        const double xi = X[r][size_t(cols[i])] / scale[i];
        for (size_t j = 0; j < m; ++j) A[i][j] += xi * X[r][size_t(cols[j])] / scale[j];
        A[i][m] += xi * y[r];
      }
    for (size_t i = 0; i < m; ++i) A[i][i] += 1e-9 * (1.0 + A[i][i]);
    for (size_t i = 0; i < m; ++i) {
      size_t piv = i;
      for (size_t r = i + 1; r < m; ++r)
        if (std::fabs(A[r][i]) > std::fabs(A[piv][i])) piv = r;
      std::swap(A[i], A[piv]);
      if (std::fabs(A[i][i]) < 1e-300) return false;
      for (size_t r = 0; r < m; ++r) {
        if (r == i) continue;
        const double q = A[r][i] / A[i][i];
        for (size_t j = i; j <= m; ++j) A[r][j] -= q * A[i][j];
      }
    }
    bool negative = false;
    c->assign(size_t(n), 0.0);
    for (size_t i = 0; i < m; ++i) {
      const double v = A[i][m] / A[i][i] / scale[i];
      (*c)[size_t(cols[i])] = v;
      if (v < 0) negative = true;
    }
    if (!negative) return true;
    // Drop the most negative coefficient and refit.
    int worst = -1;
    for (int i : cols)
      if ((*c)[size_t(i)] < 0 && (worst < 0 || (*c)[size_t(i)] < (*c)[size_t(worst)])) worst = i;
    use[size_t(worst)] = false;
  }
  return true;
}

// Fits a row to minimise the relative error of its samples (each equation divided by its
// measured cycles): the model is judged per node, and a small layer's 20% matters as much
// as a large one's.
bool fit_row(const std::vector<Sample>& s, int n, const std::vector<double*>& dst) {
  std::vector<std::vector<double>> X;
  std::vector<double> y;
  for (const Sample& e : s) {
    const double w = e.compute > 0 ? 1.0 / e.compute : 1.0;
    std::vector<double> row(e.f.v, e.f.v + n);
    for (double& x : row) x *= w;
    X.push_back(row);
    y.push_back(e.compute * w);
  }
  std::vector<double> c;
  if (s.empty() || !fit(X, y, n, &c)) return false;
  for (int i = 0; i < n; ++i) *dst[size_t(i)] = c[size_t(i)];
  return true;
}

// The model's count of steps, of DMA transfers and of node set-ups of a tiling: its fixed
// cost under a table whose only non-zero constant is step, dma_setup or node.
void counts(const NodeKernel& nk, const Tiling& t, int cores, double* steps, double* transfers,
            double* nodes) {
  CostTable one;
  one.step = 1;
  TilingOptions o;
  o.cores = cores;
  o.table = &one;
  Tiling x = t;
  complete_tiling(nk, o, &x);
  *steps = x.cost.fixed;
  one.step = 0;
  one.dma_setup = 1;
  x = t;
  complete_tiling(nk, o, &x);
  *transfers = x.cost.fixed;
  one.dma_setup = 0;
  one.node = 1;
  x = t;
  complete_tiling(nk, o, &x);
  *nodes = x.cost.fixed;
}

}  // namespace

bool calibrate(const CalibrationOptions& opt, CalibrationResult* out, std::string* err) {
  *out = CalibrationResult{};
  std::vector<Sample> samples;
  struct Kept {
    Graph g;
    TilingPlan plan;
    RunResult run;
    int cores;
  };
  std::vector<Kept> check_runs;
  struct Set {
    Graph g;
    bool extra;        // parameters from opt.weights_dir and opt.input_path
    bool two_budgets;  // the default L1 budget and a small one
    int cores;
  };
  std::vector<Set> sets;
  for (const char* mode : {"per_input_channel", "int32"}) {
    Set s{Graph{}, false, true, opt.cores};
    if (!parse_graph_text(calibration_graph(mode), std::string("calibrate_") + mode + ".yaml", &s.g,
                          err))
      return false;
    sets.push_back(std::move(s));
  }
  for (const std::string& file : opt.graphs)
    for (Mode m : {Mode::kPerInputChannel, Mode::kInt32}) {
      Graph g;
      if (!parse_graph_file(file, &g, err)) return false;
      if (ref::is_int8_graph(g)) {
        // int8: one arithmetic (no mode), the nodes as the flow fuses them.
        if (m == Mode::kInt32) continue;
        std::vector<int> origin;
        g = fuse_int8_epilogues(g, &origin);
      }
      Set s{with_mode(g, m), true, false, opt.cores};
      s.g.name += m == Mode::kInt32 ? "_int32" : "_per_input_channel";
      sets.push_back(std::move(s));
    }
  for (uint32_t seed : opt.spread) {
    const SpreadConv sc = spread_conv(seed);
    Set s{Graph{}, false, false, sc.cores};
    if (!parse_graph_text(sc.yaml, "spread_" + std::to_string(seed) + ".yaml", &s.g, err))
      return false;
    sets.push_back(std::move(s));
  }
  // The runs below: per fixed set 2 budgets x plans, per extra set plans, then per round one
  // run of every set.
  int total_runs = 0;
  for (const Set& s : sets) total_runs += (s.two_budgets ? 2 : 1) * opt.plans + opt.rounds;
  // Runs plans [k0, k1) of every node of a set under `table` (nullptr: the checked-in one)
  // and adds their layers to the samples.
  auto sample_set = [&](const Set& set, int64_t budget, const CostTable* table, int k0, int k1,
                        bool keep) -> bool {
    const Graph& g = set.g;
    const std::string mode = g.name;
    TilingOptions to;
    to.cores = set.cores;
    to.l1_budget = budget;
    to.table = table;
    TilingPlan base;
    if (!tile_graph(g, to, &base, err)) return false;
    for (int k = k0; k < k1; ++k) {
      TilingPlan trial = base;
      for (NodeTiling& n : trial.nodes)
        n.best = n.candidates[std::min(size_t(k), n.candidates.size() - 1)];
      RunOptions ro;
      ro.target = Target::kEmu;
      ro.tiling = &trial;
      ro.compile.tiling = to;
      ro.check_reference = true;
      if (set.extra) {
        ro.weights_dir = opt.weights_dir;
        ro.input_path = opt.input_path;
      }
      RunResult r;
      if (!run_graph(g, ro, &r, err)) return false;
      if (!r.bit_exact) {
        *err = "calibration graph " + mode + " is not bit-exact on gap8-emu";
        return false;
      }
      ++out->runs;
      if (opt.on_run) opt.on_run(out->runs, total_runs);
      if (opt.verbose)
        std::cerr << "calibrate: " << mode << ", L1 " << budget << ", plan " << k << ": "
                  << r.total_cycles << " cycles\n";
      for (size_t i = 0; i < g.nodes.size(); ++i) {
        const NodeTiling& nt = trial.nodes[i];
        const LayerResult& l = r.layers[i];
        Sample smp;
        smp.nk = nt.nk;
        smp.f = nt.best.cost.features;
        // The fitted rows take what the model leaves them: a pooled split's finish is costed
        // by the max-pool row (cost_model.h).
        smp.compute = double(l.compute) - pool_finish_cycles(default_cost_table(), smp.f);
        smp.overhead =
            double(l.cycles) - double(l.l3_cycles) - double(l.compute) - double(l.dma_stall);
        smp.dma_stall = double(l.dma_stall);
        smp.dma_predicted = nt.best.cost.dma_exposed;
        counts(nt.nk, nt.best, set.cores, &smp.steps, &smp.transfers, &smp.nodes);
        smp.l3_cycles = double(l.l3_cycles);
        const mem::L3Params& l3 = r.compiled.memory.l3[i];
        smp.l3_bytes = double(l3.weights_bytes + l3.bias_bytes);
        samples.push_back(smp);
      }
      if (keep) check_runs.push_back({g, trial, r, set.cores});
    }
    return true;
  };
  for (const Set& set : sets)
    for (int64_t budget : {kDefaultL1Budget, int64_t(20 * 1024)}) {
      if (!set.two_budgets && budget != kDefaultL1Budget) continue;
      const bool keep = opt.rounds == 0 && budget == kDefaultL1Budget;  // else the last round's
      if (!sample_set(set, budget, nullptr, 0, 1, keep) ||
          !sample_set(set, budget, nullptr, 1, opt.plans, false))
        return false;
    }
  // Fits the table to all samples so far.
  auto fit_table = [&]() -> bool {
    CostTable t = default_cost_table();
    // One coefficient row per row the op table gives the samples (a conv row per kernel size,
    // stride, kernel path and mode the sampled graphs have), fitted to its samples in the
    // order the rows first appear; and the general rows (conv: per path and mode) fitted to
    // all their samples. A row sampled on fewer than kMinShapes layer shapes takes its
    // general row's values: fitted alone it would follow the few shapes it saw.
    constexpr size_t kMinShapes = 6;
    t.conv.clear();
    for (const Sample& s : samples) {
      kernel_def(s.nk.kind, s.nk.int8).cost_row(&t, s.nk);
      kernel_def(s.nk.kind, s.nk.int8).general_cost_row(&t, s.nk);
    }
    struct Row {
      std::vector<double*> coef, general;
      std::vector<Sample> samples;
      std::set<std::string> shapes;
    };
    std::vector<Row> rows;
    auto row_of = [&](const std::vector<double*>& r, const std::vector<double*>& g) -> Row& {
      for (Row& x : rows)
        if (x.coef.front() == r.front()) return x;
      rows.push_back({r, g, {}, {}});
      return rows.back();
    };
    for (const Sample& s : samples) {
      const OpDef& d = kernel_def(s.nk.kind, s.nk.int8);
      const std::vector<double*> r = d.cost_row(&t, s.nk), g = d.general_cost_row(&t, s.nk);
      const std::string shape = to_string(s.nk.in) + to_string(s.nk.out) + " " +
                                std::to_string(s.nk.k) + "/" + std::to_string(s.nk.stride) + " " +
                                std::to_string(s.nk.pad) + " " + std::to_string(s.nk.pool_k);
      for (Row* x : {&row_of(r, g), &row_of(g, g)}) {
        x->samples.push_back(s);
        x->shapes.insert(shape);
        if (r.front() == g.front()) break;
      }
    }
    for (bool general : {true, false})
      for (Row& x : rows) {
        if ((x.coef.front() == x.general.front()) != general) continue;
        if (!general && x.shapes.size() < kMinShapes) {
          for (size_t i = 0; i < x.coef.size(); ++i) *x.coef[i] = *x.general[i];
          continue;
        }
        // Nodes that compute nothing (a concat that only moves values) leave the row as it is.
        bool any = false;
        for (const Sample& e : x.samples)
          for (size_t i = 0; i < x.coef.size(); ++i) any = any || e.f.v[i] != 0;
        if (!any) continue;
        if (!fit_row(x.samples, int(x.coef.size()), x.coef)) {
          if (!general) {
            for (size_t i = 0; i < x.coef.size(); ++i) *x.coef[i] = *x.general[i];
            continue;
          }
          *err = std::string("calibration: too few samples for a ") +
                 to_string(x.samples.front().nk.kind) + " row (" +
                 std::to_string(x.samples.size()) + " nodes of " + std::to_string(x.shapes.size()) +
                 " shapes for " + std::to_string(x.coef.size()) +
                 " coefficients): try more --plans";
          return false;
        }
      }
    {
      std::vector<std::vector<double>> X;
      std::vector<double> y, c;
      // Relative to each node's cycles, as the rows (fit_row): the per-step and per-transfer
      // costs must hold for a small element-wise node as for a large conv. They also take
      // what the engine rates leave out of the DMA waits (each transfer's latency): the
      // fitted cycles are all but the compute and the model's exposed DMA.
      for (const Sample& s : samples) {
        const double total = s.compute + s.overhead + s.dma_stall;
        const double w = total > 0 ? 1.0 / total : 1.0;
        X.push_back({s.steps * w, s.transfers * w, s.nodes * w});
        y.push_back((s.overhead + s.dma_stall - s.dma_predicted) * w);
      }
      if (fit(X, y, 3, &c)) {
        t.step = c[0];
        t.dma_setup = c[1];
        t.node = c[2];
      }
      X.clear();
      y.clear();
      for (const Sample& s : samples)
        if (s.l3_bytes > 0) {
          X.push_back({1.0, s.l3_bytes});
          y.push_back(s.l3_cycles);
        }
      if (fit(X, y, 2, &c)) {
        t.l3_setup = c[0];
        t.l3_per_byte = c[1];
      }
    }
    // The DMA engine itself: GAP8.md's measured rates, as gap8-emu models them.
    t.dma_per_byte = 1.0 / 8.14545;
    t.dma_per_line = 0.0759;
    t.fork = 0;  // part of every kind's fixed term
    out->samples = int(samples.size());
    t.source = "autotiler calibrate (gap8-emu, " + std::to_string(out->runs) + " runs, " +
               std::to_string(out->samples) + " samples)";
    out->table = t;
    return true;
  };
  if (!fit_table()) return false;
  // Refinement: the fitted model's own choices (its best tiling of every node) are run and
  // added to the samples, then the table is fitted again. Without it the model can prefer
  // tilings far from every sample (say one input channel per step) where it extrapolates.
  for (int round = 0; round < opt.rounds; ++round) {
    const CostTable fitted = out->table;
    for (const Set& set : sets)
      if (!sample_set(set, kDefaultL1Budget, &fitted, 0, 1, round + 1 == opt.rounds)) return false;
    if (!fit_table()) return false;
  }
  for (const Kept& kr : check_runs) {
    TilingOptions o;
    o.cores = kr.cores;
    o.table = &out->table;
    for (size_t i = 0; i < kr.g.nodes.size(); ++i) {
      Tiling x = kr.plan.nodes[i].best;
      complete_tiling(kr.plan.nodes[i].nk, o, &x);
      const LayerResult& l = kr.run.layers[i];
      out->check.push_back({kr.g.name, kr.g.nodes[i].name, to_string(kr.plan.nodes[i].nk.kind),
                            double(l.cycles) - double(l.l3_cycles), x.cost.total()});
    }
  }
  return true;
}

}  // namespace at
