// The cluster DMA: transfer ids, a 1D command, completion in simulated time with the copy
// and the event, validation of the external side.
#include <gtest/gtest.h>

#include "cluster_dma.h"
#include "fake_host.h"

namespace {

using namespace gap8emu;
using ClusterDmaTest = emutest::DeviceTest<ClusterDma>;

TEST_F(ClusterDmaTest, OneDimensionalTransferCopiesAndRaisesTheCoreEvent) {
  for (int i = 0; i < 64; ++i) h.l2.mem[0x100 + i] = static_cast<uint8_t>(i);
  uint32_t tid = 99;
  Access a = h.at(2, 10);
  EXPECT_EQ(d.read(a, 0, 0x0, &tid), Acc::kOk);
  EXPECT_EQ(tid, 0u);
  // v6 command: 64 bytes, to L1, event.
  EXPECT_EQ(d.write(a, 0, 0x0, 64 | (1u << 16) | (1u << 19)), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, 0x0, 0x10000040), Acc::kOk);  // L1 address
  EXPECT_EQ(d.write(a, 0, 0x0, 0x1C000100), Acc::kOk);  // L2 address: issues
  ASSERT_EQ(h.posted.size(), 1u);
  // set-up 46.57 cycles, then 64 B at 8.145 B/cycle, each rounded to a tick (1 per cycle here)
  EXPECT_EQ(h.posted[0].tick, 10u + 47 + 8);
  uint32_t status = 0;
  EXPECT_EQ(d.read(a, 0, 0x4, &status), Acc::kOk);
  EXPECT_EQ(status & 1u, 1u);  // transfer 0 busy
  h.run_events();
  EXPECT_EQ(h.l1.mem[0x40 + 63], 63);
  ASSERT_EQ(h.raised.size(), 1u);
  EXPECT_EQ(h.raised[0].who, 1 << 2);
  EXPECT_EQ(h.raised[0].value, 1u << 8);
  EXPECT_EQ(emutest::stats_of(d).dma_bytes, 64u);
}

TEST_F(ClusterDmaTest, ExternalSideOutsideMemoryIsADeviceError) {
  Access a = h.at(0, 1);
  EXPECT_EQ(d.write(a, 0, 0x0, 16 | (1u << 16)), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, 0x0, 0x10000000), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, 0x0, 0x10000000), Acc::kFault);  // L1 is not an external side
  ASSERT_EQ(h.faults.size(), 1u);
  EXPECT_NE(h.faults[0].find("external side outside L2/FC memory"), std::string::npos);
}

TEST_F(ClusterDmaTest, TheFcCannotProgramIt) {
  Access a = h.at(kFc, 1);
  EXPECT_EQ(d.write(a, kDmaViewShared, 0x0, 16), Acc::kFault);
  EXPECT_EQ(d.write(a, kDmaViewShared, 0x8, 16), Acc::kNoReg);
}

}  // namespace
