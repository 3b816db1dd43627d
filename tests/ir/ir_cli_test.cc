// Float graphs and the new ops through the commands: ref on a float32 graph (synthetic,
// .npy and PGM inputs; --save; the graph's own weights folder), ref --save on a fixed16
// graph, the code generator's clean refusal of what it cannot compile yet, and random
// graphs of every op through both references.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_capture.h"
#include "data/npy.h"
#include "front/parse.h"
#include "random_ir_graph.h"
#include "ref/executor.h"
#include "ref/float_ref.h"
#include "ref/input.h"
#include "ref/weights.h"

namespace at {
namespace {

namespace fs = std::filesystem;
const std::string kFloatOps = std::string(AT_GRAPHS_DIR) + "/examples/float_ops.yaml";

using test::CliOut;
using test::run_cli;

std::string temp_dir(const std::string& name) {
  const std::string d = testing::TempDir() + "/ir_cli_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Graph parse(const std::string& path) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(path, &g, &err)) << err;
  return g;
}

// The float reference of g on x, by the library.
std::vector<std::vector<float>> reference(const Graph& g, const std::vector<float>& x) {
  ref::WeightSet w;
  std::string err;
  EXPECT_TRUE(ref::load_weights(g, "", &w, &err)) << err;
  std::vector<std::vector<float>> r;
  EXPECT_TRUE(ref::run_float_real(g, w, x, &r, &err)) << err;
  return r;
}

npy::Array read_npy(const std::string& path) {
  npy::Array a;
  std::string err;
  EXPECT_TRUE(npy::read_file(path, &a, &err)) << err;
  return a;
}

TEST(FloatGraph, RefSavesEveryOutputAsNpy) {
  const Graph g = parse(kFloatOps);
  const std::string dir = temp_dir("save");
  const CliOut o = run_cli({"ref", kFloatOps, "--save", dir});
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_NE(o.out.find("graph float_ops, float32, input synthetic (seed 1)"), std::string::npos);
  const auto r = reference(g, ref::synthetic_input_real(g, 1));
  const npy::Array c = read_npy(dir + "/collision.npy"), p = read_npy(dir + "/probs.npy");
  EXPECT_EQ(c.shape, (std::vector<int64_t>{1, 1}));
  EXPECT_EQ(p.shape, (std::vector<int64_t>{1, 4}));
  EXPECT_EQ(c.f32(), r[size_t(g.producer("collision"))]);
  EXPECT_EQ(p.f32(), r[size_t(g.producer("probs"))]);
  double sum = 0;
  for (float v : p.f32()) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_FALSE(fs::exists(dir + "/probs.raw.npy"));
}

TEST(FloatGraph, RefReadsNpyAndPgmInputs) {
  const Graph g = parse(kFloatOps);
  const std::string dir = temp_dir("inputs");
  // A .npy in ONNX's shape [1, C, H, W].
  std::vector<float> x(240);
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(float(i));
  std::string err;
  ASSERT_TRUE(npy::write_file(dir + "/x.npy", npy::from_f32({1, 1, 20, 12}, x), &err)) << err;
  CliOut o = run_cli({"ref", kFloatOps, "--input", dir + "/x.npy", "--save", dir + "/a"});
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_EQ(read_npy(dir + "/a/probs.npy").f32(), reference(g, x)[size_t(g.producer("probs"))]);
  // A PGM frame: cropped at (4, 2), pixel * 1/255.
  std::string pgm = "P5\n32 24\n255\n";
  std::vector<float> crop;
  for (int y = 0; y < 24; ++y)
    for (int xx = 0; xx < 32; ++xx) {
      const int p = (y * 37 + xx * 11) % 256;
      pgm += char(p);
      if (y >= 2 && y < 22 && xx >= 4 && xx < 16) crop.push_back(float(p * (1.0 / 255)));
    }
  std::ofstream(dir + "/f.pgm", std::ios::binary) << pgm;
  o = run_cli({"ref", kFloatOps, "--input", dir + "/f.pgm", "--save", dir + "/b"});
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_EQ(read_npy(dir + "/b/collision.npy").f32(),
            reference(g, crop)[size_t(g.producer("collision"))]);
  // The wrong size or type is a clear error.
  ASSERT_TRUE(npy::write_file(dir + "/bad.npy", npy::from_f32({3}, {1, 2, 3}), &err));
  o = run_cli({"ref", kFloatOps, "--input", dir + "/bad.npy"});
  EXPECT_EQ(o.rc, 1);
  EXPECT_NE(o.err.find("the array has 3 values, the graph's input 1x20x12 needs 240"),
            std::string::npos)
      << o.err;
  ASSERT_TRUE(
      npy::write_file(dir + "/i8.npy", npy::from_i8({240}, std::vector<int8_t>(240)), &err));
  o = run_cli({"ref", kFloatOps, "--input", dir + "/i8.npy"});
  EXPECT_EQ(o.rc, 1);
  EXPECT_NE(o.err.find("a float32 graph reads float32 inputs"), std::string::npos) << o.err;
}

TEST(FloatGraph, WeightsFolderBesideTheGraph) {
  const std::string dir = temp_dir("weights");
  fs::create_directories(dir + "/w");
  std::string err;
  // y = w . x + b over 2 channels: a 1x1 conv of 3 outputs.
  const std::vector<float> w = {1, 2, -1, 0.5f, 0.25f, -3};
  const std::vector<float> b = {0.5f, -1, 2};
  ASSERT_TRUE(npy::write_file(dir + "/w/c_w.npy", npy::from_f32({3, 2, 1, 1}, w), &err)) << err;
  ASSERT_TRUE(npy::write_file(dir + "/w/c_b.npy", npy::from_f32({3}, b), &err)) << err;
  std::ofstream(dir + "/g.yaml") << "name: g\ndtype: float32\nweights: w/\n"
                                    "input: {name: x, shape: [2, 1, 1]}\n"
                                    "nodes:\n  - name: c\n    inputs: [x]\n    output: y\n"
                                    "    prologue: [set_bias]\n    body: [conv: {k: 1, out: 3}]\n"
                                    "    weights: {file: c_w.npy}\n    bias: {file: c_b.npy}\n";
  ASSERT_TRUE(npy::write_file(dir + "/x.npy", npy::from_f32({1, 2, 1, 1}, {2, 4}), &err));
  const CliOut o =
      run_cli({"ref", dir + "/g.yaml", "--input", dir + "/x.npy", "--save", dir + "/out"});
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_EQ(read_npy(dir + "/out/y.npy").f32(),
            (std::vector<float>{2 + 8 + 0.5f, -2 + 2 - 1, 0.5f - 12 + 2}));
  // A file of the wrong type or size names the parameter.
  ASSERT_TRUE(npy::write_file(dir + "/w/c_b.npy", npy::from_f32({2}, {1, 2}), &err));
  const CliOut bad = run_cli({"ref", dir + "/g.yaml"});
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("g.yaml:12:18: error: "), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("holds 2 values (2), the graph needs 3"), std::string::npos) << bad.err;
}

TEST(FixedGraph, RefSavesRealAndRawOutputs) {
  const std::string g = std::string(AT_GRAPHS_DIR) + "/examples/tiny_residual.yaml";
  const std::string dir = temp_dir("fixed");
  const CliOut o = run_cli({"ref", g, "--save", dir});
  ASSERT_EQ(o.rc, 0) << o.err;
  const Graph gr = parse(g);
  for (const std::string& name : gr.outputs) {
    const npy::Array real = read_npy(dir + "/" + name + ".npy");
    const npy::Array raw = read_npy(dir + "/" + name + ".raw.npy");
    ASSERT_EQ(real.count(), raw.count());
    const int frac = gr.tensor(name)->frac;
    for (size_t i = 0; i < raw.i16().size(); ++i)
      EXPECT_EQ(real.f32()[i], float(std::ldexp(double(raw.i16()[i]), -frac)));
  }
}

TEST(CodeGenerator, RefusesWhatItCannotCompileYet) {
  const std::string dir = temp_dir("gen");
  CliOut o = run_cli({"generate", kFloatOps, "-o", dir + "/a"});
  EXPECT_EQ(o.rc, 1);
  EXPECT_NE(o.err.find("float_ops.yaml:12:11: error: node 'conv_a': tensor 'x' is float32: the "
                       "GAP8 code generator takes fixed16 nodes or int8/uint8 nodes"),
            std::string::npos)
      << o.err;
  std::ofstream(dir + "/s.yaml") << "name: s\ninput: {name: x, shape: [4, 2, 2], frac: 8}\n"
                                    "nodes:\n  - name: sm\n    inputs: [x]\n"
                                    "    output: {name: y, frac: 15}\n    body: [softmax]\n";
  for (const char* cmd : {"generate", "plan", "tile", "run"}) {
    std::vector<std::string> args = {cmd, dir + "/s.yaml"};
    if (std::string(cmd) == "generate") args.insert(args.end(), {"-o", dir + "/b"});
    o = run_cli(args);
    EXPECT_EQ(o.rc, 1) << cmd;
    EXPECT_NE(o.err.find("s.yaml:4:11: error: node 'sm': op 'softmax' is not supported by the "
                         "GAP8 code generator yet"),
              std::string::npos)
        << cmd << ": " << o.err;
  }
  // ref runs it.
  o = run_cli({"ref", dir + "/s.yaml"});
  EXPECT_EQ(o.rc, 0) << o.err;
  // A depthwise conv: a located refusal naming what the kernels take.
  std::ofstream(dir + "/d.yaml") << "name: d\ninput: {name: x, shape: [4, 6, 6], frac: 8}\n"
                                    "nodes:\n  - name: dw\n    inputs: [x]\n    output: y\n"
                                    "    body: [conv: {k: 3, pad: 1, group: 4, out: 4}]\n"
                                    "    weights: {synthetic: {seed: 1}, frac: 8}\n";
  o = run_cli({"generate", dir + "/d.yaml", "-o", dir + "/c"});
  EXPECT_EQ(o.rc, 1);
  EXPECT_NE(o.err.find("d.yaml:4:11: error: node 'dw': op 'conv' with kernel 3x3, stride 1, pad "
                       "1, group 4 is not supported by the GAP8 code generator yet"),
            std::string::npos)
      << o.err;
}

TEST(RandomGraphs, RunThroughBothReferencesDeterministically) {
  for (uint32_t seed = 1; seed <= 150; ++seed)
    for (const char* dtype : {"float32", "fixed16"}) {
      Graph g;
      std::string err;
      const std::string text = test::random_ir_graph(seed, dtype);
      ASSERT_TRUE(parse_graph_text(text, "r.yaml", &g, &err)) << err << text;
      ref::WeightSet w;
      ASSERT_TRUE(ref::load_weights(g, "", &w, &err)) << err;
      std::vector<std::vector<float>> f1, f2;
      if (std::string(dtype) == "float32") {
        const std::vector<float> x = ref::synthetic_input_real(g, seed);
        ASSERT_TRUE(ref::run_float_real(g, w, x, &f1, &err)) << err << text;
        ASSERT_TRUE(ref::run_float_real(g, w, x, &f2, &err)) << err;
      } else {
        const std::vector<int16_t> x = ref::synthetic_input(g, seed);
        ref::RefResult a, b;
        ASSERT_TRUE(ref::run_reference(g, w, x, &a, &err)) << err << text;
        ASSERT_TRUE(ref::run_reference(g, w, x, &b, &err)) << err;
        EXPECT_EQ(a.outputs, b.outputs);
        for (size_t i = 0; i < g.nodes.size(); ++i)
          ASSERT_EQ(int64_t(a.outputs[i].size()), g.tensor(g.nodes[i].output)->shape.elems());
        ASSERT_TRUE(ref::run_float(g, w, x, &f1, &err)) << err;
        f2 = f1;
      }
      EXPECT_EQ(f1, f2);
      for (size_t i = 0; i < g.nodes.size(); ++i) {
        ASSERT_EQ(int64_t(f1[i].size()), g.tensor(g.nodes[i].output)->shape.elems()) << text;
        for (float v : f1[i]) ASSERT_TRUE(std::isfinite(v)) << text;
      }
    }
}

}  // namespace
}  // namespace at
