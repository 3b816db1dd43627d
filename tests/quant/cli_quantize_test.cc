// autotiler quantize on the command line: a model and calibration tensors written to a
// temporary folder (the keyword-spotting user network, .npy inputs), the graph file and its
// weights it writes (read back by ref), byte-identical output for identical input, and the
// usage and input errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cli_capture.h"
#include "data/npy.h"
#include "user_models.h"

namespace at {
namespace {

namespace fs = std::filesystem;

using test::CliOut;
using test::run_cli;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

class CliQuantize : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs them in parallel.
    dir_ = fs::temp_directory_path() /
           ("at_cli_quantize_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "calib");
    const onnx_test::UserModel um = onnx_test::user_models()[1];  // kws_cnn, [1,1,49,10]
    model_ = (dir_ / "kws.onnx").string();
    std::ofstream(model_, std::ios::binary) << um.model.proto().SerializeAsString();
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1, 1);
    for (int k = 0; k < 6; ++k) {
      std::vector<float> x(490);
      for (float& v : x) v = u(rng);
      std::string err;
      ASSERT_TRUE(npy::write_file((dir_ / "calib" / ("c" + std::to_string(k) + ".npy")).string(),
                                  npy::from_f32({1, 1, 49, 10}, x), &err))
          << err;
    }
    std::ofstream(dir_ / "calib" / "README.txt") << "not a calibration file\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string model_;
};

TEST_F(CliQuantize, WritesAGraphRefRuns) {
  for (const char* scheme : {"int8", "fixed16"}) {
    SCOPED_TRACE(scheme);
    const std::string out = (dir_ / scheme).string();
    const CliOut r = run_cli({"quantize", model_, "--calibration", (dir_ / "calib").string(),
                              "--scheme", scheme, "-o", out});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find(std::string("(") + scheme), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("6 calibration inputs"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("SQNR dB"), std::string::npos);
    EXPECT_NE(r.out.find("mfcc"), std::string::npos);  // the input's row
    // The graph is named after the file (kws).
    const std::string graph = out + "/kws.yaml";
    EXPECT_NE(r.out.find("-> " + graph), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(graph));
    EXPECT_FALSE(fs::is_empty(out + "/weights"));
    const CliOut ref = run_cli({"ref", graph, "--save", out + "/saved"});
    ASSERT_EQ(ref.rc, 0) << ref.err;
    EXPECT_TRUE(fs::exists(out + "/saved/probs.npy"));
    EXPECT_TRUE(fs::exists(out + "/saved/probs.raw.npy"));
    // The same inputs give the same files, byte for byte.
    const std::string again = out + "-again";
    ASSERT_EQ(run_cli({"quantize", model_, "--calibration", (dir_ / "calib").string(), "--scheme",
                       scheme, "-o", again})
                  .rc,
              0);
    EXPECT_EQ(slurp(graph), slurp(again + "/kws.yaml"));
    for (const auto& e : fs::directory_iterator(out + "/weights"))
      EXPECT_EQ(slurp(e.path()), slurp(again + "/weights/" + e.path().filename().string()))
          << e.path().filename();
  }
}

TEST_F(CliQuantize, EstimatorOption) {
  const CliOut r = run_cli({"quantize", model_, "--calibration", (dir_ / "calib").string(),
                            "--estimator", "mse", "-o", (dir_ / "mse").string()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("estimator mse"), std::string::npos) << r.out;
}

TEST_F(CliQuantize, UsageErrors) {
  const std::string calib = (dir_ / "calib").string(), out = (dir_ / "o").string();
  EXPECT_EQ(run_cli({"quantize", model_, "-o", out}).rc, 2);
  EXPECT_EQ(run_cli({"quantize", model_, "--calibration", calib}).rc, 2);
  EXPECT_EQ(run_cli({"quantize", model_, "--calibration", calib, "-o", out, "--scheme", "int4"}).rc,
            2);
  EXPECT_EQ(
      run_cli({"quantize", model_, "--calibration", calib, "-o", out, "--estimator", "kl"}).rc, 2);
  EXPECT_EQ(
      run_cli({"quantize", model_, "--calibration", calib, "-o", out, "--percentile", "101"}).rc,
      2);
}

TEST_F(CliQuantize, InputErrors) {
  const std::string out = (dir_ / "o").string();
  // No calibration files.
  fs::create_directories(dir_ / "empty");
  CliOut r = run_cli({"quantize", model_, "--calibration", (dir_ / "empty").string(), "-o", out});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("no calibration files"), std::string::npos) << r.err;
  // A tensor of the wrong size.
  std::string err;
  ASSERT_TRUE(
      npy::write_file((dir_ / "calib" / "z.npy").string(), npy::from_f32({3}, {1, 2, 3}), &err));
  r = run_cli({"quantize", model_, "--calibration", (dir_ / "calib").string(), "-o", out});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("z.npy: error: expected float32 values of the input"), std::string::npos)
      << r.err;
  // An image for a model whose input is no frame of its size.
  fs::remove(dir_ / "calib" / "z.npy");
  std::ofstream(dir_ / "calib" / "frame.pgm", std::ios::binary) << "P5\n3 2\n255\nabcdef";
  r = run_cli({"quantize", model_, "--calibration", (dir_ / "calib").string(), "-o", out});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("frame.pgm: error: the image is 3x2, the model expects 10x49"),
            std::string::npos)
      << r.err;
  // Not a model.
  std::ofstream(dir_ / "bad.onnx") << "not protobuf";
  r = run_cli({"quantize", (dir_ / "bad.onnx").string(), "--calibration", (dir_ / "calib").string(),
               "-o", out});
  EXPECT_EQ(r.rc, 1);
  EXPECT_FALSE(r.err.empty());
}

}  // namespace
}  // namespace at
