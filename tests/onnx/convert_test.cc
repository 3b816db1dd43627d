// The conversion of each supported ONNX op to layers: shapes, folds, and each op's bad
// attributes with their located errors.
#include "front/onnx/convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "model_builder.h"
#include "user_models.h"

namespace at::onnx_in {
namespace {

using onnx_test::ModelBuilder;

// Converts b; "" and *ls on success, else the diagnostics.
std::string convert_model(const ModelBuilder& b, Layers* ls) {
  const std::string bytes = b.bytes();
  Net net;
  std::string err;
  if (!read_model_bytes(bytes.data(), bytes.size(), "m.onnx", &net, &err)) return err;
  OnnxDiag d("m.onnx");
  convert(net, ls, &d);
  return d.str();
}
std::string error_of(const ModelBuilder& b) {
  Layers ls;
  return convert_model(b, &ls);
}

std::string summary(const Layers& ls) {
  std::string s;
  for (const Layer& l : ls.layers) {
    s += std::string(to_string(l.kind)) + "(";
    for (size_t k = 0; k < l.inputs.size(); ++k) s += (k ? "," : "") + l.inputs[k];
    s += ")->" + l.output + " " + dims_str(*ls.dims(l.output)) + "\n";
  }
  return s;
}

TEST(OnnxConvert, DronetV2Layers) {
  const std::string path =
      std::string(AT_SHARED_DIR) + "/pulp-dronet-v2/models/model_original_himax.onnx";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  Net net;
  std::string err;
  ASSERT_TRUE(read_model(path, &net, &err)) << err;
  OnnxDiag d(path);
  Layers ls;
  ASSERT_TRUE(convert(net, &ls, &d)) << d.str();
  // BatchNormalization folded into the convs, Constant + Gather to channel slices.
  EXPECT_EQ(ls.layers.size(), 29u);
  EXPECT_EQ(summary(ls).substr(0, 76),
            "conv(input.1)->53 [1,32,100,100]\nmax_pool(53)->54 [1,32,50,50]\nconv(54)->56 ");
  EXPECT_EQ(ls.outputs, (std::vector<std::string>{"86", "89"}));
}

// A conv model: x [1,2,6,6], w [4,2,3,3]; attrs added by f.
template <typename F>
ModelBuilder conv_model(F f, int opset = 13) {
  ModelBuilder b(opset);
  b.input("x", {1, 2, 6, 6});
  b.random_init("w", {4, 2, 3, 3});
  b.random_init("b", {4});
  f(b.node("Conv", {"x", "w", "b"}, {"y"}, "c"));
  b.output("y");
  return b;
}

TEST(OnnxConvert, ConvShapesAndAutoPad) {
  Layers ls;
  ASSERT_EQ(convert_model(conv_model([](onnx_test::NodeBuilder n) {
                            n.ints("pads", {1, 0, 2, 1}).ints("strides", {2, 1});
                          }),
                          &ls),
            "");
  ASSERT_EQ(ls.layers.size(), 1u);
  const Layer& l = ls.layers[0];
  EXPECT_EQ(l.kind, LayerKind::kConv);
  EXPECT_EQ(dims_str(*ls.dims("y")), "[1,4,4,5]");  // (6+3-3)/2+1, (6+1-3)/1+1
  EXPECT_EQ(l.pad_top + 10 * l.pad_left + 100 * l.pad_bottom + 1000 * l.pad_right, 1201);
  ASSERT_EQ(convert_model(conv_model([](onnx_test::NodeBuilder n) {
                            n.s("auto_pad", "SAME_UPPER").ints("strides", {2, 2});
                          }),
                          &ls),
            "");
  EXPECT_EQ(dims_str(*ls.dims("y")), "[1,4,3,3]");
  // total padding (3-1)*2+3-6 = 1: SAME_UPPER puts it at the end, SAME_LOWER at the start.
  EXPECT_EQ(ls.layers[0].pad_top, 0);
  EXPECT_EQ(ls.layers[0].pad_bottom, 1);
  ASSERT_EQ(convert_model(conv_model([](onnx_test::NodeBuilder n) {
                            n.s("auto_pad", "SAME_LOWER").ints("strides", {2, 2});
                          }),
                          &ls),
            "");
  EXPECT_EQ(ls.layers[0].pad_top, 1);
  EXPECT_EQ(ls.layers[0].pad_bottom, 0);
  ASSERT_EQ(
      convert_model(conv_model([](onnx_test::NodeBuilder n) { n.s("auto_pad", "VALID"); }), &ls),
      "");
  EXPECT_EQ(dims_str(*ls.dims("y")), "[1,4,4,4]");
}

TEST(OnnxConvert, ConvBadAttributes) {
  const std::string at = "m.onnx: node 'c' (Conv, opset 13): error: ";
  auto err = [](auto f) { return error_of(conv_model(f)); };
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) {
              n.ints("dilations", {2, 2});
            }),
            at + "dilations [2,2] are not supported (only 1)\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) { n.i("group", 3); }),
            at + "group 3 must divide the input channels (2) and the output channels (4)\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) {
              n.ints("kernel_shape", {5, 5});
            }),
            at + "kernel_shape [5,5] differs from the weights' [3,3]\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) {
              n.ints("pads", {1, 1});
            }),
            at + "pads [1,1] must have 4 values\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) {
              n.ints("strides", {0, 1});
            }),
            at + "strides [0,1] must be >= 1\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) { n.s("auto_pad", "SAME"); }),
            at + "auto_pad 'SAME' is not one of NOTSET, SAME_UPPER, SAME_LOWER, VALID\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) { n.f("group", 1.f); }),
            at + "attribute 'group' must be INT, not FLOAT\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) { n.i("frobnicate", 1); }),
            at + "attribute 'frobnicate' is not supported\n");
  EXPECT_EQ(err([](onnx_test::NodeBuilder n) {
              n.ints("pads", {3, 3, 3, 3});
            }),
            at + "pads [3,3,3,3] must be smaller than the kernel [3,3]\n");
  // The weights as a computed tensor.
  ModelBuilder b(13);
  b.input("x", {1, 2, 6, 6});
  b.random_init("w0", {4, 2, 3, 3});
  b.node("Relu", {"w0"}, {"w"});
  b.node("Conv", {"x", "w"}, {"y"}, "c");
  b.output("y");
  EXPECT_EQ(error_of(b),
            "m.onnx: node #0 (Relu, opset 13): error: input 'w0' is a constant; the op "
            "is supported on computed tensors only\n");
  ModelBuilder rank3(13);
  rank3.input("x", {2, 6, 6});
  rank3.random_init("w", {4, 2, 3, 3});
  rank3.node("Conv", {"x", "w"}, {"y"}, "c");
  rank3.output("y");
  EXPECT_EQ(error_of(rank3),
            at + "input 'x' has shape [2,6,6]; Conv needs [1,C,H,W] (2-D, batch 1)\n");
}

