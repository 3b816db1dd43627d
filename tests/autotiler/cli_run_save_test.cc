// `run --input/--save` against `ref --input/--save`: the generated code's outputs, saved on
// the host and on gap8-emu, are the same .npy files byte for byte as the reference's, for
// PGM, .npy and ONNX TensorProto .pb inputs; two outputs of one file name are refused.
#include <gtest/gtest.h>
#include <onnx/onnx_pb.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "cli_capture.h"
#include "data/npy.h"
#include "flow/toolchain.h"
#include "front/parse.h"

namespace at {
namespace {

namespace fs = std::filesystem;

using test::CliOut;
using test::run_cli;

std::string dir_of(const std::string& name) {
  return testing::TempDir() + "/run_save_" + name;
}
std::string temp_dir(const std::string& name) {
  fs::remove_all(dir_of(name));
  return dir_of(name);
}

std::string bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f) << path;
  return {std::istreambuf_iterator<char>(f), {}};
}

// The files of `run ARGS --target T --save` and `ref ARGS --save`, equal and the same list:
// the graph's outputs, each with .npy and .raw.npy.
void expect_same_saves(const std::string& graph, const std::vector<std::string>& extra,
                       const std::string& target, const std::string& name) {
  const std::string rd = temp_dir(name + "_ref"), gd = temp_dir(name + "_" + target);
  std::vector<std::string> ref = {"ref", graph, "--save", rd};
  std::vector<std::string> run = {"run", graph, "--target", target, "--save", gd};
  ref.insert(ref.end(), extra.begin(), extra.end());
  run.insert(run.end(), extra.begin(), extra.end());
  const CliOut r = run_cli(ref);
  ASSERT_EQ(r.rc, 0) << r.err;
  const CliOut o = run_cli(run);
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_NE(o.out.find("bit-exact with the reference executor"), std::string::npos) << o.out;
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(graph, &g, &err)) << err;
  size_t files = 0;
  for (const std::string& out : g.outputs)
    for (const char* ext : {".npy", ".raw.npy"}) {
      const std::string f = "/" + out + ext;
      ASSERT_TRUE(fs::exists(gd + f)) << f;
      EXPECT_EQ(bytes(gd + f), bytes(rd + f)) << f;
      ++files;
    }
  EXPECT_EQ(size_t(std::distance(fs::directory_iterator(gd), fs::directory_iterator())), files);
}

void skip_without(Target t) {
  std::string why;
  if (!target_available(t, &why)) GTEST_SKIP() << why;
}

const std::string kTiny = AT_SOURCE_DIR "/graphs/examples/tiny_residual.yaml";

TEST(RunSave, SyntheticAndNpyAndPbInputsOnTheHost) {
  skip_without(Target::kHost);
  if (testing::Test::IsSkipped()) return;
  expect_same_saves(kTiny, {"--seed", "7"}, "host", "tiny_seed");
  // The input [4, 16, 16] as float32 real values, in a .npy and in a TensorProto .pb.
  const std::string dir = temp_dir("inputs");
  fs::create_directories(dir);
  std::vector<float> x;
  for (int i = 0; i < 4 * 16 * 16; ++i) x.push_back(float((i * 37) % 201 - 100) / 64.f);
  std::string err;
  ASSERT_TRUE(npy::write_file(dir + "/x.npy", npy::from_f32({1, 4, 16, 16}, x), &err)) << err;
  onnx::TensorProto t;
  t.set_data_type(onnx::TensorProto::FLOAT);
  for (int64_t d : {1, 4, 16, 16}) t.add_dims(d);
  for (float v : x) t.add_float_data(v);
  std::ofstream(dir + "/x.pb", std::ios::binary) << t.SerializeAsString();
  expect_same_saves(kTiny, {"--input", dir + "/x.npy"}, "host", "tiny_npy");
  expect_same_saves(kTiny, {"--input", dir + "/x.pb"}, "host", "tiny_pb");
  // Both read the same values: the saved outputs agree.
  EXPECT_EQ(bytes(dir_of("tiny_npy_host") + "/logits.npy"),
            bytes(dir_of("tiny_pb_host") + "/logits.npy"));
}

TEST(RunSave, BadInputsAndClashingNamesAreErrors) {
  const std::string dir = temp_dir("bad");
  fs::create_directories(dir);
  onnx::TensorProto t;
  t.set_data_type(onnx::TensorProto::FLOAT);
  t.add_dims(3);
  for (float v : {1.f, 2.f, 3.f}) t.add_float_data(v);
  std::ofstream(dir + "/short.pb", std::ios::binary) << t.SerializeAsString();
  for (const char* cmd : {"run", "ref"}) {
    const CliOut o = run_cli({cmd, kTiny, "--input", dir + "/short.pb"});
    EXPECT_EQ(o.rc, 1) << cmd;
    EXPECT_EQ(o.err, dir +
                         "/short.pb: error: a tensor of 3 float values; the input x needs 1024 "
                         "float values\n")
        << cmd;
  }
  std::ofstream(dir + "/g.yaml") << "name: g\ninput: {name: x, shape: [2, 1, 1], frac: 8}\n"
                                    "nodes:\n  - name: a\n    inputs: [x]\n    output: \"a/b\"\n"
                                    "    body: [relu]\n  - name: b\n    inputs: [x]\n"
                                    "    output: a_b\n    body: [relu]\noutputs: [\"a/b\", a_b]\n";
  for (const char* cmd : {"run", "ref"}) {
    const CliOut o = run_cli({cmd, dir + "/g.yaml", "--save", dir + "/out"});
    EXPECT_EQ(o.rc, 1) << cmd;
    EXPECT_NE(o.err.find(dir + "/out/a_b.npy: error: the outputs 'a/b' and 'a_b' would both be "
                               "saved to this file"),
              std::string::npos)
        << cmd << ": " << o.err;
    EXPECT_FALSE(fs::exists(dir + "/out")) << cmd;
  }
}

bool have_dronet() {
  struct stat sb;
  return stat(AT_SHARED_DIR "/pulp-dronet-v1/weights", &sb) == 0 &&
         stat(AT_SHARED_DIR "/pulp-dronet-v1/frame_22.pgm", &sb) == 0;
}

void dronet(Target t, const std::string& target) {
  if (!have_dronet())
    GTEST_SKIP() << "../shared/pulp-dronet-v1 not found: DroNet run --save test skipped";
  skip_without(t);
  if (testing::Test::IsSkipped()) return;
  expect_same_saves(AT_SOURCE_DIR "/graphs/dronet.yaml",
                    {"--weights", AT_SHARED_DIR "/pulp-dronet-v1/weights", "--input",
                     AT_SHARED_DIR "/pulp-dronet-v1/frame_22.pgm"},
                    target, "dronet");
  // The release's steering output for frame_22: 193 in Q11.
  const npy::Array a = [] {
    npy::Array r;
    std::string err;
    EXPECT_TRUE(npy::read_file(dir_of("dronet_ref") + "/steering.raw.npy", &r, &err)) << err;
    return r;
  }();
  EXPECT_EQ(a.i16(), std::vector<int16_t>{193});
}

TEST(RunSave, DroNetOnTheHost) {
  dronet(Target::kHost, "host");
}
TEST(RunSave, DroNetOnTheEmulator) {
  dronet(Target::kEmu, "emu");
}

}  // namespace
}  // namespace at
