// DroNet end to end on the release's data: graph statistics, the 18 per-layer checksums of
// frame_22 (per_input_channel), its int32-mode outputs, and the outputs of HiMax frame_1.
#include <gtest/gtest.h>

#include <fstream>

#include "front/parse.h"
#include "front/stats.h"
#include "ref/executor.h"
#include "ref/input.h"
#include "ref/weights.h"

namespace at {
namespace {

const std::string kGraph = std::string(AT_GRAPHS_DIR) + "/dronet.yaml";
const std::string kRelease = std::string(AT_SHARED_DIR) + "/pulp-dronet-v1";

bool exists(const std::string& p) {
  return std::ifstream(p).good();
}

Graph dronet() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(kGraph, &g, &err)) << err;
  return g;
}

TEST(Dronet, Totals) {
  const Graph g = dronet();
  ASSERT_EQ(g.nodes.size(), 18u);
  const GraphStats s = graph_stats(g);
  EXPECT_EQ(s.conv_macs, 41090560);
  EXPECT_EQ(s.macs, 41103104);
  EXPECT_EQ(s.params, 320226);
  EXPECT_EQ(s.weight_bytes, 640452);
  EXPECT_EQ(g.nodes[0].shift, 9);
  EXPECT_EQ(g.nodes[4].shift, 7);
  EXPECT_EQ(to_string(g.tensor("conv1")->shape), "32x50x50");
  EXPECT_EQ(to_string(g.tensor("add3")->shape), "128x7x7");
  EXPECT_EQ(g.outputs, (std::vector<std::string>{"steering", "collision"}));
}

struct RunOut {
  ref::RefResult r;
  bool ok = false;
};

RunOut run(const Graph& g, const std::string& frame) {
  RunOut out;
  ref::WeightSet w;
  std::vector<int16_t> in;
  std::string err;
  EXPECT_TRUE(ref::load_weights(g, kRelease + "/weights", &w, &err)) << err;
  EXPECT_TRUE(ref::load_input(g, frame, &in, &err)) << err;
  EXPECT_TRUE(ref::run_reference(g, w, in, &out.r, &err)) << err;
  out.ok = err.empty();
  return out;
}

TEST(Dronet, Frame22Checksums) {
  if (!exists(kRelease + "/frame_22.pgm"))
    GTEST_SKIP() << "PULP-DroNet v1 release data not found in " << kRelease;
  const RunOut x = run(dronet(), kRelease + "/frame_22.pgm");
  ASSERT_TRUE(x.ok);
  const std::vector<uint32_t> want = {
      3583346007, 33640519,  3054757, 969723858, 733574305, 961234035, 5702624, 800684, 568751660,
      536587146,  562176438, 2426322, 310799,    400248723, 382744684, 34510,   193,    59518};
  EXPECT_EQ(x.r.checksums, want);
  EXPECT_EQ(x.r.outputs[16], std::vector<int16_t>{193});
  EXPECT_EQ(x.r.outputs[17], std::vector<int16_t>{-6018});
}

TEST(Dronet, Frame22Int32Mode) {
  if (!exists(kRelease + "/frame_22.pgm"))
    GTEST_SKIP() << "PULP-DroNet v1 release data not found in " << kRelease;
  const RunOut x = run(with_mode(dronet(), Mode::kInt32), kRelease + "/frame_22.pgm");
  ASSERT_TRUE(x.ok);
  EXPECT_EQ(x.r.outputs[16], std::vector<int16_t>{192});
  EXPECT_EQ(x.r.outputs[17], std::vector<int16_t>{-6028});
}

TEST(Dronet, HimaxFrame1) {
  const std::string frame = std::string(AT_SHARED_DIR) + "/himax-dev/test_2/frame_1.pgm";
  if (!exists(frame) || !exists(kRelease + "/weights/weights_conv2d_1.hex"))
    GTEST_SKIP() << "HiMax frame or release weights not found under " << AT_SHARED_DIR;
  const RunOut x = run(dronet(), frame);
  ASSERT_TRUE(x.ok);
  EXPECT_EQ(x.r.outputs[16], std::vector<int16_t>{134});
  EXPECT_EQ(x.r.outputs[17], std::vector<int16_t>{-23937});
}

}  // namespace
}  // namespace at
