// The uDMA HyperBus channels: an RX transfer from the HyperRAM image into L2, the channel
// status bits, the checks of the external side.
#include <gtest/gtest.h>

#include "address_map.h"
#include "fake_host.h"
#include "udma.h"

namespace {

using namespace gap8emu;
using UdmaTest = emutest::DeviceTest<Udma>;

constexpr uint32_t kOff(uint32_t reg) {
  return reg;
}

TEST(Udma, RxTransferCopiesFromTheHyperRam) {
  emutest::FakeHost h;
  h.cfg.l3_data = {1, 2, 3, 4, 5, 6, 7, 8};
  Udma u(h.env());
  std::string err;
  ASSERT_TRUE(u.open(&err)) << err;
  Access a = h.at(kFc, 100);
  EXPECT_EQ(u.write(a, 0, kOff(kReg_UDMA_HYPER_EXT_ADDR), 2), Acc::kOk);
  EXPECT_EQ(u.write(a, 0, kOff(kReg_UDMA_HYPER_RX_ADDR), 0x1C000010), Acc::kOk);
  EXPECT_EQ(u.write(a, 0, kOff(kReg_UDMA_HYPER_RX_SIZE), 4), Acc::kOk);
  EXPECT_EQ(u.write(a, 0, kOff(kReg_UDMA_HYPER_RX_CFG), 0x10), Acc::kOk);
  uint32_t v = 0;
  EXPECT_EQ(u.read(a, 0, kOff(kReg_UDMA_HYPER_RX_CFG), &v), Acc::kOk);
  EXPECT_EQ(v & 0x30u, 0x10u);  // one transfer on the channel
  ASSERT_EQ(h.posted.size(), 1u);
  h.run_events();
  EXPECT_EQ(h.l2.mem[0x10], 3);
  EXPECT_EQ(h.l2.mem[0x13], 6);
  EXPECT_EQ(emutest::stats_of(u).udma_transfers, 1u);
}

TEST_F(UdmaTest, OutsideTheHyperRamIsADeviceError) {
  std::string err;
  ASSERT_TRUE(d.open(&err));
  Access a = h.at(kFc, 1);
  EXPECT_EQ(d.write(a, 0, kOff(kReg_UDMA_HYPER_EXT_ADDR), kL3Size - 2), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, kOff(kReg_UDMA_HYPER_RX_ADDR), 0x1C000000), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, kOff(kReg_UDMA_HYPER_RX_SIZE), 4), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, kOff(kReg_UDMA_HYPER_RX_CFG), 0x10), Acc::kFault);
  ASSERT_EQ(h.faults.size(), 1u);
  EXPECT_NE(h.faults[0].find("outside the 8 MB HyperRAM"), std::string::npos);
}

TEST(Udma, ImageLargerThanTheHyperRamIsRejected) {
  emutest::FakeHost h;
  h.cfg.l3_data.resize(kL3Size + 1);
  Udma u(h.env());
  std::string err;
  EXPECT_FALSE(u.open(&err));
  EXPECT_EQ(err, "L3 image larger than the 8 MB HyperRAM");
}

TEST_F(UdmaTest, OtherWordsAreKept) {
  Access a = h.at(kFc, 1);
  uint32_t v = 0;
  EXPECT_EQ(d.write(a, 0, kOff(kReg_UDMA_CLOCK_GATING), 8), Acc::kOk);
  EXPECT_EQ(d.read(a, 0, kOff(kReg_UDMA_CLOCK_GATING), &v), Acc::kOk);
  EXPECT_EQ(v, 8u);
}

}  // namespace
