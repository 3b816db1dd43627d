// Cluster control (boot addresses, fetch enable) and the cluster timer.
#include <gtest/gtest.h>

#include "address_map.h"
#include "cluster_ctrl.h"
#include "fake_host.h"
#include "timer.h"

namespace {

using namespace gap8emu;
using ClusterCtrlTest = emutest::DeviceTest<ClusterCtrl>;

TEST_F(ClusterCtrlTest, FetchEnableStartsCoresAtTheirBootAddress) {
  Access a = h.at(kFc, 100);
  EXPECT_EQ(d.write(a, 0, kReg_CL_CTRL_BOOT_ADDR0 + 4 * 2, 0x1C000800), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, kReg_CL_CTRL_FETCH_ENABLE, 0x5), Acc::kOk);
  ASSERT_EQ(h.started.size(), 2u);
  EXPECT_EQ(h.started[0].who, 0);
  EXPECT_EQ(h.started[0].tick, 100u);
  EXPECT_EQ(h.started[1].who, 2);
  EXPECT_EQ(h.started[1].value, 0x1C000800u);
  uint32_t v = 0;
  EXPECT_EQ(d.read(a, 0, kReg_CL_CTRL_FETCH_ENABLE, &v), Acc::kOk);
  EXPECT_EQ(v, 0x5u);
  EXPECT_EQ(d.write(a, 0, 0x100, 7), Acc::kOk);  // other words keep their value
  EXPECT_EQ(d.read(a, 0, 0x100, &v), Acc::kOk);
  EXPECT_EQ(v, 7u);
}

TEST(Timer, CountsClusterCyclesWhileEnabled) {
  emutest::FakeHost h;
  h.clocks.cl_period = 2;
  Timer d(h.env());
  uint32_t v = 0;
  Access a = h.at(0, 10);
  EXPECT_EQ(d.write(a, 0, kReg_CL_TIMER_CFG, 1), Acc::kOk);  // enable at tick 10
  Access a2 = h.at(0, 30);
  EXPECT_EQ(d.read(a2, 0, kReg_CL_TIMER_CNT_LO, &v), Acc::kOk);
  EXPECT_EQ(v, 10u);                                          // 20 ticks = 10 cluster cycles
  EXPECT_EQ(d.write(a2, 0, kReg_CL_TIMER_CFG, 0), Acc::kOk);  // stop: the count is held
  Access a3 = h.at(0, 50);
  EXPECT_EQ(d.read(a3, 0, kReg_CL_TIMER_CNT_LO, &v), Acc::kOk);
  EXPECT_EQ(v, 10u);
  EXPECT_EQ(d.write(a3, 0, kReg_CL_TIMER_CFG, 3), Acc::kOk);  // reset and enable
  EXPECT_EQ(d.read(a3, 0, kReg_CL_TIMER_CFG, &v), Acc::kOk);
  EXPECT_EQ(v, 1u);
  EXPECT_EQ(d.read(a3, 0, kReg_CL_TIMER_CNT_HI, &v), Acc::kOk);
  EXPECT_EQ(v, 0u);
}

TEST(Timer, FcTimerCompareWakesTheFc) {
  // The FC's timer (FC cycles): compare value 100, compare event and restart enabled at tick
  // 30; the count reaches 100 after 100 FC cycles, then again 100 later.
  emutest::FakeHost h;
  h.clocks.fc_period = 3;
  std::unique_ptr<Device> d = make_fc_timer(h.env());
  Access a = h.at(kFc, 30);
  EXPECT_EQ(d->write(a, 0, 0x10, 100), Acc::kOk);
  EXPECT_EQ(d->write(a, 0, kReg_CL_TIMER_CFG, 1 | 2 | 4 | 16), Acc::kOk);
  ASSERT_FALSE(h.posted.empty());
  EXPECT_EQ(h.posted.back().tick, 30u + 100u * 3u);
  emutest::FakeHost::Posted first = h.posted.back();
  h.posted.clear();
  first.dev->complete(first.tag);  // the compare: an FC event, and the next one posted
  ASSERT_EQ(h.raised.size(), 1u);
  EXPECT_EQ(h.raised[0].who, -1);
  EXPECT_EQ(h.raised[0].tick, 330u);
  EXPECT_EQ(h.raised[0].value, kFcEvTimer);
  ASSERT_EQ(h.posted.size(), 1u);
  EXPECT_EQ(h.posted[0].tick, 630u);
  // Writing the config again makes the pending compare stale.
  Access b = h.at(kFc, 400);
  EXPECT_EQ(d->write(b, 0, kReg_CL_TIMER_CFG, 0), Acc::kOk);
  h.run_events();
  EXPECT_EQ(h.raised.size(), 1u);
}

}  // namespace
