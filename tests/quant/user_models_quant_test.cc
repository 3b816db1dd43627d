// The three user networks (tests/onnx/user_models.h: a MobileNet-v1-like stack with a softmax
// head, a keyword-spotting CNN, a residual net with concat and LeakyRelu) quantised in both
// schemes from random calibration inputs, written as graph files and run through
// `autotiler ref` (--save); the saved outputs follow float on fresh inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "cli/commands.h"
#include "data/npy.h"
#include "front/onnx/import.h"
#include "front/onnx/run_float.h"
#include "quant/quantize.h"
#include "quant/write.h"
#include "user_models.h"

namespace at::quant {
namespace {

std::vector<float> random_input(const Graph& g, std::mt19937* rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> x(size_t(g.tensor(g.input.tensor)->shape.elems()));
  for (float& v : x) v = u(*rng);
  return x;
}

void check(Scheme scheme, double max_diff, double max_mean) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("at_quant_user_models_" + std::string(to_string(scheme)));
  std::filesystem::remove_all(dir);
  for (const onnx_test::UserModel& um : onnx_test::user_models()) {
    SCOPED_TRACE(um.name + " " + to_string(scheme));
    const std::string bytes = um.model.proto().SerializeAsString();
    Graph g;
    onnx_in::FloatParams fp;
    std::string err;
    ASSERT_TRUE(onnx_in::import_onnx_bytes(bytes.data(), bytes.size(), um.name + ".onnx",
                                           onnx_in::ImportOptions{}, &g, &fp, &err))
        << err;
    const FloatRunner run = [&](const std::vector<float>& x, std::vector<std::vector<float>>* o,
                                std::string* e) {
      return onnx_in::run_float_graph(g, fp, x, o, e);
    };
    std::mt19937 rng(17);
    std::vector<CalibInput> calib(16);
    for (CalibInput& c : calib) c.real = random_input(g, &rng);
    QuantizeOptions o;
    o.scheme = scheme;
    Quantized q;
    ASSERT_TRUE(quantize(g, FloatParams{fp.weights, fp.bias}, run, calib, o, &q, &err)) << err;
    const std::string out = (dir / um.name).string();
    std::string path;
    ASSERT_TRUE(write_quantized(&q, out, &path, &err)) << err;

    double worst = 0, sum = 0;
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const std::vector<float> x = random_input(g, &rng);
      std::vector<std::vector<float>> fl;
      ASSERT_TRUE(run(x, &fl, &err)) << err;
      // The input file: real values for int8, the int16 values at the input's Q for fixed16.
      const Tensor& it = *q.g.tensor(q.g.input.tensor);
      const std::vector<int64_t> shape = {1, it.shape.c, it.shape.h, it.shape.w};
      npy::Array a = npy::from_f32(shape, x);
      if (scheme == Scheme::kFixed16) {
        std::vector<int16_t> v;
        for (float y : x)
          v.push_back(
              int16_t(std::clamp<long>(std::lround(std::ldexp(y, it.frac)), -32768, 32767)));
        a = npy::from_i16(shape, v);
      }
      const std::string in = out + "/input.npy", save = out + "/saved";
      ASSERT_TRUE(npy::write_file(in, a, &err)) << err;
      std::ostringstream so, se;
      ASSERT_EQ(cli::run_main({"ref", path, "--input", in, "--save", save}, so, se), 0) << se.str();
      npy::Array y;
      ASSERT_TRUE(npy::read_file(save + "/" + um.output + ".npy", &y, &err)) << err;
      const std::vector<float> got = y.f32();
      const std::vector<float>& want = fl[size_t(g.producer(um.output))];
      ASSERT_EQ(got.size(), want.size());
      for (size_t i = 0; i < got.size(); ++i) {
        const double d = std::fabs(double(got[i]) - want[i]);
        worst = std::max(worst, d);
        sum += d;
        ++n;
      }
      EXPECT_TRUE(std::filesystem::exists(save + "/" + um.output + ".raw.npy"));
    }
    EXPECT_LE(worst, max_diff);
    EXPECT_LE(sum / n, max_mean);
    std::printf("  %s %s: max |quantised - float| %.4f, mean %.4f\n", um.name.c_str(),
                to_string(scheme), worst, sum / n);
  }
  std::filesystem::remove_all(dir);
}

TEST(UserModelsQuant, Int8ThroughRef) {
  check(Scheme::kInt8, 0.02, 0.005);
}

TEST(UserModelsQuant, Fixed16ThroughRef) {
  check(Scheme::kFixed16, 0.001, 0.0002);
}

}  // namespace
}  // namespace at::quant