TEST(OnnxConvert, DepthwiseAndGroups) {
  ModelBuilder b(13);
  b.input("x", {1, 4, 5, 5});
  b.random_init("w", {4, 1, 3, 1});
  b.node("Conv", {"x", "w"}, {"y"}, "dw").i("group", 4);
  b.output("y");
  Layers ls;
  ASSERT_EQ(convert_model(b, &ls), "");
  EXPECT_EQ(ls.layers[0].group, 4);
  EXPECT_EQ(dims_str(*ls.dims("y")), "[1,4,3,5]");
  ModelBuilder g2(13);
  g2.input("x", {1, 4, 5, 5});
  g2.random_init("w", {4, 2, 3, 3});
  g2.node("Conv", {"x", "w"}, {"y"}, "g").i("group", 2);
  g2.output("y");
  Layers gs;
  ASSERT_EQ(convert_model(g2, &gs), "");
  EXPECT_EQ(gs.layers[0].group, 2);
  EXPECT_EQ(dims_str(*gs.dims("y")), "[1,4,3,3]");
}

TEST(OnnxConvert, BatchNormFoldsIntoConvOrBecomesDepthwise) {
  for (bool shared : {false, true}) {
    ModelBuilder b(9);
    b.input("x", {1, 2, 4, 4});
    b.init("w", {2, 2, 1, 1}, {1, 0, 0, 1});
    b.init("s", {2}, {2, 3});
    b.init("bb", {2}, {0.5f, -1});
    b.init("m", {2}, {1, 2});
    b.init("v", {2}, {4, 9});
    b.node("Conv", {"x", "w"}, {"c"}, "conv");
    b.node("BatchNormalization", {"c", "s", "bb", "m", "v"}, {"y"}, "bn").f("epsilon", 0.f);
    b.output("y");
    if (shared) b.output("c");
    Layers ls;
    ASSERT_EQ(convert_model(b, &ls), "");
    ASSERT_EQ(ls.layers.size(), shared ? 2u : 1u);
    const Layer& l = ls.layers[shared ? 1 : 0];
    EXPECT_EQ(l.kind, LayerKind::kConv);
    EXPECT_EQ(l.output, "y");
    // scale s / sqrt(v) = 1, 1; shift bb - m * scale = -0.5, -3.
    if (!shared) {
      EXPECT_EQ(l.weights, (std::vector<float>{1, 0, 0, 1}));
    } else {
      EXPECT_EQ(l.group, 2);
      EXPECT_EQ(l.weights, (std::vector<float>{1, 1}));
    }
    EXPECT_EQ(l.bias, (std::vector<float>{-0.5f, -3}));
  }
}

