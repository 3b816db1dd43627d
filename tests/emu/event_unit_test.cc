// The event unit: masks and buffer, sleeping waits, barriers, mutexes, the dispatch FIFO
// and the global view that is not modelled.
#include <gtest/gtest.h>

#include "event_unit.h"
#include "fake_host.h"

namespace {

using namespace gap8emu;
using EventUnitTest = emutest::DeviceTest<EventUnit>;

TEST_F(EventUnitTest, WaitSleepsUntilAMaskedEventIsRaised) {
  uint32_t v = 0;
  Access a = h.at(1, 5);
  EXPECT_EQ(d.write(a, 0, 0x00, 1u << 8), Acc::kOk);  // mask: DMA event
  EXPECT_EQ(d.read(a, 0, 0x3C, &v), Acc::kSleep);     // wait and clear
  EXPECT_EQ(h.cores[1].state, CoreState::kSleeping);
  EXPECT_EQ(h.cores[1].wait_cause, kStallDmaWait);  // the mask names only DMA events
  d.raise(1u << 2, 1u << 8, 40);                    // another core: no wake
  EXPECT_TRUE(h.woken.empty());
  d.raise(1u << 1, 1u << 8, 50);
  ASSERT_EQ(h.woken.size(), 1u);
  EXPECT_EQ(h.woken[0].tick, 50u);
  EXPECT_EQ(h.woken[0].value, 1u << 8);
  EXPECT_EQ(d.read(a, 0, 0x1C, &v), Acc::kOk);  // buffer cleared by the waking read
  EXPECT_EQ(v, 0u);
}

TEST_F(EventUnitTest, BarrierReleasesWhenAllHaveArrived) {
  uint32_t v = 0;
  for (int i = 0; i < 2; ++i) {
    Access a = h.at(i, 1);
    EXPECT_EQ(d.write(a, 0, 0x00, 1u << 16), Acc::kOk);
  }
  Access a0 = h.at(0, 1);
  EXPECT_EQ(d.write(a0, 0, 0x200, 0x3), Acc::kOk);  // barrier 0: cores 0, 1
  EXPECT_EQ(d.write(a0, 0, 0x20C, 0x3), Acc::kOk);  // target
  EXPECT_EQ(d.read(a0, 0, 0x21C, &v), Acc::kSleep);
  Access a1 = h.at(1, 9);
  EXPECT_EQ(d.read(a1, 0, 0x21C, &v), Acc::kOk);  // the last one passes, after a wake-up
  EXPECT_EQ(h.cyc, 1u + h.tm.wake);
  ASSERT_EQ(h.woken.size(), 1u);
  EXPECT_EQ(h.woken[0].who, 0);
}

TEST_F(EventUnitTest, MutexHandsOverToTheWaitingCore) {
  uint32_t v = 1;
  Access a0 = h.at(0, 1), a3 = h.at(3, 1);
  EXPECT_EQ(d.read(a0, 0, 0xC0, &v), Acc::kOk);
  EXPECT_EQ(d.read(a3, 0, 0xC0, &v), Acc::kSleep);
  EXPECT_EQ(d.write(a0, 0, 0xC0, 0), Acc::kOk);  // unlock
  ASSERT_EQ(h.woken.size(), 1u);
  EXPECT_EQ(h.woken[0].who, 3);
}

TEST_F(EventUnitTest, DispatchFifoGivesEachTeamMemberTheValueOnce) {
  uint32_t v = 0;
  Access a0 = h.at(0, 1), a1 = h.at(1, 1);
  EXPECT_EQ(d.write(a0, 0, 0x84, 0x3), Acc::kOk);  // team: cores 0, 1
  EXPECT_EQ(d.write(a0, 0, 0x80, 42), Acc::kOk);   // core 0 pushes
  EXPECT_EQ(d.read(a1, 0, 0x80, &v), Acc::kOk);
  EXPECT_EQ(v, 42u);
  EXPECT_EQ(d.read(a1, 0, 0x80, &v), Acc::kSleep);  // nothing left for core 1
}

TEST_F(EventUnitTest, GlobalViewFaultsAndUnknownOffsetsAreNoRegister) {
  uint32_t v = 0;
  Access a = h.at(kFc, 1);
  EXPECT_EQ(d.read(a, kEuViewGlobal, 0x100, &v), Acc::kFault);
  ASSERT_EQ(h.faults.size(), 1u);
  EXPECT_NE(h.faults[0].find("global view (0x10200800) is not modelled"), std::string::npos);
  Access b = h.at(0, 1);
  EXPECT_EQ(d.read(b, 0, 0x500, &v), Acc::kNoReg);
}

TEST_F(EventUnitTest, GlobalViewSoftwareEventReachesTheMaskedCores) {
  Access a = h.at(kFc, 5);
  EXPECT_EQ(d.write(a, kEuViewGlobal, 0x100 + 4 * 3, 0x05), Acc::kOk);  // event 3 on cl0, cl2
  Access c0 = h.at(0, 6), c1 = h.at(1, 6), c2 = h.at(2, 6);
  uint32_t v = 0;
  EXPECT_EQ(d.read(c0, 0, 0x1C, &v), Acc::kOk);  // buffer
  EXPECT_EQ(v, 1u << 3);
  EXPECT_EQ(d.read(c1, 0, 0x1C, &v), Acc::kOk);
  EXPECT_EQ(v, 0u);
  EXPECT_EQ(d.read(c2, 0, 0x1C, &v), Acc::kOk);
  EXPECT_EQ(v, 1u << 3);
  EXPECT_TRUE(h.faults.empty());
}

}  // namespace
