// The per-layer table of `autotiler run`: its units follow the target (gap8-emu's FC cycles,
// the host program's nanoseconds), so a host figure never reads as GAP8 cycles.
#include <gtest/gtest.h>

#include "flow/run.h"

namespace at {
namespace {

RunResult one_layer(Target t) {
  RunResult r;
  r.target = t;
  LayerResult l;
  l.name = "conv1";
  l.kind = "conv";
  l.macs = 1000;
  l.cycles = 500;
  r.layers.push_back(l);
  r.total_cycles = 500;
  r.compute_cycles = 500;
  return r;
}

TEST(LayerTable, UnitsFollowTheTarget) {
  const std::string emu = layer_table(one_layer(Target::kEmu));
  EXPECT_NE(emu.find(" cycles  MAC/cyc "), std::string::npos) << emu;
  EXPECT_NE(emu.find("total: 500 cycles, 2.00 MAC/cycle\n"), std::string::npos) << emu;
  EXPECT_EQ(emu.find("ns"), std::string::npos) << emu;
  const std::string host = layer_table(one_layer(Target::kHost));
  EXPECT_EQ(host.rfind("host: times in nanoseconds of the host's clock (not GAP8 cycles, not "
                       "deterministic); predicted in GAP8 cycles\n",
                       0),
            0u)
      << host;
  EXPECT_NE(host.find(" ns   MAC/ns "), std::string::npos) << host;
  EXPECT_NE(host.find("total: 500 ns, 2.00 MAC/ns\n"), std::string::npos) << host;
  EXPECT_EQ(host.find("MAC/cyc"), std::string::npos) << host;
}

}  // namespace
}  // namespace at