TEST(OnnxConvert, BatchNormBadInputs) {
  ModelBuilder b(15);
  b.input("x", {1, 2, 4, 4});
  b.init("s", {3}, {1, 1, 1});
  b.init("bb", {2}, {0, 0});
  b.init("m", {2}, {0, 0});
  b.init("v", {2}, {1, 1});
  b.node("BatchNormalization", {"x", "s", "bb", "m", "v"}, {"y"}, "bn");
  b.output("y");
  EXPECT_EQ(error_of(b),
            "m.onnx: node 'bn' (BatchNormalization, opset 15): error: scale, B, mean "
            "and var must be FLOAT with 2 values (one per channel), got [3]\n");
  ModelBuilder t(15);
  t.input("x", {1, 2, 4, 4});
  for (const char* n : {"s", "bb", "m", "v"}) t.init(n, {2}, {1, 1});
  t.node("BatchNormalization", {"x", "s", "bb", "m", "v"}, {"y"}, "bn").i("training_mode", 1);
  t.output("y");
  EXPECT_EQ(error_of(t),
            "m.onnx: node 'bn' (BatchNormalization, opset 15): error: training_mode 1 "
            "is not supported (inference only)\n");
  ModelBuilder missing(15);
  missing.input("x", {1, 2, 4, 4});
  missing.node("BatchNormalization", {"x", "s"}, {"y"}, "bn");
  missing.output("y");
  EXPECT_EQ(error_of(missing),
            "m.onnx: node 'bn' (BatchNormalization, opset 15): error: input 's' is "
            "not defined: no initializer, graph input or node output has this name\n");
}

