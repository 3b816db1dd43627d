// DroNet end to end on the release data (frame_22.pgm): the generated code reproduces the
// 18 per-layer checksums and the outputs of the release, on the host and on gap8-emu.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"

namespace at {
namespace {

const uint32_t kReleaseChecksums[18] = {3583346007u, 33640519u, 3054757u, 969723858u, 733574305u,
                                        961234035u,  5702624u,  800684u,  568751660u, 536587146u,
                                        562176438u,  2426322u,  310799u,  400248723u, 382744684u,
                                        34510u,      193u,      59518u};

bool have_data() {
  struct stat sb;
  return stat(AT_SHARED_DIR "/pulp-dronet-v1/weights", &sb) == 0 &&
         stat(AT_SHARED_DIR "/pulp-dronet-v1/frame_22.pgm", &sb) == 0;
}

void run_dronet(Target target) {
  if (!have_data()) GTEST_SKIP() << "../shared/pulp-dronet-v1 not found: DroNet data test skipped";
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/dronet.yaml", &g, &err)) << err;
  RunOptions o;
  o.target = target;
  o.weights_dir = AT_SHARED_DIR "/pulp-dronet-v1/weights";
  o.input_path = AT_SHARED_DIR "/pulp-dronet-v1/frame_22.pgm";
  o.compile.source_name = "graphs/dronet.yaml";
  RunResult r;
  ASSERT_TRUE(run_graph(g, o, &r, &err)) << err;
  ASSERT_EQ(r.layers.size(), 18u);
  for (size_t i = 0; i < 18; ++i) {
    EXPECT_EQ(r.layers[i].checksum, kReleaseChecksums[i]) << "layer " << i;
    EXPECT_TRUE(r.layers[i].match) << "layer " << i << " differs from the reference executor";
  }
  ASSERT_EQ(r.outputs.size(), 2u);
  EXPECT_EQ(r.outputs[0].name, "steering");
  EXPECT_EQ(r.outputs[0].values, std::vector<int16_t>{193});
  EXPECT_EQ(r.outputs[1].values, r.outputs[1].ref);
  EXPECT_TRUE(r.bit_exact);
  if (target == Target::kEmu) {
    EXPECT_GT(r.total_cycles, 0u);
    // Waits and forks are timed with the cluster timer: every layer forks, and waits at
    // least for its first tiles (a timer that does not count would print zeros).
    EXPECT_GT(r.dma_stall_cycles, 0u);
    for (const LayerResult& l : r.layers) {
      EXPECT_GT(l.compute, 0u) << l.name;
      EXPECT_GT(l.dma_stall, 0u) << l.name;
      EXPECT_LE(l.compute + l.dma_stall + l.l3_cycles, l.cycles) << l.name;
    }
    std::cout << layer_table(r);
  }
}

TEST(DroNet, ReleaseChecksumsOnTheHost) {
  run_dronet(Target::kHost);
}
TEST(DroNet, ReleaseChecksumsOnTheEmulator) {
  run_dronet(Target::kEmu);
}

}  // namespace
}  // namespace at
