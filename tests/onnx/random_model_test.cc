// Property test: random ONNX models over the supported ops (random kernels, strides, pads,
// groups, pools, activations, folds, residual adds, concats, a softmax head) import; the
// graph file the IR's writer makes of them parses back to a graph whose float run equals the
// imported one bit for bit; and the same model with nothing folded gives the same outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "front/onnx/import.h"
#include "front/onnx/run_float.h"
#include "front/parse.h"
#include "front/write_graph.h"
#include "model_builder.h"

namespace at::onnx_test {
namespace {

using namespace at::onnx_in;

struct Gen {
  std::mt19937 rng;
  ModelBuilder b{13, "random"};
  std::string x = "x";
  int64_t c = 0, h = 0, w = 0;
  int id = 0;
  std::vector<std::string> bn_inputs;  // for the unfolded variant

  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  std::string fresh(const std::string& p) { return p + std::to_string(id++); }

  // folded: the padding of a Pad before it, which adds to its own and must stay below the
  // kernel (the IR's padding is at most k - 1).
  void conv(int folded = 0) {
    const int kh = pick(1 + folded, 3), kw = pick(1 + folded, 3), sh = pick(1, 2), sw = pick(1, 2);
    const bool dw = pick(0, 2) == 0 && c > 1;
    // Grouped (neither dense nor depthwise): 2 groups of c / 2 input channels.
    const int64_t groups = dw ? c : (c % 2 == 0 && c > 2 && pick(0, 2) == 0 ? 2 : 1);
    const int64_t out = dw ? c : groups * pick(1, 3);
    std::vector<int64_t> pads = {pick(0, kh - 1 - folded), pick(0, kw - 1 - folded),
                                 pick(0, kh - 1 - folded), pick(0, kw - 1 - folded)};
    if (h + pads[0] + pads[2] < kh || w + pads[1] + pads[3] < kw) return;
    const std::string wt = b.random_init(fresh("w"), {out, c / groups, kh, kw});
    std::vector<std::string> in = {x, wt};
    if (pick(0, 1)) in.push_back(b.random_init(fresh("b"), {out}, 0.2f));
    const std::string y = fresh("conv");
    b.node("Conv", in, {y}).ints("pads", pads).ints("strides", {sh, sw}).i("group", groups);
    h = (h + pads[0] + pads[2] - kh) / sh + 1;
    w = (w + pads[1] + pads[3] - kw) / sw + 1;
    c = out;
    x = y;
    if (pick(0, 1)) batch_norm();
  }
  void batch_norm() {
    std::vector<float> var(static_cast<size_t>(c));
    for (float& v : var) v = 0.3f + 0.1f * float(pick(0, 9));
    const std::string s = b.random_init(fresh("s"), {c}), bb = b.random_init(fresh("bb"), {c}),
                      m = b.random_init(fresh("m"), {c}), v = b.init(fresh("v"), {c}, var);
    const std::string y = fresh("bn");
    b.node("BatchNormalization", {x, s, bb, m, v}, {y});
    bn_inputs.push_back(x);
    x = y;
  }
  void pool() {
    const bool avg = pick(0, 1);
    const int k = pick(1, 3), s = pick(1, 2), p = pick(0, k - 1);
    if (h + 2 * p < k || w + 2 * p < k) return;
    const bool ceil = pick(0, 1);
    const std::string y = fresh(avg ? "avg" : "max");
    NodeBuilder n = b.node(avg ? "AveragePool" : "MaxPool", {x}, {y});
    n.ints("kernel_shape", {k, k}).ints("strides", {s, s}).ints("pads", {p, p, p, p});
    n.i("ceil_mode", ceil);
    if (avg) n.i("count_include_pad", pick(0, 1));
    auto dim = [&](int64_t d) {
      const int64_t span = d + 2 * p - k;
      int64_t o = ceil ? (span + s - 1) / s + 1 : span / s + 1;
      if (ceil && (o - 1) * s >= d + p) --o;
      return o;
    };
    h = dim(h);
    w = dim(w);
    x = y;
  }
  void activation() {
    const int a = pick(0, 3);
    const std::string y = fresh("act");
    if (a == 0) b.node("Relu", {x}, {y});
    if (a == 1) b.node("Clip", {x, "zero", "six"}, {y});
    if (a == 2) b.node("LeakyRelu", {x}, {y}).f("alpha", 0.1f * float(pick(1, 5)));
    if (a == 3) b.node("Sigmoid", {x}, {y});
    x = y;
  }
  void residual() {
    const std::string in = x;
    const std::string wt = b.random_init(fresh("w"), {c, c, 3, 3});
    const std::string t = fresh("res");
    b.node("Conv", {x, wt}, {t}).ints("pads", {1, 1, 1, 1});
    const std::string y = fresh("add");
    b.node("Add", {t, in}, {y});
    x = y;
  }
  void concat() {
    const std::string a = fresh("ca"), bb = fresh("cb"), y = fresh("cat");
    b.node("Relu", {x}, {a});
    b.node("Sigmoid", {x}, {bb});
    b.node("Concat", {a, bb}, {y}).i("axis", 1);
    c *= 2;
    x = y;
  }
  void padded_conv() {
    if (h < 2 || w < 2) return;
    const std::string p = fresh("pads"), y = fresh("padded");
    b.init_i64(p, {8}, {0, 0, 1, 0, 0, 0, 0, 1});
    b.node("Pad", {x, p}, {y});
    h += 1;
    w += 1;
    x = y;
    conv(1);  // fits: the padded map is at least 3 x 3
  }