TEST(OnnxConvert, PadFoldsIntoConvAndAveragePool) {
  ModelBuilder b(13);
  b.input("x", {1, 1, 4, 4});
  b.init_i64("p", {8}, {0, 0, 1, 2, 0, 0, 1, 0});
  b.random_init("w", {1, 1, 3, 3});
  b.node("Pad", {"x", "p"}, {"px"}, "pad");
  b.node("Conv", {"px", "w"}, {"y"}, "c");
  b.node("AveragePool", {"px"}, {"z"}, "ap").ints("kernel_shape", {3, 3});
  b.output("y").output("z");
  Layers ls;
  ASSERT_EQ(convert_model(b, &ls), "");
  ASSERT_EQ(ls.layers.size(), 2u);
  for (const Layer& l : ls.layers) {
    EXPECT_EQ(l.inputs[0], "x");
    EXPECT_EQ(l.pad_top * 1000 + l.pad_left * 100 + l.pad_bottom * 10 + l.pad_right, 1210);
  }
  EXPECT_TRUE(ls.layers[1].count_include_pad);
  EXPECT_EQ(dims_str(*ls.dims("y")), "[1,1,4,4]");
  // Into a max pool only after a Relu; into nothing else.
  ModelBuilder mp(11);
  mp.input("x", {1, 1, 4, 4});
  mp.init_i64("p", {8}, {0, 0, 1, 1, 0, 0, 1, 1});
  mp.node("Pad", {"x", "p"}, {"px"}, "pad");
  mp.node("MaxPool", {"px"}, {"y"}, "mp").ints("kernel_shape", {2, 2});
  mp.output("y");
  EXPECT_EQ(error_of(mp),
            "m.onnx: node 'pad' (Pad, opset 11): error: a zero Pad folds into the Conv "
            "or AveragePool that reads it (or a MaxPool after Relu); node 'mp' "
            "(MaxPool, opset 11) reads it\n");
  ModelBuilder refl(11);
  refl.input("x", {1, 1, 4, 4});
  refl.init_i64("p", {8}, {0, 0, 1, 1, 0, 0, 1, 1});
  refl.node("Pad", {"x", "p"}, {"y"}, "pad").s("mode", "reflect");
  refl.output("y");
  EXPECT_EQ(error_of(refl),
            "m.onnx: node 'pad' (Pad, opset 11): error: mode 'reflect' is not "
            "supported (only 'constant')\n");
  ModelBuilder chan(2 + 9);
  chan.input("x", {1, 1, 4, 4});
  chan.init_i64("p", {8}, {0, 1, 0, 0, 0, 0, 0, 0});
  chan.node("Pad", {"x", "p"}, {"y"}, "pad");
  chan.output("y");
  EXPECT_EQ(error_of(chan),
            "m.onnx: node 'pad' (Pad, opset 11): error: pads [0,1,0,0,0,0,0,0]: only "
            "H and W may be padded\n");
  ModelBuilder old(9);
  old.input("x", {1, 1, 4, 4});
  old.node("Pad", {"x"}, {"y"}, "pad").ints("pads", {0, 0, 1, 1, 0, 0, 1, 1}).f("value", 1.f);
  old.output("y");
  EXPECT_EQ(error_of(old),
            "m.onnx: node 'pad' (Pad, opset 9): error: constant value 1.000000 is not "
            "supported (only 0)\n");
}

TEST(OnnxConvert, PoolAttributes) {
  auto pool = [](const char* op, auto f, int opset = 13) {
    ModelBuilder b(opset);
    b.input("x", {1, 2, 5, 5});
    f(b.node(op, {"x"}, {"y"}, "p"));
    b.output("y");
    return b;
  };
  Layers ls;
  ASSERT_EQ(
      convert_model(pool("MaxPool",
                         [](onnx_test::NodeBuilder n) {
                           n.ints("kernel_shape", {2, 2}).ints("strides", {2, 2}).i("ceil_mode", 1);
                         }),
                    &ls),
      "");
  EXPECT_EQ(dims_str(*ls.dims("y")), "[1,2,3,3]");
  ASSERT_EQ(
      convert_model(
          pool(
              "AveragePool",
              [](onnx_test::NodeBuilder n) {
                n.ints("kernel_shape", {3, 2}).ints("pads", {1, 1, 1, 1}).i("count_include_pad", 1);
              }),
          &ls),
      "");
  EXPECT_EQ(dims_str(*ls.dims("y")), "[1,2,5,6]");
  EXPECT_TRUE(ls.layers[0].count_include_pad);
  const std::string at = "m.onnx: node 'p' (MaxPool, opset 13): error: ";
  EXPECT_EQ(error_of(pool("MaxPool", [](onnx_test::NodeBuilder) {})),
            at + "attribute 'kernel_shape' is required\n");
  EXPECT_EQ(error_of(pool("MaxPool",
                          [](onnx_test::NodeBuilder n) {
                            n.ints("kernel_shape", {2, 2}).ints("dilations", {2, 2});
                          })),
            at + "dilations [2,2] are not supported (only 1)\n");
  EXPECT_EQ(error_of(pool("MaxPool",
                          [](onnx_test::NodeBuilder n) {
                            n.ints("kernel_shape", {2, 2}).i("storage_order", 1);
                          })),
            at + "storage_order 1 is not supported (only 0)\n");
  EXPECT_EQ(error_of(pool("MaxPool",
                          [](onnx_test::NodeBuilder n) {
                            n.ints("kernel_shape", {2, 2, 2});
                          })),
            at + "kernel_shape [2,2,2]: only 2-D kernels are supported\n");
  EXPECT_EQ(error_of(pool("MaxPool",
                          [](onnx_test::NodeBuilder n) {
                            n.ints("kernel_shape", {9, 9});
                          })),
            at + "the window [9,9] does not fit the padded input [1,2,5,5]\n");
  ModelBuilder idx(13);
  idx.input("x", {1, 2, 4, 4});
  idx.node("MaxPool", {"x"}, {"y", "i"}, "p").ints("kernel_shape", {2, 2});
  idx.output("y");
  EXPECT_EQ(error_of(idx), at + "output 1 ('i') is not supported; only the first 1 output is\n");
}

