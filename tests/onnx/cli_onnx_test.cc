// The autotiler command on ONNX models: eval on the float reference with named heads, and
// located errors with exit code 1 for bad models.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/commands.h"
#include "model_builder.h"

namespace at::onnx_test {
namespace {

namespace fs = std::filesystem;

struct Result {
  int rc;
  std::string out, err;
};
Result cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int rc = cli::run_main(args, out, err);
  return {rc, out.str(), err.str()};
}

// A 4x4 grey image classifier: mean brightness -> steering (a logit) and collision (through
// a Sigmoid, or not): collision when the mean pixel is above 128.
ModelBuilder brightness_model(bool sigmoid) {
  ModelBuilder b(13, "brightness");
  b.input("image", {1, 1, 4, 4});
  b.node("GlobalAveragePool", {"image"}, {"mean"});
  b.node("Flatten", {"mean"}, {"flat"});
  b.init("w", {1, 2}, {1.f, 1.f});
  b.init("c", {2}, {0.25f, -128.f});
  b.node("Gemm", {"flat", "w", "c"}, {"heads"});
  b.init_i64("i0", {}, {0});
  b.init_i64("i1", {}, {1});
  b.node("Gather", {"heads", "i0"}, {"steer"}).i("axis", 1);
  b.node("Gather", {"heads", "i1"}, {sigmoid ? "logit" : "coll"}).i("axis", 1);
  if (sigmoid) b.node("Sigmoid", {"logit"}, {"coll"});
  b.output("steer").output("coll");
  return b;
}

class OnnxCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / "onnx_cli";
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "data" / "seq");
    // Four frames: uniform grey at 50, 200, 100, 250; labels 0 1 1 1 (one miss).
    const int level[4] = {50, 200, 100, 250};
    std::ofstream labels(dir_ / "data" / "seq" / "labels.txt");
    for (int k = 0; k < 4; ++k) {
      std::ofstream f(dir_ / "data" / "seq" / ("frame_" + std::to_string(k + 1) + ".pgm"),
                      std::ios::binary);
      f << "P5\n4 4\n255\n" << std::string(16, char(level[k]));
      labels << (k == 0 ? 0 : 1) << "\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& p) const { return (dir_ / p).string(); }
  fs::path dir_;
};

TEST_F(OnnxCli, EvalOnTheFloatReference) {
  for (bool sigmoid : {true, false}) {
    ASSERT_TRUE(brightness_model(sigmoid).save(path("m.onnx")));
    const Result r = cli({"eval", path("m.onnx"), "--dataset", path("data"), "--steering-output",
                          "steer", "--collision-output", "coll", "--csv", path("out.csv")});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("accuracy 0.750, F1 0.800"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(sigmoid ? "collision when the probability > 0.5"
                                 : "collision when sigmoid(logit) > 0.5"),
              std::string::npos)
        << r.out;
    std::ifstream csv(path("out.csv"));
    std::string header, first;
    std::getline(csv, header);
    std::getline(csv, first);
    EXPECT_EQ(header,
              "sequence,frame,label,steering_raw,collision_raw,steering,collision_probability,"
              "predicted");
    // Frame 1: mean 50 -> steering 50.25, collision logit -78 (sigmoid: 1.3e-34).
    EXPECT_EQ(first.substr(0, 28),
              sigmoid ? "seq,frame_1.pgm,0,50.25,1.33" : "seq,frame_1.pgm,0,50.25,-78,");
  }
}

TEST_F(OnnxCli, EvalNeedsTheNamedHeads) {
  ASSERT_TRUE(brightness_model(true).save(path("m.onnx")));
  const Result r = cli({"eval", path("m.onnx"), "--dataset", path("data")});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("error: the graph needs two one-element outputs named 'steering' and "
                       "'collision'"),
            std::string::npos)
      << r.err;
  const Result t = cli({"eval", path("m.onnx"), "--dataset", path("data"), "--target", "emu"});
  EXPECT_EQ(t.rc, 2);
}

TEST_F(OnnxCli, BadModelsExitOneWithTheLocatedError) {
  ModelBuilder b(13);
  b.input("x", {1, 1, 4, 4});
  b.node("Tanh", {"x"}, {"y"}, "t");
  b.output("y");
  ASSERT_TRUE(b.save(path("bad.onnx")));
  const Result r = cli({"eval", path("bad.onnx"), "--dataset", path("data")});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err.rfind(path("bad.onnx") + ": node 't' (Tanh, opset 13): error: op type 'Tanh' "
                                           "is not supported",
                        0),
            0u)
      << r.err;
  { std::ofstream(path("text.onnx")) << "not a model"; }
  const Result t = cli({"eval", path("text.onnx"), "--dataset", path("data")});
  EXPECT_EQ(t.rc, 1);
  EXPECT_NE(t.err.find(": error: not an ONNX model"), std::string::npos) << t.err;
}

}  // namespace
}  // namespace at::onnx_test
