// PULP-DroNet v2 (../shared/pulp-dronet-v2): the float ONNX model imports, and the float
// reference reproduces the published outputs of a float ONNX runtime on every frame of
// HiMax test_2 within 1e-4 (steering and collision probability).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "front/onnx/float_input.h"
#include "front/onnx/import.h"
#include "front/onnx/run_float.h"

namespace at::onnx_in {
namespace {

const std::string kV2 = std::string(AT_SHARED_DIR) + "/pulp-dronet-v2";

TEST(OnnxDronetV2, ReproducesTheFloatRuntimeOnTest2) {
  const std::string model = kV2 + "/models/model_original_himax.onnx";
  const std::string tsv = kV2 + "/float_test_2.tsv";
  const std::string frames = std::string(AT_SHARED_DIR) + "/himax-dev";
  if (!std::filesystem::exists(model) || !std::filesystem::exists(tsv) ||
      !std::filesystem::is_directory(frames + "/test_2"))
    GTEST_SKIP() << "PULP-DroNet v2 data absent (" << kV2 << ", " << frames << ")";
  ImportOptions opt;
  std::string err;
  ASSERT_TRUE(parse_import_options("324x244", "62,44", "1/255", &opt, &err)) << err;
  Graph g;
  FloatParams p;
  ASSERT_TRUE(import_onnx_file(model, opt, &g, &p, &err)) << err;
  EXPECT_EQ(g.outputs, (std::vector<std::string>{"86", "89"}));
  std::ifstream f(tsv);
  std::string line;
  std::getline(f, line);  // header: image label steer coll
  int n = 0;
  double worst_steer = 0, worst_coll = 0;
  while (std::getline(f, line)) {
    std::istringstream row(line);
    std::string image;
    int label;
    double steer, coll;
    ASSERT_TRUE(bool(row >> image >> label >> steer >> coll)) << line;
    std::vector<float> x;
    ASSERT_TRUE(load_float_input(g, frames + "/" + image, &x, &err)) << err;
    std::vector<std::vector<float>> outs;
    ASSERT_TRUE(run_float_graph(g, p, x, &outs, &err)) << err;
    const double s = tensor_values(g, x, outs, "86").at(0);
    const double c = tensor_values(g, x, outs, "89").at(0);
    EXPECT_NEAR(s, steer, 1e-4) << image;
    EXPECT_NEAR(c, coll, 1e-4) << image;
    worst_steer = std::max(worst_steer, std::abs(s - steer));
    worst_coll = std::max(worst_coll, std::abs(c - coll));
    ++n;
  }
  EXPECT_EQ(n, 34);
  std::cout << n << " frames: max |steering - published| " << worst_steer
            << ", max |collision - published| " << worst_coll << "\n";
}

}  // namespace
}  // namespace at::onnx_in