TEST(OnnxConvert, ClipAttributesBeforeOpset11AndInputsAfter) {
  ModelBuilder old(9);
  old.input("x", {1, 2, 2, 2});
  old.node("Clip", {"x"}, {"y"}).f("min", 0.f).f("max", 6.f);
  old.output("y");
  Layers ls;
  ASSERT_EQ(convert_model(old, &ls), "");
  EXPECT_EQ(ls.layers[0].lo, 0.f);
  EXPECT_EQ(ls.layers[0].hi, 6.f);
  ModelBuilder nw(11);
  nw.input("x", {1, 2, 2, 2});
  nw.init("lo", {}, {-1});
  nw.node("Clip", {"x", "lo"}, {"y"});
  nw.output("y");
  ASSERT_EQ(convert_model(nw, &ls), "");
  EXPECT_EQ(ls.layers[0].lo, -1.f);
  EXPECT_TRUE(std::isinf(ls.layers[0].hi));
  ModelBuilder mixed(11);
  mixed.input("x", {1, 2, 2, 2});
  mixed.node("Clip", {"x"}, {"y"}, "clip").f("min", 0.f);
  mixed.output("y");
  EXPECT_EQ(error_of(mixed),
            "m.onnx: node 'clip' (Clip, opset 11): error: attribute 'min' is not supported\n");
  ModelBuilder vec(12);
  vec.input("x", {1, 2, 2, 2});
  vec.init("lo", {2}, {0, 1});
  vec.node("Clip", {"x", "lo"}, {"y"}, "clip");
  vec.output("y");
  EXPECT_EQ(
      error_of(vec),
      "m.onnx: node 'clip' (Clip, opset 12): error: the min must be a FLOAT scalar, got [2]\n");
}

TEST(OnnxConvert, SoftmaxAxisBeforeAndFromOpset13) {
  auto sm = [](int opset, std::vector<int64_t> dims, int64_t axis) {
    ModelBuilder b(opset);
    b.input("x", dims);
    auto n = b.node("Softmax", {"x"}, {"y"}, "sm");
    if (axis != 99) n.i("axis", axis);
    b.output("y");
    return error_of(b);
  };
  EXPECT_EQ(sm(11, {1, 10}, 99), "");
  EXPECT_EQ(sm(13, {1, 10}, 99), "");
  EXPECT_EQ(sm(13, {1, 4, 3, 3}, 1), "");
  EXPECT_EQ(sm(11, {1, 4, 1, 1}, 99), "");
  // Opset 11's axis 1 flattens C, H and W together: not a per-pixel channel softmax.
  EXPECT_EQ(sm(11, {1, 4, 3, 3}, 99),
            "m.onnx: node 'sm' (Softmax, opset 11): error: axis 1 of input [1,4,3,3] is not "
            "supported: the softmax must run over the channels (axis 1)\n");
  // Opset 13's default axis -1 is W.
  EXPECT_EQ(sm(13, {1, 4, 3, 3}, 99),
            "m.onnx: node 'sm' (Softmax, opset 13): error: axis 3 of input [1,4,3,3] is not "
            "supported: the softmax must run over the channels (axis 1)\n");
  EXPECT_EQ(sm(13, {1, 4}, 2),
            "m.onnx: node 'sm' (Softmax, opset 13): error: axis 2 is outside the input's rank 2\n");
}

