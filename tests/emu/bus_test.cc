// The address table and the bus built from it: every row found where the table puts it,
// rows inside others taking precedence, platform rows, the gaps of the windows.
#include <gtest/gtest.h>

#include "address_map.h"
#include "bus.h"
#include "fake_host.h"

namespace {

using namespace gap8emu;

TEST(AddressMap, RowsInsideWindowsDoNotOverlapEachOther) {
  size_t n = 0;
  const Row* rows = map_rows(&n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const Row &a = rows[i], &b = rows[j];
      if (a.kind == RowKind::kWindow || b.kind == RowKind::kWindow) continue;
      if (!(a.platforms & b.platforms)) continue;
      const bool overlap = a.base < b.base + b.size && b.base < a.base + a.size;
      const bool nested = (a.base >= b.base && a.base + a.size <= b.base + b.size) ||
                          (b.base >= a.base && b.base + b.size <= a.base + a.size);
      EXPECT_TRUE(!overlap || nested) << a.name << " and " << b.name;
    }
  }
}

TEST(Bus, FindsEveryRowOfThePlatform) {
  emutest::FakeHost h;
  Bus bus;
  bus.build(h.env(), kPlatGap8);
  size_t n = 0;
  const Row* rows = map_rows(&n);
  for (size_t i = 0; i < n; ++i) {
    const Row& r = rows[i];
    const Segment* s = bus.find(r.base + r.size - 1);
    ASSERT_NE(s, nullptr) << r.name;
    if (!(r.platforms & kPlatGap8)) {
      EXPECT_NE(s->row, &r) << r.name;
      continue;
    }
    if (r.kind == RowKind::kWindow) continue;
    // The last word of a row is its own unless a smaller row covers it.
    EXPECT_TRUE(s->row == &r || s->row->size < r.size) << r.name;
  }
}

TEST(Bus, WindowsLatencyAndGaps) {
  emutest::FakeHost h;
  Bus bus;
  bus.build(h.env(), kPlatGap8);
  const Segment* s = bus.find(0x10201000);  // between the event unit and the I-cache
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->row, nullptr);
  EXPECT_EQ(std::string(s->window->name), "CL_PERIPH");
  EXPECT_EQ(bus.find(0x1A300000), nullptr);
  EXPECT_EQ(bus.find(0x1B000000)->mem, bus.device(DeviceId::kFcTcdm));
  Bus open;
  open.build(h.env(), kPlatPulpOpen);
  EXPECT_EQ(open.find(0x1B000000), nullptr);  // no FC TCDM on pulp-open
  EXPECT_EQ(std::string(open.find(0x1A10F000)->row->name), "CONSOLE_PULP_OPEN");
}

TEST(Bus, ClusterOnlyRows) {
  emutest::FakeHost h;
  Bus bus;
  bus.build(h.env(), kPlatGap8);
  const Segment* s = bus.find(0x10204000);
  EXPECT_TRUE(s->serves(&h.cores[0]));
  EXPECT_FALSE(s->serves(&h.cores[kFc]));
  EXPECT_EQ(bus.find(0x100)->mem, bus.device(DeviceId::kL1));  // own-cluster L1 alias
}

}  // namespace
