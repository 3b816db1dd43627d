// The instruction-cache model alone (icache.h): hits and misses, the one refill port, a
// refill in flight serving another core, round-robin replacement, flush, the disabled
// cache, and the control block's registers.
#include <gtest/gtest.h>

#include "address_map.h"
#include "fake_host.h"
#include "icache.h"

namespace {

using namespace gap8emu;
constexpr uint32_t kR = 20;  // refill cycles (core.h: 16 + 3 + 1)
constexpr uint32_t kBase = 0x1C000000;

TEST(Icache, MissThenHitAndOneRefillAtATime) {
  Icache ic(64, kR);
  ic.set_enabled(true);
  EXPECT_EQ(ic.fetch(0, kBase, 100), kR);  // cold: a refill
  EXPECT_EQ(ic.fetch(0, kBase + 12, 120), 0u);
  EXPECT_TRUE(ic.hit(kBase + 4, 120));
  EXPECT_EQ(ic.refills(0), 1u);
  // Two cores miss different lines in the same cycle: the second refill waits for the port.
  EXPECT_EQ(ic.fetch(1, kBase + 0x100, 200), kR);
  EXPECT_EQ(ic.fetch(2, kBase + 0x200, 200), 2 * kR);
  // A third core wants the line being refilled for core 2: it waits for that refill only.
  EXPECT_EQ(ic.probe(kBase + 0x200, 210), 2 * kR - 10);
  EXPECT_FALSE(ic.hit(kBase + 0x200, 210));
  EXPECT_EQ(ic.fetch(3, kBase + 0x200, 210), 2 * kR - 10);
  EXPECT_EQ(ic.refills(3), 0u);
  // Meanwhile a core that hits goes on.
  EXPECT_EQ(ic.fetch(4, kBase, 210), 0u);
}

TEST(Icache, RoundRobinInASetAndFlush) {
  Icache ic(64, kR);
  ic.set_enabled(true);
  const uint32_t way = 64 * kIcacheLine;  // the next line of the same set
  uint64_t t = 0;
  for (uint32_t i = 0; i < 4; ++i) EXPECT_EQ(ic.fetch(0, kBase + i * way, t += 100), kR);
  for (uint32_t i = 0; i < 4; ++i) EXPECT_EQ(ic.fetch(0, kBase + i * way, t += 100), 0u);
  // A fifth line takes the first way, whatever the hits since.
  EXPECT_EQ(ic.fetch(0, kBase + 4 * way, t += 100), kR);
  EXPECT_EQ(ic.fetch(0, kBase + 1 * way, t += 100), 0u);
  EXPECT_EQ(ic.fetch(0, kBase, t += 100), kR);  // evicted, and takes the second way
  EXPECT_EQ(ic.fetch(0, kBase + 1 * way, t += 100), kR);
  const uint64_t e = ic.epoch();
  ic.flush_line(kBase + 4 * way);
  EXPECT_NE(ic.epoch(), e);
  EXPECT_EQ(ic.probe(kBase + 4 * way, t += 100), kR);
  EXPECT_EQ(ic.probe(kBase, t), 0u);
  ic.flush();
  EXPECT_EQ(ic.probe(kBase, t), kR);
}

TEST(Icache, DisabledKeepsNothing) {
  Icache ic(16, 10);
  EXPECT_EQ(ic.fetch(8, kBase, 0), 10u);
  EXPECT_EQ(ic.fetch(8, kBase, 10), 10u);  // not kept
  EXPECT_EQ(ic.refills(8), 2u);
  ic.set_enabled(true);
  EXPECT_EQ(ic.fetch(8, kBase, 20), 10u);
  EXPECT_EQ(ic.fetch(8, kBase, 30), 0u);
  ic.set_enabled(false);  // disabling empties it
  ic.set_enabled(true);
  EXPECT_EQ(ic.fetch(8, kBase, 40), 10u);
}

using IcacheCtrlTest = emutest::DeviceTest<IcacheCtrl>;

TEST_F(IcacheCtrlTest, EnableFlushAndOtherWords) {
  Access a = h.at(0, 1);
  uint32_t v = 1;
  EXPECT_EQ(d.read(a, 0, kReg_CL_ICACHE_ENABLE, &v), Acc::kOk);
  EXPECT_EQ(v, 0u);  // off at reset
  EXPECT_FALSE(d.cluster().enabled());
  EXPECT_TRUE(d.fc().enabled());  // the FC's is on from reset
  EXPECT_EQ(d.write(a, 0, kReg_CL_ICACHE_ENABLE, 0xffffffffu), Acc::kOk);
  EXPECT_TRUE(d.cluster().enabled());
  EXPECT_EQ(d.read(a, 0, kReg_CL_ICACHE_ENABLE, &v), Acc::kOk);
  EXPECT_EQ(v, 0xffffffffu);
  EXPECT_EQ(d.cluster().fetch(0, kBase, 0), h.tm.icache_refill_cl);
  EXPECT_EQ(d.cluster().fetch(0, kBase, 100), 0u);
  EXPECT_EQ(d.write(a, 0, kReg_CL_ICACHE_FLUSH_LINE, kBase + 8), Acc::kOk);
  EXPECT_EQ(d.cluster().probe(kBase, 200), h.tm.icache_refill_cl);
  EXPECT_EQ(d.cluster().fetch(0, kBase, 200), h.tm.icache_refill_cl);
  EXPECT_EQ(d.write(a, 0, kReg_CL_ICACHE_FLUSH, 1), Acc::kOk);
  EXPECT_EQ(d.cluster().probe(kBase, 300), h.tm.icache_refill_cl);
  EXPECT_EQ(d.write(a, 0, 0x20, 7), Acc::kOk);  // unmodelled words are kept
  EXPECT_EQ(d.read(a, 0, 0x20, &v), Acc::kOk);
  EXPECT_EQ(v, 7u);
  EXPECT_EQ(h.tm.icache_refill_cl, 20u);
  EXPECT_EQ(h.tm.icache_refill_fc, 10u);
}

}  // namespace