TEST(OnnxConvert, GemmAndMatMulToLinear) {
  ModelBuilder b(13);
  b.input("x", {1, 3});
  b.init("B", {2, 3}, {1, 2, 3, 4, 5, 6});
  b.init("C", {2}, {10, 20});
  b.node("Gemm", {"x", "B", "C"}, {"y"}, "g").i("transB", 1).f("alpha", 2.f).f("beta", 0.5f);
  b.output("y");
  Layers ls;
  ASSERT_EQ(convert_model(b, &ls), "");
  EXPECT_EQ(ls.layers[0].weights, (std::vector<float>{2, 4, 6, 8, 10, 12}));
  EXPECT_EQ(ls.layers[0].bias, (std::vector<float>{5, 10}));
  ModelBuilder m(13);
  m.input("x", {1, 3});
  m.init("B", {3, 2}, {1, 2, 3, 4, 5, 6});
  m.init("C", {2}, {10, 20});
  m.node("MatMul", {"x", "B"}, {"t"}, "mm");
  m.node("Add", {"t", "C"}, {"y"}, "add");
  m.output("y");
  ASSERT_EQ(convert_model(m, &ls), "");
  ASSERT_EQ(ls.layers.size(), 1u);  // the Add is the linear's bias
  EXPECT_EQ(ls.layers[0].kind, LayerKind::kLinear);
  EXPECT_EQ(ls.layers[0].weights, (std::vector<float>{1, 3, 5, 2, 4, 6}));
  EXPECT_EQ(ls.layers[0].bias, (std::vector<float>{10, 20}));
  EXPECT_EQ(ls.layers[0].output, "y");
  ModelBuilder batch(13);
  batch.input("x", {3, 3});
  batch.init("B", {3, 2}, {1, 2, 3, 4, 5, 6});
  batch.node("Gemm", {"x", "B"}, {"y"}, "g");
  batch.output("y");
  EXPECT_EQ(error_of(batch),
            "m.onnx: node 'g' (Gemm, opset 13): error: input A [3,3] must be one "
            "row [1,K] (batch 1, 2-D)\n");
  ModelBuilder badb(13);
  badb.input("x", {1, 3});
  badb.init("B", {2, 3}, {1, 2, 3, 4, 5, 6});
  badb.node("Gemm", {"x", "B"}, {"y"}, "g");
  badb.output("y");
  EXPECT_EQ(error_of(badb),
            "m.onnx: node 'g' (Gemm, opset 13): error: B [2,3] must be FLOAT [3,N]\n");
}

TEST(OnnxConvert, AddSameShapeOrPerChannel) {
  ModelBuilder b(13);
  b.input("x", {1, 2, 3, 3});
  b.node("Relu", {"x"}, {"r"});
  b.node("Add", {"x", "r"}, {"s"});
  b.init("k", {2, 1, 1}, {1, -1});
  b.node("Add", {"k", "s"}, {"y"});
  b.output("y");
  Layers ls;
  ASSERT_EQ(convert_model(b, &ls), "");
  ASSERT_EQ(ls.layers.size(), 3u);
  EXPECT_EQ(ls.layers[1].kind, LayerKind::kAdd);
  EXPECT_EQ(ls.layers[2].kind, LayerKind::kConv);  // depthwise 1x1 with the constant as bias
  EXPECT_EQ(ls.layers[2].bias, (std::vector<float>{1, -1}));
  ModelBuilder bad(13);
  bad.input("x", {1, 2, 3, 3});
  bad.init("k", {3}, {1, 2, 3});
  bad.node("Add", {"x", "k"}, {"y"}, "add");
  bad.output("y");
  EXPECT_EQ(error_of(bad),
            "m.onnx: node 'add' (Add, opset 13): error: the constant [3] is not per "
            "channel of [1,2,3,3] (FLOAT, one value or one per channel, broadcast "
            "along the channel axis)\n");
  ModelBuilder bc(13);
  bc.input("x", {1, 2, 3, 3});
  bc.node("GlobalAveragePool", {"x"}, {"g"});
  bc.node("Add", {"x", "g"}, {"y"}, "add");
  bc.output("y");
  EXPECT_EQ(error_of(bc),
            "m.onnx: node 'add' (Add, opset 13): error: operands [1,2,3,3] and "
            "[1,2,1,1] differ; Add needs the same shape (or a per-channel constant)\n");
}

