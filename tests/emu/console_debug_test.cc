// The console and exit register, and the debug device's region markers and stack limit.
#include <gtest/gtest.h>

#include "address_map.h"
#include "console_exit.h"
#include "debug_device.h"
#include "fake_host.h"

namespace {

using namespace gap8emu;
using ConsoleExitTest = emutest::DeviceTest<ConsoleExit>;
using DebugDeviceTest = emutest::DeviceTest<DebugDevice>;

TEST_F(ConsoleExitTest, LinesPerStreamAndTheExitRegister) {
  Access a = h.at(kFc, 1);
  for (char ch : std::string("hi")) EXPECT_EQ(d.write(a, 0, 8, uint32_t(ch)), Acc::kOk);
  for (char ch : std::string("ok\n")) EXPECT_EQ(d.write(a, 0, 0, uint32_t(ch)), Acc::kOk);
  EXPECT_EQ(d.text(), "ok\n");  // stream 1's line is still open
  d.flush();
  EXPECT_EQ(d.text(), "ok\nhi");
  uint32_t v = 0;
  EXPECT_EQ(d.read(a, kConsoleViewSocCtrl, kReg_SOC_CTRL_INFO, &v), Acc::kOk);
  EXPECT_EQ(v, (8u << 16) | 1);
  EXPECT_EQ(d.write(a, kConsoleViewSocCtrl, kReg_SOC_CTRL_EXIT, 3), Acc::kOk);  // no bit 31
  EXPECT_EQ(h.exit_status, -1);
  EXPECT_EQ(d.write(a, kConsoleViewSocCtrl, kReg_SOC_CTRL_EXIT, 0x80000005u), Acc::kOk);
  EXPECT_EQ(h.exit_status, 5);
}

TEST_F(DebugDeviceTest, RegionFromBeginToEnd) {
  std::memcpy(h.l2.mem.data() + 0x20, "conv", 5);
  Access a = h.at(kFc, 100);
  EXPECT_EQ(d.write(a, 0, kReg_DEBUG_REGION_NAME, 0x1C000020), Acc::kOk);
  EXPECT_EQ(d.write(a, 0, kReg_DEBUG_REGION_BEGIN, 7), Acc::kOk);
  Access a2 = h.at(kFc, 300);
  EXPECT_EQ(d.write(a2, 0, kReg_DEBUG_REGION_END, 7), Acc::kOk);
  const std::vector<RegionStats> r = emutest::stats_of(d).regions;
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].name, "conv");
  EXPECT_EQ(r[0].count, 1u);
  EXPECT_EQ(r[0].fc_cycles, 199u);  // from after the begin store to before the end store
  uint32_t v = 0;
  EXPECT_EQ(d.read(a2, 0, 0, &v), Acc::kNoReg);  // write-only
  EXPECT_EQ(d.write(a2, 0, kReg_DEBUG_STACK_LIMIT, 0x1C001000), Acc::kOk);
  EXPECT_EQ(h.cores[kFc].stack_limit, 0x1C001000u);
}

}  // namespace
