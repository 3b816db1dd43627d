// Weights (files, synthetic, sizes, checksums) and inputs (PGM crop, raw tensors, synthetic).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "front/parse.h"
#include "ref/input.h"
#include "ref/ops.h"
#include "ref/weights.h"

namespace at {
namespace {

namespace fs = std::filesystem;
using V = std::vector<int16_t>;

class Files : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("at_weights_test_" + std::to_string(getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
  }
  Graph parse(const std::string& text) {
    Graph g;
    std::string err;
    EXPECT_TRUE(parse_graph_text(text, "g.yaml", &g, &err)) << err;
    return g;
  }
  std::string d() const { return dir_.string(); }
  fs::path dir_;
};

const char* kConv = R"(name: t
input: {name: x, shape: [1, 2, 2], frac: 8}
nodes:
  - name: c
    inputs: [x]
    output: {name: y, frac: 8}
    prologue: [set_bias]
    body: [conv: {k: 1, out: 2}]
    weights: {file: w.bin, frac: 8}
    bias: {file: b.bin, frac: 8, sum: 65537}
)";

TEST(Synthetic, SplitMix64IsPinned) {
  // SplitMix64 from seed 0 starts 0xe220a8397b1dcdaf; values = lo + next() mod (hi-lo+1).
  EXPECT_EQ(ref::synthetic_values(0, 0, 255, 6), V({175, 244, 79, 236, 155, 234}));
  EXPECT_EQ(ref::synthetic_values(1, -256, 255, 6), V({-63, -153, 94, 11, 185, -128}));
  EXPECT_EQ(ref::synthetic_values(7, -32768, 32767, 1000),
            ref::synthetic_values(7, -32768, 32767, 1000));
  for (int16_t v : ref::synthetic_values(9, -3, 2, 1000)) {
    EXPECT_GE(v, -3);
    EXPECT_LE(v, 2);
  }
}

TEST_F(Files, LoadsLittleEndianFilesAndChecksSums) {
  write("w.bin", std::string("\x01\x00\xff\xff", 4));  // 1, -1
  write("b.bin", std::string("\x02\x00\xff\xff", 4));  // 2, -1: sum 2 + 65535 = 65537
  const Graph g = parse(kConv);
  ref::WeightSet w;
  std::string err;
  ASSERT_TRUE(ref::load_weights(g, d(), &w, &err)) << err;
  EXPECT_EQ(w.nodes[0].weights, V({1, -1}));
  EXPECT_EQ(w.nodes[0].bias, V({2, -1}));
}

TEST_F(Files, WrongSizeNamesFileExpectedAndActualBytes) {
  write("w.bin", std::string("\x01\x00\xff\xff\x00\x00", 6));
  const Graph g = parse(kConv);
  ref::WeightSet w;
  std::string err;
  EXPECT_FALSE(ref::load_weights(g, d(), &w, &err));
  EXPECT_EQ(err,
            "g.yaml:9:21: error: " + d() + "/w.bin: expected 4 bytes (2 int16), the file has 6\n");
}

TEST_F(Files, MissingFileAndChecksumMismatch) {
  const Graph g = parse(kConv);
  ref::WeightSet w;
  std::string err;
  EXPECT_FALSE(ref::load_weights(g, d(), &w, &err));
  EXPECT_EQ(err, "g.yaml:9:21: error: cannot open weights file " + d() + "/w.bin\n");
  write("w.bin", std::string("\x01\x00\xff\xff", 4));
  write("b.bin", std::string("\x03\x00\xff\xff", 4));
  EXPECT_FALSE(ref::load_weights(g, d(), &w, &err));
  EXPECT_EQ(err, "g.yaml:10:18: error: b.bin: checksum 65538 differs from the graph's 65537\n");
}

const char* kFrame = R"(name: t
input:
  name: x
  shape: [1, 2, 3]
  frac: 8
  frame: {width: 4, height: 3, x: 1, y: 1}
nodes:
  - {name: r, inputs: [x], output: y, body: [relu]}
)";

TEST_F(Files, PgmIsCroppedAsTheGraphSays) {
  // 4x3 frame, pixels 10*row + col; crop 3x2 at (1, 1).
  std::string pgm = "P5\n# a comment\n4 3\n255\n";
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) pgm += char(10 * y + x);
  write("f.pgm", pgm);
  const Graph g = parse(kFrame);
  V in;
  std::string err;
  ASSERT_TRUE(ref::load_input(g, d() + "/f.pgm", &in, &err)) << err;
  EXPECT_EQ(in, V({11, 12, 13, 21, 22, 23}));
}