TEST(OnnxConvert, ConcatGatherSliceSplitOnChannels) {
  ModelBuilder b(13);
  b.input("x", {1, 4, 2, 2});
  b.init_i64("i", {}, {1});
  b.node("Gather", {"x", "i"}, {"g"}).i("axis", 1);
  b.init_i64("st", {1}, {1});
  b.init_i64("en", {1}, {1000});
  b.init_i64("ax", {1}, {1});
  b.node("Slice", {"x", "st", "en", "ax"}, {"s"});
  b.init_i64("sp", {2}, {1, 3});
  b.node("Split", {"x", "sp"}, {"p", "q"}).i("axis", 1);
  b.node("Concat", {"p", "s"}, {"c"}).i("axis", 1);
  b.output("g").output("c").output("q");
  Layers ls;
  ASSERT_EQ(convert_model(b, &ls), "");
  EXPECT_EQ(summary(ls),
            "slice(x)->g [1,2,2]\nslice(x)->s [1,3,2,2]\nslice(x)->p [1,1,2,2]\n"
            "slice(x)->q [1,3,2,2]\nconcat(p,s)->c [1,4,2,2]\n");
  auto err = [](const char* op, auto f) {
    ModelBuilder m(13);
    m.input("x", {1, 4, 2, 2});
    m.init_i64("i", {2}, {0, 2});
    m.init_i64("j", {1}, {0});
    m.init_i64("st", {1}, {0});
    m.init_i64("en", {1}, {1});
    m.init_i64("ax", {1}, {2});
    f(m, op);
    m.output("y");
    return error_of(m);
  };
  EXPECT_EQ(err("Gather",
                [](ModelBuilder& m, const char* op) {
                  m.node(op, {"x", "i"}, {"y"}, "n").i("axis", 1);
                }),
            "m.onnx: node 'n' (Gather, opset 13): error: indices must be consecutive and "
            "increasing (a channel range)\n");
  EXPECT_EQ(err("Gather",
                [](ModelBuilder& m, const char* op) {
                  m.node(op, {"x", "j"}, {"y"}, "n").i("axis", 2);
                }),
            "m.onnx: node 'n' (Gather, opset 13): error: axis 2 of [1,4,2,2] is not supported: "
            "Gather selects channels (axis 1)\n");
  EXPECT_EQ(err("Slice",
                [](ModelBuilder& m, const char* op) {
                  m.node(op, {"x", "st", "en", "ax"}, {"y"}, "n");
                }),
            "m.onnx: node 'n' (Slice, opset 13): error: slicing axis 2 of [1,4,2,2] is not "
            "supported: only the channel axis (1)\n");
  EXPECT_EQ(err("Split",
                [](ModelBuilder& m, const char* op) {
                  m.node(op, {"x"}, {"y", "z", "w"}, "n").i("axis", 1);
                }),
            "m.onnx: node 'n' (Split, opset 13): error: 4 channels do not split into 3 equal "
            "parts\n");
  EXPECT_EQ(err("Concat",
                [](ModelBuilder& m, const char* op) {
                  m.node(op, {"x", "x"}, {"y"}, "n").i("axis", 2);
                }),
            "m.onnx: node 'n' (Concat, opset 13): error: axis 2 of [1,4,2,2] is not supported: "
            "Concat joins channels (axis 1)\n");
  EXPECT_EQ(err("Concat",
                [](ModelBuilder& m, const char* op) {
                  m.node(op, {"x", "x"}, {"y"}, "n");
                }),
            "m.onnx: node 'n' (Concat, opset 13): error: attribute 'axis' is required\n");
}

