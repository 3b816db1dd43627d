// The L3 image of a memory plan: parameters and input at the plan's offsets, little-endian,
// zero in the gaps, nothing past the end, nodes without parameters left out.
#include "memory/l3_image.h"

#include <gtest/gtest.h>

namespace at::mem {
namespace {

// Three nodes: the first with weights and bias, the second with none, the third with
// weights only; the input after them.
struct Fixture {
  Graph g;
  MemoryPlan mp;
  Fixture() {
    g.nodes.resize(3);
    mp.l3.resize(3);
    mp.l3[0] = {0, 4, 8, 2};
    mp.l3[2] = {16, 4, -1, 0};
    mp.l3_input_offset = 24;
    mp.l3_size = 28;
  }
};

TEST(L3Image, ParametersAndInputAtTheirOffsets) {
  Fixture f;
  const std::vector<uint8_t> img =
      l3_image(f.g, f.mp, {{0x0102, -2}, {}, {7, 0x7fff}}, {{-32768}, {}, {}}, {0x1234, 5});
  const std::vector<uint8_t> want = {0x02, 0x01, 0xfe, 0xff, 0,    0,    0, 0, 0x00, 0x80,
                                     0,    0,    0,    0,    0,    0,    7, 0, 0xff, 0x7f,
                                     0,    0,    0,    0,    0x34, 0x12, 5, 0};
  EXPECT_EQ(img, want);
}

TEST(L3Image, NoInputAndTooLongValuesStopAtTheEnd) {
  Fixture f;
  f.mp.l3_size = 18;  // room for the third node's first weight only
  const std::vector<uint8_t> img = l3_image(f.g, f.mp, {{1}, {}, {3, 4}}, {}, {});
  ASSERT_EQ(img.size(), 18u);
  EXPECT_EQ(img[0], 1);
  EXPECT_EQ(img[16], 3);
  EXPECT_EQ(img[17], 0);
  EXPECT_EQ(l3_image(f.g, f.mp, {}, {}, {}), std::vector<uint8_t>(18, 0));
}

}  // namespace
}  // namespace at::mem
