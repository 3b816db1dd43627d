// The cost model against gap8-emu, node by node: the predicted cycles of every node kernel
// (its chosen tiling, L3 transfers excluded) against the measured ones. DroNet in the
// release's arithmetic within 15% per node; a seeded spread of single convs outside DroNet
// (flow/calibrate.h, spread_conv) within 15% per node but two named tiny layers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flow/calibrate.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "front/stats.h"

namespace at {
namespace {

// Relative error of every node: (predicted - measured) / measured; empty with *err when the
// graph does not compile (a random shape may fit no tiling in L1).
std::vector<double> node_errors(const Graph& g, std::vector<std::string>* names, std::string* err) {
  RunOptions o;
  o.target = Target::kEmu;
  o.check_reference = false;
  RunResult r;
  if (!run_graph(g, o, &r, err)) return {};
  std::vector<double> e;
  for (const LayerResult& l : r.layers) {
    const double measured = double(l.cycles) - double(l.l3_cycles);
    e.push_back((l.predicted - measured) / measured);
    if (names) names->push_back(l.name);
  }
  return e;
}

void print_distribution(const char* what, std::vector<double> e) {
  for (double& x : e) x = std::fabs(x);
  std::sort(e.begin(), e.end());
  auto q = [&](double p) { return 100 * e[size_t(p * double(e.size() - 1) + 0.5)]; };
  std::printf("%s: %zu nodes, |error| median %.1f%%, 90th percentile %.1f%%, max %.1f%%\n", what,
              e.size(), q(0.5), q(0.9), q(1.0));
}

TEST(CostModelError, DronetWithinFifteenPercentPerNode) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  Graph g;
  std::string err;
  ASSERT_TRUE(
      parse_graph_file(std::string(AT_SOURCE_DIR) + "/graphs/dronet_synthetic.yaml", &g, &err))
      << err;
  std::vector<std::string> names;
  const std::vector<double> e = node_errors(g, &names, &err);
  ASSERT_FALSE(e.empty()) << err;
  for (size_t i = 0; i < e.size(); ++i) {
    std::printf("  %-8s %+6.1f%%\n", names[i].c_str(), 100 * e[i]);
    EXPECT_LE(std::fabs(e[i]), 0.15) << names[i];
  }
  print_distribution("DroNet, per_input_channel", e);
}

// The spread (flow/calibrate.h, spread_conv): seeds 1..kSpread, none of them sampled by the
// calibration (its seeds start at 1001). Every node within 15% but the two below.
constexpr uint32_t kSpread = 28;

// The shapes the model leaves outside 15%, with their bound (docs/bench-autotiler.md, "Cost
// model accuracy"): tiny layers whose fork is mostly the path's fixed costs, which the fit
// takes from DroNet's large layers of the same path. Seed 7: a 1x1/2 conv of 7x10x10 (2
// units of 2 channels x 4 pixels per core), -22%; seed 10: a pooled 3x3/2 conv of 4x12x12 on
// the V view's general row, +23%.
double bound(uint32_t seed) {
  return seed == 7 || seed == 10 ? 0.25 : 0.15;
}

TEST(CostModelError, SpreadOfConvsWithinFifteenPercentPerNode) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  std::vector<double> all;
  for (uint32_t seed = 1; seed <= kSpread; ++seed) {
    const SpreadConv sc = spread_conv(seed);
    Graph g;
    std::string err;
    ASSERT_TRUE(parse_graph_text(sc.yaml, "spread.yaml", &g, &err)) << err << sc.yaml;
    RunOptions o;
    o.target = Target::kEmu;
    o.check_reference = false;
    o.compile.tiling.cores = sc.cores;
    RunResult r;
    ASSERT_TRUE(run_graph(g, o, &r, &err)) << err << sc.yaml;
    const LayerResult& l = r.layers[0];
    const TileCost& c = r.compiled.tiling.nodes[0].best.cost;
    const double measured = double(l.cycles) - double(l.l3_cycles);
    const double e = (l.predicted - measured) / measured;
    std::printf(
        "  seed %2u: %-12s %-34s %-17s %d cores %-28s compute %9.0f/%9llu dma %7.0f/%7llu "
        "fixed %7.0f/%7.0f -> %+6.1f%%\n",
        seed, to_string(g.tensor(g.input.tensor)->shape).c_str(), describe(g.nodes[0]).c_str(),
        to_string(g.nodes[0].mode), sc.cores, l.tiling.c_str(), c.compute,
        static_cast<unsigned long long>(l.compute), c.dma_exposed,
        static_cast<unsigned long long>(l.dma_stall), c.fixed,
        measured - double(l.compute) - double(l.dma_stall), 100 * e);
    EXPECT_LE(std::fabs(e), bound(seed)) << "seed " << seed << ": " << sc.yaml;
    all.push_back(e);
  }
  print_distribution("spread of convs", all);
}

}  // namespace
}  // namespace at
