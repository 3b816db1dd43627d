#include "user_models.h"

namespace at::onnx_test {
namespace {

// Conv (+ BatchNormalization) with deterministic weights; returns the output name.
std::string conv(ModelBuilder& b, const std::string& name, const std::string& x, int64_t cin,
                 int64_t cout, int64_t kh, int64_t kw, std::vector<int64_t> strides,
                 std::vector<int64_t> pads, int64_t group, bool bn) {
  const std::string w = b.random_init(name + ".weight", {cout, cin / group, kh, kw}, 0.4f);
  std::vector<std::string> in = {x, w};
  if (!bn) in.push_back(b.random_init(name + ".bias", {cout}, 0.1f));
  b.node("Conv", in, {name + ".out"}, name)
      .ints("kernel_shape", {kh, kw})
      .ints("strides", strides)
      .ints("pads", pads)
      .i("group", group);
  if (!bn) return name + ".out";
  std::vector<float> var(static_cast<size_t>(cout)), scale(static_cast<size_t>(cout));
  for (size_t k = 0; k < var.size(); ++k) {
    var[k] = 0.5f + 0.1f * float(k % 7);
    scale[k] = 0.8f + 0.05f * float(k % 5);
  }
  b.init(name + ".bn.scale", {cout}, scale);
  b.random_init(name + ".bn.bias", {cout}, 0.1f);
  b.random_init(name + ".bn.mean", {cout}, 0.1f);
  b.init(name + ".bn.var", {cout}, var);
  b.node(
       "BatchNormalization",
       {name + ".out", name + ".bn.scale", name + ".bn.bias", name + ".bn.mean", name + ".bn.var"},
       {name + ".bn"}, name + "_bn")
      .f("epsilon", 1e-5f);
  return name + ".bn";
}

std::string relu6(ModelBuilder& b, const std::string& x) {
  b.node("Clip", {x, "relu6.min", "relu6.max"}, {x + ".relu6"});
  return x + ".relu6";
}

}  // namespace

ModelBuilder mobilenet_v1_like() {
  ModelBuilder b(13, "mobilenet_v1_like");
  b.input("image", {1, 3, 32, 32});
  b.init("relu6.min", {}, {0.f});
  b.init("relu6.max", {}, {6.f});
  std::string t = relu6(b, conv(b, "conv0", "image", 3, 8, 3, 3, {2, 2}, {1, 1, 1, 1}, 1, true));
  t = relu6(b, conv(b, "dw1", t, 8, 8, 3, 3, {1, 1}, {1, 1, 1, 1}, 8, true));
  t = relu6(b, conv(b, "pw1", t, 8, 16, 1, 1, {1, 1}, {0, 0, 0, 0}, 1, true));
  t = relu6(b, conv(b, "dw2", t, 16, 16, 3, 3, {2, 2}, {1, 1, 1, 1}, 16, true));
  t = relu6(b, conv(b, "pw2", t, 16, 32, 1, 1, {1, 1}, {0, 0, 0, 0}, 1, true));
  b.node("GlobalAveragePool", {t}, {"pool"}, "pool");
  b.node("Flatten", {"pool"}, {"flat"}, "flatten");
  b.random_init("fc.weight", {10, 32}, 0.3f);
  b.random_init("fc.bias", {10}, 0.1f);
  b.node("Gemm", {"flat", "fc.weight", "fc.bias"}, {"logits"}, "fc").i("transB", 1);
  b.node("Softmax", {"logits"}, {"probs"}, "softmax").i("axis", 1);
  b.output("probs");
  return b;
}

ModelBuilder kws_cnn() {
  ModelBuilder b(11, "kws_cnn");
  b.input("mfcc", {1, 1, 49, 10});
  std::string t = conv(b, "conv1", "mfcc", 1, 16, 10, 4, {2, 1}, {4, 1, 5, 2}, 1, false);
  b.node("Relu", {t}, {"relu1"}, "relu1");
  t = conv(b, "conv2", "relu1", 16, 16, 3, 3, {1, 1}, {1, 1, 1, 1}, 1, false);
  b.node("Relu", {t}, {"relu2"}, "relu2");
  b.node("AveragePool", {"relu2"}, {"pool"}, "pool")
      .ints("kernel_shape", {2, 2})
      .ints("strides", {2, 2})
      .i("ceil_mode", 1);
  b.node("Flatten", {"pool"}, {"flat"}, "flatten");
  // 25 x 10 after conv1 (49 + 9 - 10) / 2 + 1, (10 + 3 - 4) + 1; pool: 13 x 5.
  b.random_init("fc.weight", {16 * 13 * 5, 12}, 0.05f);
  b.random_init("fc.bias", {12}, 0.1f);
  b.node("Gemm", {"flat", "fc.weight", "fc.bias"}, {"logits"}, "fc");
  b.node("Softmax", {"logits"}, {"probs"}, "softmax");
  b.output("probs");
  return b;
}

ModelBuilder residual_concat_net() {
  ModelBuilder b(12, "residual_concat_net");
  b.input("x", {1, 3, 16, 16});
  std::string stem = conv(b, "stem", "x", 3, 8, 3, 3, {1, 1}, {1, 1, 1, 1}, 1, false);
  b.node("LeakyRelu", {stem}, {"stem.act"}, "stem_act").f("alpha", 0.1f);
  std::string a = conv(b, "branch_a", "stem.act", 8, 8, 3, 3, {1, 1}, {1, 1, 1, 1}, 1, true);
  b.node("LeakyRelu", {a}, {"a.act"}, "a_act").f("alpha", 0.1f);
  b.node("Add", {"a.act", "stem.act"}, {"res"}, "residual");
  std::string c = conv(b, "branch_b", "stem.act", 8, 4, 1, 1, {1, 1}, {0, 0, 0, 0}, 1, false);
  b.node("LeakyRelu", {c}, {"b.act"}, "b_act").f("alpha", 0.2f);
  b.node("Concat", {"res", "b.act"}, {"cat"}, "concat").i("axis", 1);
  b.node("MaxPool", {"cat"}, {"mp"}, "maxpool")
      .ints("kernel_shape", {2, 2})
      .ints("strides", {2, 2});
  std::string h = conv(b, "head", "mp", 12, 6, 1, 1, {1, 1}, {0, 0, 0, 0}, 1, false);
  b.node("GlobalAveragePool", {h}, {"gap"}, "gap");
  b.init_i64("flat.shape", {2}, {1, -1});
  b.node("Reshape", {"gap", "flat.shape"}, {"flat"}, "reshape");
  b.random_init("fc.weight", {6, 3}, 0.5f);
  b.random_init("fc.bias", {3}, 0.1f);
  b.node("MatMul", {"flat", "fc.weight"}, {"mm"}, "fc");
  b.node("Add", {"mm", "fc.bias"}, {"logits"}, "fc_bias");
  b.node("Sigmoid", {"logits"}, {"y"}, "sigmoid");
  b.output("y");
  return b;
}

std::vector<UserModel> user_models() {
  return {
      {"mobilenet_v1_like", mobilenet_v1_like(), {1, 3, 32, 32}, "image", "probs"},
      {"kws_cnn", kws_cnn(), {1, 1, 49, 10}, "mfcc", "probs"},
      {"residual_concat_net", residual_concat_net(), {1, 3, 16, 16}, "x", "y"},
  };
}

}  // namespace at::onnx_test
