// --measure on gap8-emu and the calibration graphs: the measurer runs the whole graph once
// per candidate rank and the search keeps the fastest measured; the calibration graphs are
// valid and tile in both modes.
#include <gtest/gtest.h>

#include <algorithm>

#include "flow/calibrate.h"
#include "flow/measure.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "ops/op.h"
#include "random_graph.h"

namespace at {
namespace {

TEST(Calibration, GraphsAreValidAndTileInBothModes) {
  for (const char* mode : {"per_input_channel", "int32"}) {
    Graph g;
    std::string err;
    ASSERT_TRUE(parse_graph_text(calibration_graph(mode), "calibrate.yaml", &g, &err)) << err;
    TilingPlan p;
    ASSERT_TRUE(tile_graph(g, TilingOptions{}, &p, &err)) << err;
    std::vector<bool> kinds(op_table().size(), false);
    for (const NodeTiling& n : p.nodes) {
      kinds[size_t(n.nk.kind)] = true;
      EXPECT_GE(n.candidates.size(), 2u) << "calibration needs alternatives: " << n.nk.node;
    }
    // Every op with a named row in the cost table is calibrated (ops with a row of their own,
    // CostTable::rows, are calibrated from graphs that have them: calibrate --graph).
    for (const OpDef* d : op_table()) {
      if (!(d->stages & kInBody) || !d->codegen) continue;
      CostTable t;
      NodeKernel nk;
      nk.kind = d->kind;
      d->cost_row(&t, nk);
      if (t.rows.empty()) {
        EXPECT_TRUE(kinds[size_t(d->kind)]) << to_string(d->kind);
      }
    }
  }
}

TEST(Measure, KeepsTheFastestMeasuredOnTheEmulator) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_text(calibration_graph("int32"), "calibrate.yaml", &g, &err)) << err;
  RunOptions base;
  EmuMeasurer m(base);
  TilingOptions o;
  o.measure_k = 2;
  o.measurer = &m;
  TilingPlan p;
  ASSERT_TRUE(tile_graph(g, o, &p, &err)) << err;
  EXPECT_EQ(m.runs(), 2);
  for (const NodeTiling& n : p.nodes) {
    ASSERT_GE(n.best.measured, 0) << n.nk.node;
    for (size_t j = 0; j < std::min<size_t>(2, n.candidates.size()); ++j)
      EXPECT_LE(n.best.measured, n.candidates[j].measured) << n.nk.node;
  }
  // The chosen tilings are still bit-exact.
  RunOptions ro;
  ro.target = Target::kEmu;
  ro.tiling = &p;
  RunResult r;
  ASSERT_TRUE(run_graph(g, ro, &r, &err)) << err;
  EXPECT_TRUE(r.bit_exact);
}

}  // namespace
}  // namespace at