  void build(uint32_t seed) {
    rng.seed(seed);
    c = pick(1, 4);
    h = pick(3, 9);
    w = pick(3, 9);
    b.input("x", {1, c, h, w});
    b.init("zero", {}, {0.f});
    b.init("six", {}, {6.f});
    const int steps = pick(2, 6);
    for (int s = 0; s < steps && c <= 24; ++s) {
      switch (pick(0, 5)) {
        case 0:
          conv();
          break;
        case 1:
          pool();
          break;
        case 2:
          activation();
          break;
        case 3:
          residual();
          break;
        case 4:
          concat();
          break;
        default:
          padded_conv();
          break;
      }
    }
    b.node("GlobalAveragePool", {x}, {"gap"});
    b.node("Flatten", {"gap"}, {"flat"});
    const int n = pick(2, 5);
    b.random_init("fc", {n, c});
    b.node("Gemm", {"flat", "fc"}, {"logits"}).i("transB", 1);
    b.node("Softmax", {"logits"}, {"probs"}).i("axis", 1);
    b.output("probs");
  }
};

std::vector<float> input(const Graph& g) {
  std::vector<float> x(size_t(g.tensor(g.input.tensor)->shape.elems()));
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(float(i) * 0.7f);
  return x;
}

TEST(OnnxRandomModels, ImportRoundTripAndFoldsAgree) {
  for (uint32_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Gen gen;
    gen.build(seed);
    const std::string bytes = gen.b.bytes();
    Graph g;
    FloatParams p;
    std::string err;
    ASSERT_TRUE(
        import_onnx_bytes(bytes.data(), bytes.size(), "random.onnx", ImportOptions{}, &g, &p, &err))
        << err;
    const std::vector<float> x = input(g);
    std::vector<std::vector<float>> outs;
    ASSERT_TRUE(run_float_graph(g, p, x, &outs, &err)) << err;
    const std::vector<float> y = tensor_values(g, x, outs, "probs");
    ASSERT_FALSE(y.empty());
    double sum = 0;
    for (float v : y) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-5);

    // The graph file reads back to the same graph: same nodes, same float run.
    const std::string text = write_graph(g);
    Graph back;
    ASSERT_TRUE(parse_graph_text(text, "random.yaml", &back, &err)) << err << "\n" << text;
    ASSERT_EQ(back.nodes.size(), g.nodes.size());
    std::vector<std::vector<float>> outs2;
    ASSERT_TRUE(run_float_graph(back, p, x, &outs2, &err)) << err;
    EXPECT_EQ(tensor_values(back, x, outs2, "probs"), y);

    // Nothing folded: every BatchNormalization input is also an output.
    if (gen.bn_inputs.empty()) continue;
    ModelBuilder unfolded = gen.b;
    for (const std::string& t : gen.bn_inputs) unfolded.output(t);
    const std::string ub = unfolded.bytes();
    Graph ug;
    FloatParams up;
    ASSERT_TRUE(
        import_onnx_bytes(ub.data(), ub.size(), "random.onnx", ImportOptions{}, &ug, &up, &err))
        << err;
    std::vector<std::vector<float>> uouts;
    ASSERT_TRUE(run_float_graph(ug, up, x, &uouts, &err)) << err;
    const std::vector<float> z = tensor_values(ug, x, uouts, "probs");
    ASSERT_EQ(z.size(), y.size());
    for (size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(z[i], y[i], 1e-5);
  }
}

}  // namespace
}  // namespace at::onnx_test
