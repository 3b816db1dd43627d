// The memory devices: L2, L1 TCDM (banks, test-and-set view) and the FC TCDM, each as the
// address table places it and with the latencies of Timing.
#include <gtest/gtest.h>

#include "address_map.h"
#include "fake_host.h"
#include "fc_tcdm.h"
#include "l1_tcdm.h"
#include "l2.h"

namespace {

using namespace gap8emu;

TEST(L2Memory, SizeBaseAndLatencies) {
  emutest::FakeHost h;
  L2Memory m(h.env());
  EXPECT_EQ(m.region().base, 0x1C000000u);
  EXPECT_EQ(m.region().size, 512u * 1024);
  EXPECT_EQ(m.latency(true), h.tm.fc_l2);
  EXPECT_EQ(m.latency(false), h.tm.cl_l2);
  EXPECT_FALSE(m.banked(false));
  EXPECT_EQ(m.region().mem[100], 0);  // zero-filled
}

TEST(FcTcdm, OneCycleFromTheFcL2LatencyFromTheCluster) {
  emutest::FakeHost h;
  FcTcdm m(h.env());
  EXPECT_EQ(m.region().base, 0x1B000000u);
  EXPECT_EQ(m.region().size, 16u * 1024);
  EXPECT_EQ(m.latency(true), 1u);
  EXPECT_EQ(m.latency(false), h.tm.cl_l2);
}

TEST(L1Tcdm, WordInterleavedBanks) {
  EXPECT_EQ(L1Tcdm::bank_of(0x10000000), 0u);
  EXPECT_EQ(L1Tcdm::bank_of(0x10000004), 1u);
  EXPECT_EQ(L1Tcdm::bank_of(0x1000003C), 15u);
  EXPECT_EQ(L1Tcdm::bank_of(0x10000040), 0u);
}

TEST(L1Tcdm, OneAccessPerBankAndCycle) {
  emutest::FakeHost h;
  L1Tcdm m(h.env());
  EXPECT_TRUE(m.banked(false));
  EXPECT_FALSE(m.banked(true));
  EXPECT_EQ(m.latency(true), h.tm.fc_l1);
  EXPECT_EQ(m.bank_wait(3, 10), 0u);  // free
  EXPECT_EQ(m.bank_wait(3, 10), 1u);  // the second request that cycle waits one
  EXPECT_EQ(m.bank_wait(3, 10), 2u);
  EXPECT_EQ(m.bank_wait(4, 10), 0u);  // another bank
  EXPECT_EQ(m.bank_wait(3, 20), 0u);  // later
}

}  // namespace
