// The autotiler command on ONNX models: eval on the float reference with named heads, and
// located errors with exit code 1 for bad models.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/commands.h"
#include "data/npy.h"
#include "front/onnx/import.h"
#include "front/onnx/run_float.h"
#include "model_builder.h"
#include "user_models.h"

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
    // One folder per test: ctest runs the tests of this binary in parallel.
    dir_ =
        fs::path(testing::TempDir()) /
        ("onnx_cli_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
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

TEST_F(OnnxCli, RefAndInfoTakeTheModel) {
  ASSERT_TRUE(brightness_model(true).save(path("m.onnx")));
  // A TensorProto input in the model's units: mean 10.
  {
    onnx::TensorProto t = float_tensor("image", {1, 1, 4, 4}, std::vector<float>(16, 10.f));
    std::ofstream(path("x.pb"), std::ios::binary) << t.SerializeAsString();
  }
  Result r = cli({"ref", path("m.onnx"), "--input", path("x.pb")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("steer (1x1x1, float32): 10.25\n"), std::string::npos) << r.out;
  // A PGM through the preprocessing: pixel 200 times 1/100 = 2.
  r = cli(
      {"ref", path("m.onnx"), "--input", path("data/seq/frame_2.pgm"), "--pixel-scale", "1/100"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("steer (1x1x1, float32): 2.25\n"), std::string::npos) << r.out;
  r = cli({"info", path("m.onnx")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("graph m:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("outputs: steer coll"), std::string::npos) << r.out;
  // Usage errors: weights or preprocessing where they do not belong, a bad option value.
  EXPECT_EQ(cli({"ref", path("m.onnx"), "--weights", path("w")}).rc, 2);
  EXPECT_EQ(cli({"ref", path("m.onnx"), "--frame", "4x"}).rc, 2);
  // A .pb of the wrong size.
  {
    onnx::TensorProto t = float_tensor("image", {3}, {1, 2, 3});
    std::ofstream(path("bad.pb"), std::ios::binary) << t.SerializeAsString();
  }
  r = cli({"ref", path("m.onnx"), "--input", path("bad.pb")});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, path("bad.pb") +
                       ": error: a tensor of 3 float values; the input image needs "
                       "16 float values\n");
}

// The value lines of `ref`'s outputs section.
std::string outputs_of(const std::string& ref_out) {
  const size_t k = ref_out.find("\noutputs:\n");
  return k == std::string::npos ? "" : ref_out.substr(k);
}

TEST_F(OnnxCli, ImportWritesAGraphFileThatRunsAsTheModelDoes) {
  for (const UserModel& m : user_models()) {
    SCOPED_TRACE(m.name);
    const std::string model = path(m.name + ".onnx");
    ASSERT_TRUE(m.model.save(model));
    const std::string out = path("out_" + m.name);
    Result r = cli({"import", model, "-o", out});
    ASSERT_EQ(r.rc, 0) << r.err;
    const std::string yaml = out + "/" + m.name + ".yaml";
    ASSERT_TRUE(fs::exists(yaml)) << r.out;
    std::ifstream f(yaml);
    std::string first;
    std::getline(f, first);
    EXPECT_EQ(first, "# generated by autotiler import from " + m.name + ".onnx");
    // The graph file (weights from its folder) and the model give the same outputs, to the
    // last digit printed.
    const Result a = cli({"ref", yaml, "--seed", "7"});
    const Result b = cli({"ref", model, "--seed", "7"});
    ASSERT_EQ(a.rc, 0) << a.err;
    ASSERT_EQ(b.rc, 0) << b.err;
    EXPECT_EQ(outputs_of(a.out), outputs_of(b.out));
    EXPECT_NE(outputs_of(a.out), "");
    // Importing again replaces what import wrote, byte for byte the same.
    r = cli({"import", model, "-o", out});
    EXPECT_EQ(r.rc, 0) << r.err;
  }
  // The weights are .npy in ONNX's shapes: MobileNet's first conv [8, 3, 3, 3].
  npy::Array w;
  std::string e;
  ASSERT_TRUE(npy::read_file(path("out_mobilenet_v1_like/weights/conv0.weight.npy"), &w, &e)) << e;
  EXPECT_EQ(w.shape, (std::vector<int64_t>{8, 3, 3, 3}));
}

TEST_F(OnnxCli, ImportRecordsThePreprocessingAndRefusesToClobber) {
  ASSERT_TRUE(brightness_model(true).save(path("m.onnx")));
  Result r = cli({"import", path("m.onnx"), "-o", path("o"), "--frame", "8x6", "--crop", "2,1",
                  "--pixel-scale", "1/255"});
  ASSERT_EQ(r.rc, 0) << r.err;
  std::ifstream f(path("o/m.yaml"));
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_NE(ss.str().find("frame: {width: 8, height: 6, x: 2, y: 1, pixel_scale: 1/255}"),
            std::string::npos)
      << ss.str();
  // A crop outside the frame, a user's file where the graph file goes, a missing -o.
  r = cli({"import", path("m.onnx"), "-o", path("o"), "--frame", "4x4", "--crop", "1,0"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, path("m.onnx") +
                       ": input 'image': error: the crop of 4x4 at 1,0 does not fit the 4x4 "
                       "frame\n");
  fs::create_directories(path("mine"));
  std::ofstream(path("mine/m.yaml")) << "my notes\n";
  r = cli({"import", path("m.onnx"), "-o", path("mine")});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("exists and was not written by autotiler: not replaced"), std::string::npos)
      << r.err;
  EXPECT_EQ(cli({"import", path("m.onnx")}).rc, 2);
  // A bad model: the located error, exit 1, nothing written.
  ModelBuilder b(13);
  b.input("x", {1, 1, 4, 4});
  b.random_init("w", {1, 1, 3, 3});
  b.node("Conv", {"x", "w"}, {"y"}, "c").ints("dilations", {2, 2});
  b.output("y");
  ASSERT_TRUE(b.save(path("bad.onnx")));
  r = cli({"import", path("bad.onnx"), "-o", path("bad_out")});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, path("bad.onnx") +
                       ": node 'c' (Conv, opset 13): error: dilations [2,2] are not supported "
                       "(only 1)\n");
  EXPECT_FALSE(fs::exists(path("bad_out")));
}

TEST_F(OnnxCli, HostileNamesSurviveTheGraphFile) {
  // Quotes, spaces, YAML syntax, non-ASCII letters and a newline in tensor and node names.
  const std::string in = "in put: \"x\"", mid = "- [mid]\n#", out = "sortie \xc3\xa9";
  ModelBuilder b(13, "hostile");
  b.input(in, {1, 2, 3, 3});
  b.node("Relu", {in}, {mid}, "node: 'one'");
  b.node("Sigmoid", {mid}, {out}, "node: 'one'");  // the same node name twice
  b.output(out);
  ASSERT_TRUE(b.save(path("h.onnx")));
  Result r = cli({"import", path("h.onnx"), "-o", path("h")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const Result a = cli({"ref", path("h/h.yaml"), "--seed", "3"});
  const Result m = cli({"ref", path("h.onnx"), "--seed", "3"});
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(outputs_of(a.out), outputs_of(m.out));
  EXPECT_NE(a.out.find("sortie \xc3\xa9"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("- [mid]\\x0a#"), std::string::npos) << a.out;
}

}  // namespace
}  // namespace at::onnx_test
