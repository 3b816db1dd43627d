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

TEST(OpTable, EveryRowHasTheHooksOfItsStages) {
  for (const OpDef* d : op_table()) {
    const std::string n = to_string(d->kind);
    EXPECT_NE(d->stages, 0u) << n;
    EXPECT_TRUE(d->infer && d->ref && d->ref_float && d->fuse) << n;
    for (const AttrSpec& a : d->attrs) EXPECT_TRUE(a.key && a.field) << n;
    if (!d->attrs.empty()) {
      EXPECT_STRNE(d->attrs_hint, "") << n;
    }
    if (d->stages & kInBody) {
      EXPECT_TRUE(d->check_kernel && d->candidates && d->complete && d->label && d->cost_row &&
                  d->emit)
          << n;
      for (OpKind k : d->prologues) EXPECT_TRUE(op_def(k).stages & kInPrologue) << n;
      for (OpKind k : d->epilogues) EXPECT_TRUE(op_def(k).stages & kInEpilogue) << n;
    }
    EXPECT_TRUE(!d->has_weights || (d->stages & kInBody)) << n;
    EXPECT_TRUE(!d->streams_weights || (d->has_weights && d->weight_rows)) << n;
    EXPECT_TRUE(!d->needs_bias || d->own_bias) << n;
    EXPECT_GE(d->inputs, 1) << n;
  }
}

TEST(OpTable, CostRowsFitTheFeatures) {
  for (const OpDef* d : op_table()) {
    if (!d->cost_row) continue;
    CostTable t;
    NodeKernel nk;
    nk.kind = d->kind;
    const std::vector<double*> row = d->cost_row(&t, nk);
    EXPECT_GE(row.size(), 1u) << to_string(d->kind);
    EXPECT_LE(row.size(), size_t(kMaxFeatures)) << to_string(d->kind);
    // The same row again: calibration groups samples by it.
    EXPECT_EQ(d->cost_row(&t, nk).front(), row.front()) << to_string(d->kind);
  }
}

}  // namespace
}  // namespace at