TEST(OnnxConvert, FlattenReshapeConstantIdentityDropout) {
  ModelBuilder b(11);
  b.input("x", {1, 2, 3, 3});
  b.node("Identity", {"x"}, {"i"});
  b.node("Dropout", {"i"}, {"d"}).f("ratio", 0.3f);
  b.node("Flatten", {"d"}, {"f"});
  onnx::TensorProto shape = onnx_test::int64_tensor("", {2}, {1, -1});
  b.node("Constant", {}, {"shape"}).t("value", shape);
  b.node("Reshape", {"d", "shape"}, {"r"});
  b.node("Relu", {"r"}, {"y"});
  b.output("f").output("y");
  Layers ls;
  ASSERT_EQ(convert_model(b, &ls), "");
  EXPECT_EQ(summary(ls), "flatten(x)->f [1,18]\nflatten(x)->r [1,18]\nrelu(r)->y [1,18]\n");
  ModelBuilder bad(13);
  bad.input("x", {1, 2, 3, 3});
  bad.init_i64("s", {3}, {1, 6, 3});
  bad.node("Reshape", {"x", "s"}, {"y"}, "r");
  bad.output("y");
  EXPECT_EQ(error_of(bad),
            "m.onnx: node 'r' (Reshape, opset 13): error: the shape [1,2,3,3] -> "
            "[1,6,3] is not supported: only to 2-D [1,N] (a flatten) or keeping C x "
            "H x W\n");
  ModelBuilder mask(11);
  mask.input("x", {1, 2, 3, 3});
  mask.node("Dropout", {"x"}, {"y", "m"}, "d");
  mask.output("y");
  EXPECT_EQ(error_of(mask),
            "m.onnx: node 'd' (Dropout, opset 11): error: output 1 ('m') is not "
            "supported; only the first 1 output is\n");
}

TEST(OnnxConvert, OutputsKeepTheirNames) {
  // An output that is the input itself, or an Identity of another output, gets a copy.
  ModelBuilder b(13);
  b.input("x", {1, 2, 2, 2});
  b.node("Identity", {"x"}, {"same"});
  b.node("Relu", {"x"}, {"r"});
  b.node("Identity", {"r"}, {"out 1"});
  b.node("Identity", {"r"}, {"out 2"});
  b.output("same").output("out 1").output("out 2");
  Layers ls;
  ASSERT_EQ(convert_model(b, &ls), "");
  EXPECT_EQ(summary(ls),
            "relu(x)->out 1 [1,2,2,2]\nslice(x)->same [1,2,2,2]\n"
            "slice(out 1)->out 2 [1,2,2,2]\n");
}

TEST(OnnxConvert, UserModels) {
  const char* const want[] = {
      // BatchNormalization folds into each conv; Clip is ReLU6.
      // Flatten of C x 1 x 1 moves nothing: the linear reads the pool's output.
      "conv,clip,conv,clip,conv,clip,conv,clip,conv,clip,global_avg_pool,linear,softmax,",
      "conv,relu,conv,relu,avg_pool,flatten,linear,softmax,",
      "conv,leaky_relu,conv,leaky_relu,add,conv,leaky_relu,concat,max_pool,conv,global_avg_pool,"
      "linear,sigmoid,"};
  size_t k = 0;
  for (const onnx_test::UserModel& m : onnx_test::user_models()) {
    Layers ls;
    ASSERT_EQ(convert_model(m.model, &ls), "") << m.name;
    std::string kinds;
    for (const Layer& l : ls.layers) kinds += std::string(to_string(l.kind)) + ",";
    EXPECT_EQ(kinds, want[k++]) << m.name;
    EXPECT_EQ(ls.outputs, std::vector<std::string>{m.output});
  }
}

}  // namespace
}  // namespace at::onnx_in
