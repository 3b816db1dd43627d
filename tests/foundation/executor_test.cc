// The graph executor on small graphs written in the test, with weights from files and
// synthetic ones; hand-checked values in both modes, and agreement with the ops.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "front/parse.h"
#include "ref/executor.h"
#include "ref/float_ref.h"
#include "ref/input.h"
#include "ref/ops.h"
#include "ref/weights.h"

namespace at {
namespace {

namespace fs = std::filesystem;
using V = std::vector<int16_t>;

Graph parse(const std::string& text) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_text(text, "test.yaml", &g, &err)) << err;
  return g;
}

void write_int16(const fs::path& p, const V& v) {
  std::ofstream f(p, std::ios::binary);
  for (int16_t x : v) {
    const char b[2] = {char(uint16_t(x) & 0xff), char(uint16_t(x) >> 8)};
    f.write(b, 2);
  }
}

class Executor : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("at_executor_test_" + std::to_string(getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ref::RefResult run(const Graph& g, const V& in) {
    ref::WeightSet w;
    ref::RefResult r;
    std::string err;
    EXPECT_TRUE(ref::load_weights(g, dir_.string(), &w, &err)) << err;
    EXPECT_TRUE(ref::run_reference(g, w, in, &r, &err)) << err;
    return r;
  }
  fs::path dir_;
};

// One 1x1 conv, 2 input channels, shift 1 (weights frac 1, input and output frac 0).
const char* kConv1x1 = R"(name: t
input: {name: x, shape: [2, 1, 1], frac: 0}
nodes:
  - name: c
    inputs: [x]
    output: {name: y, frac: 0}
    prologue: [set_bias]
    body: [conv: {k: 1, out: 1}]
    weights: {file: w.bin, frac: 1}
    bias: {file: b.bin, frac: 0}
)";

TEST_F(Executor, ConvBothModesHandChecked) {
  write_int16(dir_ / "w.bin", {1, 1});
  write_int16(dir_ / "b.bin", {0});
  const Graph g = parse(kConv1x1);
  EXPECT_EQ(g.nodes[0].shift, 1);
  // per_input_channel: (0+1+1)>>1 = 1, ((1<<1)+1+1)>>1 = 2; int32: (2+1)>>1 = 1.
  EXPECT_EQ(run(g, {1, 1}).outputs[0], V{2});
  EXPECT_EQ(run(with_mode(g, Mode::kInt32), {1, 1}).outputs[0], V{1});
  const ref::RefResult r = run(g, {-3, -4});  // (0-3+1)>>1 = -1; (-2-4+1)>>1 = -3
  EXPECT_EQ(r.outputs[0], V{-3});
  EXPECT_EQ(r.checksums[0], 65533u);
}

TEST_F(Executor, ResidualAddReluPoolLinear) {
  // x (1x2x2) -> relu -> r; add(x, r) + relu -> s = 2*max(x,0); pool 2x2 -> m; linear.
  write_int16(dir_ / "fc_w.bin", {3});
  write_int16(dir_ / "fc_b.bin", {1});
  const Graph g = parse(R"(name: t
input: {name: x, shape: [1, 2, 2], frac: 4}
nodes:
  - {name: r, inputs: [x], output: r, body: [relu]}
  - {name: s, inputs: [x, r], output: s, body: [add], epilogue: [relu]}
  - {name: m, inputs: [s], output: m, body: [max_pool: {k: 2}]}
  - name: fc
    inputs: [m]
    output: {name: out, frac: 4}
    body: [linear: {out: 1}]
    weights: {file: fc_w.bin, frac: 2}
    bias: {file: fc_b.bin, frac: 4}
)");
  // fc: shift 2 + 4 - 4 = 2; acc = (1<<2) + 3*m; out = (acc + 2) >> 2.
  const ref::RefResult r = run(g, {-5, 7, 20000, -1});
  EXPECT_EQ(r.outputs[0], V({0, 7, 20000, 0}));
  EXPECT_EQ(r.outputs[1], V({0, 14, 32767, 0}));  // the add saturates
  EXPECT_EQ(r.outputs[2], V{32767});
  EXPECT_EQ(r.outputs[3], V{int16_t(((1 << 2) + 3 * 32767 + 2) >> 2)});
  EXPECT_EQ(r.checksums[1], 14u + 32767u);
  EXPECT_EQ(g.outputs, std::vector<std::string>{"out"});
}

TEST_F(Executor, ReluAndPoolCommuteInAConvEpilogue) {
  const std::string base = R"(name: t
input: {name: x, shape: [2, 6, 6], frac: 8}
nodes:
  - name: c
    inputs: [x]
    output: {name: y, frac: 8}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 3}]
    weights: {synthetic: {seed: 5}, frac: 10}
    bias: {synthetic: {seed: 6}, frac: 8}
)";
  const Graph a = parse(base + "    epilogue: [relu, max_pool: {k: 2}]\n");
  const Graph b = parse(base + "    epilogue: [max_pool: {k: 2}, relu]\n");
  const V in = ref::synthetic_input(a, 3);
  const V ya = run(a, in).outputs[0];
  EXPECT_EQ(ya, run(b, in).outputs[0]);
  EXPECT_EQ(ya.size(), 3u * 3 * 3);
  // And equals the ops composed by hand.
  ref::WeightSet w;
  std::string err;
  ASSERT_TRUE(ref::load_weights(a, "", &w, &err)) << err;
  ref::ConvParams p;
  p.k = 3;
  p.pad = 1;
  p.shift = a.nodes[0].shift;
  Shape s;
  const V c =
      ref::conv(in, Shape{2, 6, 6}, w.nodes[0].weights.data(), w.nodes[0].bias.data(), 3, p, &s);
  EXPECT_EQ(ya, ref::max_pool(ref::relu(c), s, 2, 2, &s));
}

TEST_F(Executor, FloatReferenceIsWithinHalfAnLsbPerLayerInInt32Mode) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(std::string(AT_GRAPHS_DIR) + "/examples/lenet_like.yaml", &g, &err))
      << err;
  ref::WeightSet w;
  ASSERT_TRUE(ref::load_weights(g, "", &w, &err)) << err;
  const V in = ref::synthetic_input(g, 1);
  ref::RefResult r;
  ASSERT_TRUE(ref::run_reference(g, w, in, &r, &err)) << err;
  std::vector<std::vector<float>> fl;
  ASSERT_TRUE(ref::run_float_layerwise(g, w, in, r, &fl, &err)) << err;
  for (const ref::LayerError& e : ref::quantisation_error(g, r, fl)) {
    EXPECT_LE(e.max_abs_lsb, 0.5 + 1e-3);  // one final rounding, no saturation here
    EXPECT_LE(e.rms_lsb, e.max_abs_lsb + 1e-9);
  }
}

TEST_F(Executor, RejectsAnInputOfTheWrongSize) {
  write_int16(dir_ / "w.bin", {1, 1});
  write_int16(dir_ / "b.bin", {0});
  const Graph g = parse(kConv1x1);
  ref::WeightSet w;
  ref::RefResult r;
  std::string err;
  ASSERT_TRUE(ref::load_weights(g, dir_.string(), &w, &err)) << err;
  EXPECT_FALSE(ref::run_reference(g, w, {1, 2, 3}, &r, &err));
  EXPECT_EQ(err, "test.yaml: error: the input has 3 values, the graph's input 2x1x1 needs 2\n");
}

}  // namespace
}  // namespace at
