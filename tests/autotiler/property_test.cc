// Property test: random graphs through the whole flow, bit for bit against the reference
// executor (every layer's checksum and FNV-1a hash, every output value). The host runs
// AT_PROPERTY_HOST_CASES graphs, the emulator a fixed subset of AT_PROPERTY_EMU_CASES; graphs
// that fit no tiling under their random L1 budget are reported and replaced.
#include <gtest/gtest.h>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "random_graph.h"

namespace at {
namespace {

// Runs up to `want` random graphs starting at seed `first`; returns how many were checked.
int run_cases(Target target, uint32_t first, int want, int max_tries) {
  int done = 0, tries = 0, no_fit = 0;
  // Graphs checked that contain each kind of node kernel (the generator must reach them all).
  const char* const kinds[] = {"conv:",   "max_pool", "[relu]",     "[add]",
                               "linear:", "[concat]", "mode: int32"};
  constexpr int kKinds = int(sizeof kinds / sizeof kinds[0]);
  int with[kKinds] = {};
  for (uint32_t seed = first; done < want && tries < max_tries; ++seed, ++tries) {
    const test::RandomCase rc = test::random_case(seed);
    Graph g;
    std::string err;
    if (!parse_graph_text(rc.yaml, "random.yaml", &g, &err)) {
      ADD_FAILURE() << "seed " << seed << ": the generator wrote an invalid graph:\n"
                    << err << "\n"
                    << rc.yaml;
      continue;
    }
    RunOptions o;
    o.target = target;
    o.input_seed = seed;
    o.compile.tiling.l1_budget = rc.l1_budget;
    o.compile.tiling.cores = rc.cores;
    o.compile.source_name = "random.yaml";
    RunResult r;
    if (!run_graph(g, o, &r, &err)) {
      if (err.find("fits no tiling") != std::string::npos) {
        ++no_fit;
        continue;
      }
      ADD_FAILURE() << "seed " << seed << " (L1 " << rc.l1_budget << ", " << rc.cores
                    << " cores): " << err << "\n"
                    << rc.yaml;
      continue;
    }
    EXPECT_TRUE(r.bit_exact) << "seed " << seed << " (L1 " << rc.l1_budget << ", " << rc.cores
                             << " cores): " << r.mismatches << " mismatches\n"
                             << layer_table(r) << rc.yaml;
    ++done;
    for (int k = 0; k < kKinds; ++k)
      if (rc.yaml.find(kinds[k]) != std::string::npos) ++with[k];
  }
  std::cout << to_string(target) << ": " << done << " random graphs bit-exact, " << no_fit
            << " skipped (no tiling fits their L1 budget); graphs with";
  for (int k = 0; k < kKinds; ++k) std::cout << " " << kinds[k] << " " << with[k];
  std::cout << "\n";
  if (done >= 20) {
    for (int k = 0; k < kKinds; ++k) {
      EXPECT_GT(with[k], 0) << "no checked graph has " << kinds[k];
    }
  }
  return done;
}

TEST(Property, RandomGraphsOnTheHost) {
  EXPECT_GE(run_cases(Target::kHost, 1, AT_PROPERTY_HOST_CASES, 3 * AT_PROPERTY_HOST_CASES),
            AT_PROPERTY_HOST_CASES);
}

TEST(Property, RandomGraphsOnTheEmulator) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  EXPECT_GE(run_cases(Target::kEmu, 1, AT_PROPERTY_EMU_CASES, 3 * AT_PROPERTY_EMU_CASES),
            AT_PROPERTY_EMU_CASES);
}

}  // namespace
}  // namespace at
