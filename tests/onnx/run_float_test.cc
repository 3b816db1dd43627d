// Imported graphs in float: folded forms compute what the ONNX ops they replace compute.
#include "front/onnx/run_float.h"

#include <gtest/gtest.h>

#include "front/onnx/import.h"
#include "model_builder.h"

namespace at::onnx_in {
namespace {

using onnx_test::ModelBuilder;

std::vector<float> run(const ModelBuilder& b, const std::vector<float>& x, std::string* err) {
  const std::string bytes = b.bytes();
  Graph g;
  FloatParams p;
  std::vector<std::vector<float>> outs;
  if (!import_onnx_bytes(bytes.data(), bytes.size(), "m.onnx", ImportOptions{}, &g, &p, err) ||
      !run_float_graph(g, p, x, &outs, err))
    return {};
  return tensor_values(g, x, outs, g.outputs.at(0));
}

std::vector<float> ramp(int n) {
  std::vector<float> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[size_t(i)] = float(i % 7) - 2.5f;
  return x;
}

TEST(OnnxRunFloat, PadFoldedIntoConvAndAveragePool) {
  for (const char* op : {"Conv", "AveragePool"}) {
    SCOPED_TRACE(op);
    ModelBuilder padded(13), direct(13);
    for (ModelBuilder* b : {&padded, &direct}) {
      b->input("x", {1, 2, 5, 4});
      b->random_init("w", {3, 2, 3, 3});
    }
    padded.init_i64("p", {8}, {0, 0, 1, 2, 0, 0, 2, 1});
    padded.node("Pad", {"x", "p"}, {"px"});
    if (std::string(op) == "Conv") {
      padded.node("Conv", {"px", "w"}, {"y"});
      direct.node("Conv", {"x", "w"}, {"y"}).ints("pads", {1, 2, 2, 1});
    } else {
      padded.node("AveragePool", {"px"}, {"y"}).ints("kernel_shape", {3, 3});
      direct.node("AveragePool", {"x"}, {"y"})
          .ints("kernel_shape", {3, 3})
          .ints("pads", {1, 2, 2, 1})
          .i("count_include_pad", 1);
    }
    padded.output("y");
    direct.output("y");
    std::string err;
    const std::vector<float> a = run(padded, ramp(40), &err);
    ASSERT_EQ(err, "");
    const std::vector<float> b = run(direct, ramp(40), &err);
    ASSERT_EQ(err, "");
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, b);
  }
}

TEST(OnnxRunFloat, MatMulAddIsGemmAndSplitConcatIsIdentity) {
  ModelBuilder mm(13), gemm(13);
  for (ModelBuilder* b : {&mm, &gemm}) {
    b->input("x", {1, 6});
    b->random_init("B", {6, 4});
    b->random_init("C", {4});
  }
  mm.node("MatMul", {"x", "B"}, {"t"});
  mm.node("Add", {"C", "t"}, {"y"});
  gemm.node("Gemm", {"x", "B", "C"}, {"y"});
  mm.output("y");
  gemm.output("y");
  std::string err;
  const std::vector<float> a = run(mm, ramp(6), &err), b = run(gemm, ramp(6), &err);
  ASSERT_EQ(a.size(), 4u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_FLOAT_EQ(a[i], b[i]);

  ModelBuilder sc(13);
  sc.input("x", {1, 5, 2, 2});
  sc.init_i64("s", {2}, {2, 3});
  sc.node("Split", {"x", "s"}, {"a", "b"}).i("axis", 1);
  sc.node("Concat", {"a", "b"}, {"y"}).i("axis", 1);
  sc.output("y");
  EXPECT_EQ(run(sc, ramp(20), &err), ramp(20));
}

TEST(OnnxRunFloat, PerChannelSubMulDiv) {
  // (x - mean) / std * gain, per channel: a depthwise 1x1 conv (nothing to fold into).
  ModelBuilder b(13);
  b.input("x", {1, 2, 1, 2});
  b.init("mean", {2, 1, 1}, {1, -1});
  b.init("std", {1, 2, 1, 1}, {2, 4});
  b.init("gain", {}, {3});
  b.node("Sub", {"x", "mean"}, {"a"});
  b.node("Div", {"a", "std"}, {"n"});
  b.node("Mul", {"gain", "n"}, {"y"});
  b.output("y");
  std::string err;
  const std::vector<float> y = run(b, {3, 5, 3, 7}, &err);
  ASSERT_EQ(err, "");
  EXPECT_EQ(y, (std::vector<float>{3, 6, 3, 6}));
  ModelBuilder rev(13);
  rev.input("x", {1, 2, 1, 2});
  rev.init("k", {}, {1});
  rev.node("Sub", {"k", "x"}, {"y"}, "s");
  rev.output("y");
  EXPECT_TRUE(run(rev, {1, 2, 3, 4}, &err).empty());
  EXPECT_EQ(err,
            "m.onnx: node 's' (Sub, opset 13): error: Sub of a constant by a computed tensor "
            "is not supported (only tensor - constant)\n");
  ModelBuilder two(13);
  two.input("x", {1, 2, 1, 2});
  two.node("Relu", {"x"}, {"r"});
  two.node("Mul", {"x", "r"}, {"y"}, "m");
  two.output("y");
  EXPECT_TRUE(run(two, {1, 2, 3, 4}, &err).empty());
  EXPECT_EQ(err,
            "m.onnx: node 'm' (Mul, opset 13): error: Mul of two computed tensors is not "
            "supported (one operand must be a per-channel constant)\n");
}

TEST(OnnxRunFloat, InputOfTheWrongSize) {
  ModelBuilder b(13);
  b.input("x", {1, 2, 2, 2});
  b.node("Relu", {"x"}, {"y"});
  b.output("y");
  std::string err;
  EXPECT_TRUE(run(b, ramp(7), &err).empty());
  EXPECT_EQ(err, "m.onnx: error: the input or the parameters do not match the graph\n");
}

}  // namespace
}  // namespace at::onnx_in
