// Tiling search: footprints, schemes, the no-fit diagnostic, determinism, DroNet decisions.
#include <gtest/gtest.h>

#include <algorithm>

#include "front/parse.h"
#include "ops/op.h"
#include "tiling/tiling.h"

namespace at {
namespace {

Graph dronet() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/dronet.yaml", &g, &err)) << err;
  return g;
}

TEST(Tiling, EveryCandidateFitsAndCountsItsBuffers) {
  const Graph g = dronet();
  TilingOptions opt;
  for (int64_t budget : {int64_t(16 * 1024), int64_t(kDefaultL1Budget)}) {
    opt.l1_budget = budget;
    TilingPlan p;
    std::string err;
    ASSERT_TRUE(tile_graph(g, opt, &p, &err)) << err;
    for (const NodeTiling& n : p.nodes) {
      ASSERT_FALSE(n.candidates.empty());
      for (const Tiling& t : n.candidates) {
        EXPECT_LE(t.l1_bytes, budget);
        int64_t sum = 0, end = 0;
        for (const L1Buffer& b : t.buffers) {
          EXPECT_EQ(b.offset % kL1Align, 0);
          EXPECT_EQ(b.offset, end) << "buffers are packed in order";
          sum += b.bytes * b.copies;
          end = b.offset + b.bytes * b.copies;
        }
        EXPECT_EQ(sum, t.l1_bytes);
        if (t.scheme == Scheme::kFeature && n.nk.kind == OpKind::kConv) {
          EXPECT_EQ(t.n_h, 1);
        }
        if (n.nk.pool_k) {
          EXPECT_EQ(t.n_kin, 1);
        }
        // Whatever is refilled during the loop is double-buffered.
        if (!t.in_resident) {
          EXPECT_EQ(t.buffer("in")->copies, 2);
        }
        if (t.wmode == WeightsMode::kPerKout || t.wmode == WeightsMode::kPerStep) {
          EXPECT_EQ(t.buffer("w")->copies, 2);
        }
        if (n.nk.mode == Mode::kInt32 && t.n_kin > 1 && n.nk.kind == OpKind::kConv) {
          EXPECT_NE(t.buffer("acc"), nullptr);
        }
      }
      // Best first.
      for (size_t i = 1; i < n.candidates.size(); ++i)
        EXPECT_LE(n.candidates[i - 1].cost.total(), n.candidates[i].cost.total());
    }
  }
}

TEST(Tiling, RowSpansOverlapByTheReceptiveField) {
  const Graph g = dronet();
  NodeKernel nk;
  std::string err;
  ASSERT_TRUE(classify_node(g, 0, &nk, &err)) << err;  // conv 5x5/2 pad 2 + pool 2x2/2
  EXPECT_EQ(nk.conv_out, (Shape{32, 100, 100}));
  RowSpan a = row_span(nk, 0, 5);  // pooled rows 0..4 = conv rows 0..9
  EXPECT_EQ(a.conv_rows, 10);
  EXPECT_EQ(a.pad_top, 2);
  EXPECT_EQ(a.in_y0, 0);
  EXPECT_EQ(a.in_rows, 21);         // rows -2 .. 20, the first two virtual
  RowSpan b = row_span(nk, 5, 10);  // conv rows 10..19: input rows 18 .. 40
  EXPECT_EQ(b.in_y0, 18);
  EXPECT_EQ(b.in_rows, 23);
  EXPECT_EQ(b.pad_top, 0);
  RowSpan c = row_span(nk, 45, 50);  // conv rows 90..99: input rows 178 .. 200 (one virtual)
  EXPECT_EQ(c.in_y0, 178);
  EXPECT_EQ(c.in_rows, 22);
  EXPECT_EQ(c.pad_bottom, 1);
}

TEST(Tiling, NoFitNamesTheNodeTheFootprintAndTheBudget) {
  const Graph g = dronet();
  TilingOptions opt;
  opt.l1_budget = 1024;
  TilingPlan p;
  std::string err;
  ASSERT_FALSE(tile_graph(g, opt, &p, &err));
  EXPECT_NE(err.find("graphs/dronet.yaml:"), std::string::npos) << err;
  EXPECT_NE(err.find(": error: node 'conv1' fits no tiling in L1: the smallest footprint is "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find(" bytes, the budget 1024 bytes"), std::string::npos) << err;
}

TEST(Tiling, DeterministicAndIndependentOfOtherNodes) {
  const Graph g = dronet();
  TilingOptions opt;
  TilingPlan a, b;
  std::string err;
  ASSERT_TRUE(tile_graph(g, opt, &a, &err)) << err;
  ASSERT_TRUE(tile_graph(g, opt, &b, &err)) << err;
  EXPECT_EQ(describe(g, a, true), describe(g, b, true));
  NodeTiling alone;
  ASSERT_TRUE(enumerate_tilings(g, 8, opt, &alone, &err)) << err;
  EXPECT_EQ(alone.best.label(), a.nodes[8].best.label());
}

// Which scheme wins is the cost model's call (with the checked-in table every DroNet conv
// runs spatial); the search weighs both for every conv whose whole maps fit L1 (all but
// conv1, 200x200).
TEST(Tiling, DroNetWeighsBothSchemesAndFitsTheDefaultBudget) {
  const Graph g = dronet();
  TilingPlan p;
  std::string err;
  ASSERT_TRUE(tile_graph(g, TilingOptions{}, &p, &err)) << err;
  EXPECT_LE(p.l1_peak(), kDefaultL1Budget);
  EXPECT_EQ(kDefaultL1Budget, RT_L1_HEAP_SIZE);
  for (const NodeTiling& n : p.nodes) {
    if (n.nk.kind != OpKind::kConv) continue;
    int schemes[2] = {0, 0};
    for (const Tiling& t : n.candidates) ++schemes[t.scheme == Scheme::kFeature];
    const std::string& name = g.nodes[size_t(n.nk.node)].name;
    EXPECT_GT(schemes[0], 0) << name;
    if (name != "conv1") {
      EXPECT_GT(schemes[1], 0) << name;
    }
  }
}

// A measurer that "measures" a fixed function of the tiling, so the choice is known.
class FakeMeasurer : public Measurer {
 public:
  int runs = 0;
  bool measure(const Graph&, const TilingPlan& p, std::vector<double>* cyc, std::string*) override {
    ++runs;
    cyc->clear();
    // Faster the more L1 a candidate uses: the opposite of nothing in particular.
    for (const NodeTiling& n : p.nodes) cyc->push_back(1e6 - double(n.best.l1_bytes));
    return true;
  }
};

TEST(Tiling, MeasureKeepsTheFastestMeasuredOfTheKBest) {
  const Graph g = dronet();
  TilingOptions opt;
  TilingPlan model;
  std::string err;
  ASSERT_TRUE(tile_graph(g, opt, &model, &err)) << err;
  FakeMeasurer fm;
  opt.measure_k = 3;
  opt.measurer = &fm;
  TilingPlan p;
  ASSERT_TRUE(tile_graph(g, opt, &p, &err)) << err;
  EXPECT_EQ(fm.runs, 3) << "one run measures a candidate of every node";
  for (size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeTiling& n = p.nodes[i];
    const size_t k = std::min<size_t>(3, n.candidates.size());
    int64_t most = 0;
    for (size_t j = 0; j < k; ++j) most = std::max(most, model.nodes[i].candidates[j].l1_bytes);
    EXPECT_EQ(n.best.l1_bytes, most) << g.nodes[i].name;
    EXPECT_GE(n.best.measured, 0);
  }
  opt.measurer = nullptr;
  EXPECT_FALSE(tile_graph(g, opt, &p, &err));
}

// A measurer whose first candidate set cannot run (as when its plan overflows L2).
class SkippingMeasurer : public FakeMeasurer {
 public:
  bool measure(const Graph& g, const TilingPlan& p, std::vector<double>* cyc,
               std::string* err) override {
    if (runs++ == 0) {
      cyc->clear();
      *err = "the plan overflows L2";
      return true;
    }
    --runs;
    return FakeMeasurer::measure(g, p, cyc, err);
  }
};

TEST(Tiling, MeasureSkipsACandidateSetThatCannotRunAndSaysSo) {
  const Graph g = dronet();
  TilingOptions opt;
  SkippingMeasurer sm;
  opt.measure_k = 2;
  opt.measurer = &sm;
  TilingPlan p;
  std::string err;
  ASSERT_TRUE(tile_graph(g, opt, &p, &err)) << err;
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_EQ(p.notes[0],
            "--measure run 1 (candidate 1 of every node) skipped: the plan overflows L2");
  EXPECT_NE(describe(g, p, false)
                .find("note: --measure run 1 (candidate 1 of every node) "
                      "skipped: the plan overflows L2\n"),
            std::string::npos);
  for (const NodeTiling& n : p.nodes) {
    if (n.candidates.size() > 1) {
      EXPECT_GE(n.candidates[0].measured, 0) << "run 2 measured it";
    }
  }
}

TEST(CostTable, ComputeIsTheCoefficientRowTimesTheFeatures) {
  const Graph g = dronet();
  TilingPlan p;
  std::string err;
  ASSERT_TRUE(tile_graph(g, TilingOptions{}, &p, &err)) << err;
  const CostTable& t = default_cost_table();
  for (const NodeTiling& n : p.nodes) {
    const ComputeFeatures& f = n.best.cost.features;
    // The op table's row of the node (for a conv, the table's row of its kernel size, stride
    // and path, else the path's general row): the coefficients the features multiply.
    double v = 0;
    CostTable copy = t;
    const size_t rows = copy.conv.size();
    std::vector<double*> row = op_def(n.nk.kind).cost_row(&copy, n.nk);
    if (copy.conv.size() != rows) {
      copy = t;
      row = op_def(n.nk.kind).general_cost_row(&copy, n.nk);
    }
    ASSERT_EQ(copy.conv.size(), rows)
        << "the table has no row for " << g.nodes[size_t(n.nk.node)].name;
    for (size_t i = 0; i < row.size(); ++i) v += *row[i] * f.v[i];
    EXPECT_NEAR(v, n.best.cost.compute, 1e-6 * (1 + v)) << to_string(n.nk.kind);
    EXPECT_GE(f.v[0], double(n.best.steps()) * (n.nk.kind == OpKind::kConv ? 1 : 0));
  }
}

TEST(CostTable, SourceRoundTripsTheCheckedInTable) {
  const CostTable& t = default_cost_table();
  EXPECT_FALSE(t.conv.empty());
  const std::string src = cost_table_source(t);
  EXPECT_NE(src.find("t.dma_per_byte = "), std::string::npos);
  // Every mode has a coefficient row.
  for (Mode m : {Mode::kPerInputChannel, Mode::kInt32})
    for (int k : {1, 3, 5}) EXPECT_EQ(conv_coef(t, k, 1, 2, 0, m).mode, m);
}

TEST(CostTable, SourceHoldsTheRowsOfOtherOps) {
  CostTable t;
  EXPECT_EQ(cost_table_source(t).find("t.rows"), std::string::npos);
  t.rows["b_op"] = {1, 2.5};
  t.rows["a_op"] = {3};
  const std::string src = cost_table_source(t);
  const size_t a = src.find("t.rows[\"a_op\"] = {3};\n");
  const size_t b = src.find("t.rows[\"b_op\"] = {1, 2.5};\n");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(a, b);  // by name: deterministic
}

}  // namespace
}  // namespace at
