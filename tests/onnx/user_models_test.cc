// The three user networks (user_models.h) import and run through the float reference. The
// folds are checked by running each model a second time with every BatchNormalization's
// input also a graph output, so nothing folds (a BatchNormalization becomes a depthwise
// 1x1 conv, a Pad stays with its conv): both runs must agree.
#include "user_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "front/onnx/import.h"
#include "front/onnx/run_float.h"

namespace at::onnx_test {
namespace {

using namespace at::onnx_in;

// Deterministic input values in [-1, 1).
std::vector<float> input_for(const Graph& g) {
  const int64_t n = g.tensor(g.input.tensor)->shape.elems();
  std::vector<float> x(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) x[size_t(i)] = float((i * 37) % 101) / 50.5f - 1.f;
  return x;
}

std::vector<float> run(const onnx::ModelProto& m, const std::string& output, Graph* g) {
  const std::string bytes = m.SerializeAsString();
  FloatParams p;
  std::string err;
  EXPECT_TRUE(import_onnx_bytes(bytes.data(), bytes.size(), m.graph().name() + ".onnx",
                                ImportOptions{}, g, &p, &err))
      << err;
  if (!err.empty()) return {};
  const std::vector<float> x = input_for(*g);
  std::vector<std::vector<float>> outs;
  EXPECT_TRUE(run_float_graph(*g, p, x, &outs, &err)) << err;
  return err.empty() ? tensor_values(*g, x, outs, output) : std::vector<float>{};
}

TEST(OnnxUserModels, ImportAndRunInFloat) {
  const size_t want_outputs[] = {10, 12, 3};
  size_t k = 0;
  for (const UserModel& um : user_models()) {
    SCOPED_TRACE(um.name);
    Graph g;
    const std::vector<float> y = run(um.model.proto(), um.output, &g);
    ASSERT_EQ(y.size(), want_outputs[k++]);
    EXPECT_EQ(g.name, um.name);
    for (float v : y) EXPECT_TRUE(std::isfinite(v));
    if (um.name != "residual_concat_net") {  // a softmax head: a distribution
      EXPECT_NEAR(std::accumulate(y.begin(), y.end(), 0.0), 1.0, 1e-5);
      for (float v : y) EXPECT_GT(v, 0.f);
    } else {  // sigmoids
      for (float v : y) EXPECT_TRUE(v > 0.f && v < 1.f);
    }
    // Not constant: the network reacts to its input.
    EXPECT_GT(*std::max_element(y.begin(), y.end()) - *std::min_element(y.begin(), y.end()), 1e-4f);

    // The same model with nothing folded.
    onnx::ModelProto unfolded = um.model.proto();
    int bns = 0;
    for (const onnx::NodeProto& n : um.model.proto().graph().node()) {
      if (n.op_type() != "BatchNormalization") continue;
      onnx::ValueInfoProto* o = unfolded.mutable_graph()->add_output();
      o->set_name(n.input(0));
      o->mutable_type()->mutable_tensor_type()->set_elem_type(onnx::TensorProto::FLOAT);
      ++bns;
    }
    Graph ug;
    const std::vector<float> z = run(unfolded, um.output, &ug);
    ASSERT_EQ(z.size(), y.size());
    EXPECT_EQ(ug.nodes.size(), g.nodes.size() + size_t(bns));
    for (size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(z[i], y[i], 1e-5 + 1e-4 * std::abs(y[i]));
  }
}

}  // namespace
}  // namespace at::onnx_test
