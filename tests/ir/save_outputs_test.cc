// The outputs as .npy files (ref/save_outputs.h): file names made safe, two outputs sharing
// a file refused before anything is written, shapes, float32 values and the raw integers
// in the tensor's type.
#include "ref/save_outputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <tuple>

#include "data/npy.h"
#include "front/parse.h"

namespace at {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const std::string d = testing::TempDir() + "/save_outputs_" + name;
  fs::remove_all(d);
  return d;
}

// A fixed16 graph with two outputs named o1 and o2: [3, 1, 1] and [2, 2, 3].
Graph two_outputs(const std::string& o1, const std::string& o2) {
  const std::string text =
      "name: t\ninput: {name: in, shape: [2, 2, 3], frac: 8}\n"
      "nodes:\n"
      "  - name: a\n    inputs: [in]\n    output: {name: \"" +
      o1 +
      "\", frac: 8}\n    body: [linear: {out: 3}]\n"
      "    weights: {synthetic: {seed: 1}, frac: 8}\n"
      "  - name: b\n    inputs: [in]\n    output: \"" +
      o2 + "\"\n    body: [relu]\n" + "outputs: [\"" + o1 + "\", \"" + o2 + "\"]\n";
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_text(text, "t.yaml", &g, &err)) << err << text;
  return g;
}

npy::Array read(const std::string& path) {
  npy::Array a;
  std::string err;
  EXPECT_TRUE(npy::read_file(path, &a, &err)) << err;
  return a;
}

TEST(SaveOutputs, FileStemKeepsSafeCharacters) {
  EXPECT_EQ(ref::file_stem("conv1.out-2_x"), "conv1.out-2_x");
  EXPECT_EQ(ref::file_stem("/../x"), "_.._x");
  EXPECT_EQ(ref::file_stem("a b:c\\d"), "a_b_c_d");
  EXPECT_EQ(ref::file_stem("\xc3\xa9"), "__");  // each byte of a UTF-8 letter
}

TEST(SaveOutputs, WritesRealAndRawValuesInOnnxShapes) {
  const Graph g = two_outputs("steer/out", "y");
  const std::string dir = temp_dir("fixed");
  const std::vector<int16_t> a = {-256, 1, 32767};
  std::vector<int16_t> b;
  for (int i = 0; i < 12; ++i) b.push_back(int16_t(i * 37 - 100));
  std::string err;
  ASSERT_TRUE(ref::save_outputs(
      g, dir,
      [&](const std::string& n) { return ref::fixed16_output(*g.tensor(n), n == "y" ? b : a); },
      &err))
      << err;
  const npy::Array ra = read(dir + "/steer_out.npy");
  EXPECT_EQ(ra.type, npy::Type::kFloat32);
  EXPECT_EQ(ra.shape, (std::vector<int64_t>{1, 3}));
  EXPECT_EQ(ra.f32(), (std::vector<float>{-1.f, 1 / 256.f, 32767 / 256.f}));
  const npy::Array qa = read(dir + "/steer_out.raw.npy");
  EXPECT_EQ(qa.type, npy::Type::kInt16);
  EXPECT_EQ(qa.i16(), a);
  const npy::Array rb = read(dir + "/y.npy");
  EXPECT_EQ(rb.shape, (std::vector<int64_t>{1, 2, 2, 3}));
  for (size_t i = 0; i < b.size(); ++i) EXPECT_EQ(rb.f32()[i], float(std::ldexp(b[i], -8)));
  EXPECT_EQ(read(dir + "/y.raw.npy").i16(), b);
}

TEST(SaveOutputs, TwoOutputsOfOneFileAreAnErrorAndNothingIsWritten) {
  for (const auto& [o1, o2, file] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"a/b", "a_b", "a_b.npy"}, {"x", "x.raw", "x.raw.npy"}, {"p q", "p:q", "p_q.npy"}}) {
    const Graph g = two_outputs(o1, o2);
    const std::string dir = temp_dir("clash");
    std::string err;
    EXPECT_FALSE(ref::save_outputs(
        g, dir,
        [&](const std::string& n) {
          return ref::fixed16_output(*g.tensor(n),
                                     std::vector<int16_t>(size_t(g.tensor(n)->shape.elems())));
        },
        &err));
    EXPECT_EQ(err, dir + "/" + file + ": error: the outputs '" + o1 + "' and '" + o2 +
                       "' would both be saved to this file (names are made file names by "
                       "keeping letters, digits, '-', '_' and '.')\n");
    EXPECT_FALSE(fs::exists(dir)) << o1 << " " << o2;
  }
}

TEST(SaveOutputs, Int8AndFloatTensors) {
  Graph g;
  std::string err;
  ASSERT_TRUE(
      parse_graph_text("name: q\ndtype: uint8\ninput: {name: x, shape: [2, 1, 1], "
                       "scale: 0.5}\nnodes:\n  - name: r\n    inputs: [x]\n"
                       "    output: y\n    body: [relu]\n",
                       "q.yaml", &g, &err))
      << err;
  const std::string dir = temp_dir("int8");
  ASSERT_TRUE(ref::save_outputs(
      g, dir,
      [](const std::string&) {
        return ref::OutputData{{0.5f, 127.5f}, {1, 255}};
      },
      &err))
      << err;
  EXPECT_EQ(read(dir + "/y.raw.npy").type, npy::Type::kUint8);
  EXPECT_EQ(read(dir + "/y.raw.npy").u8(), (std::vector<uint8_t>{1, 255}));
  EXPECT_EQ(read(dir + "/y.npy").f32(), (std::vector<float>{0.5f, 127.5f}));
  // A float32 graph has no raw file; a value count that is not the tensor's is an error.
  ASSERT_TRUE(
      parse_graph_text("name: f\ndtype: float32\ninput: {name: x, shape: [2, 1, 1]}\n"
                       "nodes:\n  - name: r\n    inputs: [x]\n    output: y\n"
                       "    body: [relu]\n",
                       "f.yaml", &g, &err))
      << err;
  const std::string fd = temp_dir("float");
  ASSERT_TRUE(ref::save_outputs(
      g, fd,
      [](const std::string&) {
        return ref::OutputData{{-1.f, 2.f}, {}};
      },
      &err))
      << err;
  EXPECT_EQ(read(fd + "/y.npy").f32(), (std::vector<float>{-1.f, 2.f}));
  EXPECT_FALSE(fs::exists(fd + "/y.raw.npy"));
  EXPECT_FALSE(ref::save_outputs(
      g, fd,
      [](const std::string&) {
        return ref::OutputData{{1.f}, {}};
      },
      &err));
  EXPECT_EQ(err, fd + ": error: output 'y' has 1 values, its tensor 2\n");
}

}  // namespace
}  // namespace at
