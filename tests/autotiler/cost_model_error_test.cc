// The cost model against gap8-emu, node by node: the predicted cycles of every node kernel
// (its chosen tiling, L3 transfers excluded) against the measured ones. DroNet in the
// release's arithmetic within 15% per node; random single convs (shapes outside DroNet:
// one or many input channels, k 1/3/5, stride 1/2, with and without pooling, both modes)
// print their error distribution and stay within the looser bounds below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

// A random conv layer as a graph: the seed picks the shape.
std::string random_conv(uint32_t seed) {
  uint64_t s = seed * 0x9E3779B97F4A7C15ull + 1;
  auto next = [&](int n) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    return int(s % uint64_t(n));
  };
  static const int ks[] = {1, 3, 5}, cins[] = {2, 4, 8, 16, 32}, couts[] = {4, 8, 16, 32};
  const int k = ks[next(3)];
  const int stride = 1 + next(2);
  const int cin = next(3) == 0 ? 1 : cins[next(5)];
  const int cout = couts[next(4)];
  const bool pool = next(3) == 0;
  const int hw = 8 * (2 + next(5)) * stride * (pool ? 2 : 1);
  const bool i32 = next(2) == 0;
  char y[1024];
  std::snprintf(y, sizeof y,
                "name: conv_%u\nmode: %s\ninput: {name: x, shape: [%d, %d, %d], frac: 8}\n"
                "nodes:\n  - name: conv\n    inputs: [x]\n    output: {name: y, frac: 8}\n"
                "    prologue: [set_bias]\n"
                "    body: [conv: {k: %d, stride: %d, pad: %d, out: %d}]\n%s"
                "    weights: {synthetic: {seed: 1, range: [-64, 63]}, frac: 8}\n"
                "    bias: {synthetic: {seed: 2, range: [-64, 63]}, frac: 8}\n"
                "outputs: [y]\n",
                seed, i32 ? "int32" : "per_input_channel", cin, hw, hw, k, stride, k / 2, cout,
                pool ? "    epilogue: [max_pool: {k: 2, stride: 2}]\n" : "");
  return y;
}

TEST(CostModelError, RandomConvs) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  std::vector<double> all;
  for (uint32_t seed = 1; seed <= 32; ++seed) {
    Graph g;
    std::string err;
    const std::string y = random_conv(seed);
    ASSERT_TRUE(parse_graph_text(y, "random_conv.yaml", &g, &err)) << err << y;
    const std::vector<double> e = node_errors(g, nullptr, &err);
    const Node& n = g.nodes[0];
    if (e.empty()) {
      std::printf("  seed %2u: %s %s not run: %s\n", seed,
                  to_string(g.tensor(g.input.tensor)->shape).c_str(), describe(n).c_str(),
                  err.c_str());
      continue;
    }
    std::printf("  seed %2u: %s %s %s -> %+6.1f%%\n", seed,
                to_string(g.tensor(g.input.tensor)->shape).c_str(), describe(n).c_str(),
                to_string(n.mode), 100 * e[0]);
    all.push_back(e[0]);
  }
  print_distribution("random convs", all);
  ASSERT_GE(all.size(), 24u) << "most random convs must run";
  // Outside DroNet's shapes the model is not within 15% (measured with the checked-in table:
  // median 20%, 90th percentile 106%, max 150%, the worst one-input-channel 1x1 int32
  // convs, docs/bench-autotiler.md); the bounds keep it there and catch a miss of the 37x
  // kind (a one-channel 5x5/1 conv predicted with the 5x5/2 path's row).
  std::vector<double> a, ratio;
  for (double x : all) {
    a.push_back(std::fabs(x));
    ratio.push_back(std::max(1 + x, 1 / (1 + x)));
  }
  std::sort(a.begin(), a.end());
  EXPECT_LE(a[a.size() / 2], AT_RANDOM_CONV_MEDIAN_ERROR) << "median |error|";
  EXPECT_LE(*std::max_element(ratio.begin(), ratio.end()), AT_RANDOM_CONV_MAX_RATIO)
      << "the worst random conv: predicted / measured or its inverse";
}

}  // namespace
}  // namespace at