TEST_F(Files, PgmOfTheWrongSizeOrNotPgm) {
  write("f.pgm", "P5 5 3 255\n" + std::string(15, '\0'));
  write("raw.bin", std::string(12, '\0'));
  const Graph g = parse(kFrame);
  V in;
  std::string err;
  EXPECT_FALSE(ref::load_input(g, d() + "/f.pgm", &in, &err));
  EXPECT_EQ(err, d() + "/f.pgm: error: the frame is 5x3, the graph's input expects 4x3\n");
  EXPECT_FALSE(ref::load_input(g, d() + "/raw.bin", &in, &err));
  EXPECT_EQ(err, d() + "/raw.bin: error: the graph reads a camera frame: expected a P5 PGM file\n");
  write("short.pgm", "P5 4 3 255\n" + std::string(5, '\0'));
  EXPECT_FALSE(ref::load_input(g, d() + "/short.pgm", &in, &err));
  EXPECT_EQ(err, d() + "/short.pgm: error: the PGM raster has 5 bytes, expected 12\n");
}

TEST_F(Files, PgmWithTrailingBytesOrPixelsAboveMaxval) {
  const Graph g = parse(kFrame);
  V in;
  std::string err;
  write("long.pgm", "P5 4 3 255\n" + std::string(13, '\0'));
  EXPECT_FALSE(ref::load_input(g, d() + "/long.pgm", &in, &err));
  EXPECT_EQ(err, d() + "/long.pgm: error: the PGM raster has 13 bytes, expected 12\n");
  write("max.pgm", "P5 4 3 200\n" + std::string(5, '\0') + char(201) + std::string(6, '\0'));
  EXPECT_FALSE(ref::load_input(g, d() + "/max.pgm", &in, &err));
  EXPECT_EQ(err, d() + "/max.pgm: error: PGM pixel 5 is 201, above maxval 200\n");
}

// Directories, FIFOs, devices and links to them are refused at once (no hang, no attempt to
// read an endless file), both as weights and as the input.
TEST_F(Files, NonRegularFilesAreRefused) {
  const Graph conv = parse(kConv);
  const Graph frame = parse(kFrame);
  fs::create_directory(dir_ / "w.bin");
  ASSERT_EQ(mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  fs::create_symlink("/dev/urandom", dir_ / "random");
  ref::WeightSet w;
  V in;
  std::string err;
  EXPECT_FALSE(ref::load_weights(conv, d(), &w, &err));
  EXPECT_EQ(err, "g.yaml:9:21: error: cannot open weights file " + d() +
                     "/w.bin: a directory, not a regular file\n");
  const std::pair<std::string, std::string> cases[] = {{d() + "/fifo", "a FIFO"},
                                                       {"/dev/zero", "a character device"},
                                                       {d() + "/random", "a character device"},
                                                       {d(), "a directory"}};
  for (const auto& [path, kind] : cases) {
    EXPECT_FALSE(ref::load_input(frame, path, &in, &err)) << path;
    EXPECT_EQ(err,
              path + ": error: cannot open the input file (" + kind + ", not a regular file)\n");
  }
}

TEST_F(Files, RawTensorInput) {
  const Graph g = parse(kConv);
  write("x.raw", std::string("\x01\x00\x02\x00\x03\x00\x00\x80", 8));
  V in;
  std::string err;
  ASSERT_TRUE(ref::load_input(g, d() + "/x.raw", &in, &err)) << err;
  EXPECT_EQ(in, V({1, 2, 3, -32768}));
  write("x.raw", std::string(6, '\0'));
  EXPECT_FALSE(ref::load_input(g, d() + "/x.raw", &in, &err));
  EXPECT_EQ(err, d() + "/x.raw: error: expected 8 bytes (1x2x2 int16), the file has 6\n");
}

TEST_F(Files, SyntheticInputRanges) {
  const Graph frame = parse(kFrame);
  for (int16_t v : ref::synthetic_input(frame, 4)) {
    EXPECT_GE(v, 0);
    EXPECT_LE(v, 255);
  }
  const Graph t = parse(kConv);  // frac 8: [-256, 255]
  const V x = ref::synthetic_input(t, 4);
  EXPECT_EQ(x.size(), 4u);
  for (int16_t v : x) {
    EXPECT_GE(v, -256);
    EXPECT_LE(v, 255);
  }
  EXPECT_EQ(x, ref::synthetic_input(t, 4));
  EXPECT_NE(x, ref::synthetic_input(t, 5));
}

}  // namespace
}  // namespace at
