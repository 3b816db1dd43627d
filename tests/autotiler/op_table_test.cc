// The op table against itself: one row per OpKind in ir/ops.def order, and every row has the
// hooks its stages need (a body op can be tiled, costed, calibrated and emitted).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ops/op.h"

namespace at {
namespace {

TEST(OpTable, OneRowPerKindInOrder) {
  const std::vector<const OpDef*>& t = op_table();
  ASSERT_FALSE(t.empty());
  std::set<std::string> names;
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(size_t(t[i]->kind), i);
    EXPECT_EQ(&op_def(t[i]->kind), t[i]);
    EXPECT_TRUE(names.insert(to_string(t[i]->kind)).second) << to_string(t[i]->kind);
    EXPECT_EQ(op_from_string(to_string(t[i]->kind)), t[i]->kind);
  }
}

TEST(OpTable, EveryRowIsConsistent) {
  for (const OpDef* d : op_table()) {
    const std::string n = to_string(d->kind);
    EXPECT_NE(d->stages, 0u) << n;
    for (const AttrSpec& a : d->attrs)
      EXPECT_TRUE(a.key && (a.type == AttrSpec::Type::kFloat ? a.ff != nullptr : a.f[0] != nullptr))
          << n;
    if (!d->attrs.empty()) {
      EXPECT_STRNE(d->attrs_hint, "") << n;
    }
    for (OpKind k : d->prologues) EXPECT_TRUE(op_def(k).stages & kInPrologue) << n;
    for (OpKind k : d->epilogues) EXPECT_TRUE(op_def(k).stages & kInEpilogue) << n;
    EXPECT_TRUE(d->prologues.empty() || (d->stages & kInBody)) << n;
    EXPECT_TRUE(!d->has_weights || (d->stages & kInBody)) << n;
    EXPECT_TRUE(!d->streams_weights || d->has_weights) << n;
    EXPECT_TRUE(!d->needs_bias || d->own_bias) << n;
    EXPECT_GE(d->inputs, 0) << n;
  }
}

// A body op makes a node kernel: for a small map it has candidates that complete, a label,
// a cost row and a node function.
TEST(OpTable, EveryBodyOpTilesASmallMap) {
  for (const OpDef* d : op_table()) {
    if (!(d->stages & kInBody) || !d->codegen) continue;
    const std::string n = to_string(d->kind);
    // The op's own shape inference gives the output of a 4x6x6 input (k 1, out 4).
    Node nd;
    nd.weights = Param{};
    front::NodeSource ns;
    ns.cout = 4;
    ns.input_locs.resize(2);
    Tensor x;
    x.name = "x";
    x.shape = Shape{4, 6, 6};
    x.frac = 8;
    const std::vector<const Tensor*> ins = {&x, &x};
    Diag diag("t.yaml", "");
    ShapeCtx sc{nd, ns, ins, &diag};
    Op op;
    op.kind = d->kind;
    op.kh = op.kw = 1;
    op.out = 4;
    Shape out = x.shape;
    ASSERT_TRUE(d->infer(op, sc, &out)) << n << ": " << diag.str();
    NodeKernel nk;
    nk.kind = d->kind;
    nk.in = x.shape;
    nk.out = nk.conv_out = out;
    d->fuse(op, &nk);
    const std::vector<Tiling> c = d->candidates(nk);
    ASSERT_FALSE(c.empty()) << n;
    Tiling t = c.front();
    EXPECT_TRUE(complete_tiling(nk, TilingOptions{}, &t)) << n;
    EXPECT_GT(t.l1_bytes, 0) << n;
    EXPECT_FALSE(d->label(t).empty()) << n;
    CostTable tab;
    EXPECT_FALSE(d->cost_row(&tab, nk).empty()) << n;
  }
}

TEST(OpTable, CostRowsFitTheFeatures) {
  for (const OpDef* d : op_table()) {
    if (!(d->stages & kInBody) || !d->codegen) continue;
    CostTable t;
    NodeKernel nk;
    nk.kind = d->kind;
    const std::vector<double*> row = d->cost_row(&t, nk);
    EXPECT_GE(row.size(), 1u) << to_string(d->kind);
    EXPECT_LE(row.size(), size_t(kMaxFeatures)) << to_string(d->kind);
    // The same row again: calibration groups samples by it.
    EXPECT_EQ(d->cost_row(&t, nk).front(), row.front()) << to_string(d->kind);
    // The general row multiplies the same features.
    EXPECT_EQ(d->general_cost_row(&t, nk).size(), d->cost_row(&t, nk).size()) << to_string(d->kind);
  }
}

}  // namespace
}  // namespace at
