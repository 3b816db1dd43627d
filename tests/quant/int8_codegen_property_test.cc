// Random float graphs of the ops the int8 code generator runs (tests/ir/random_ir_graph.h),
// quantised to int8 from random calibration inputs as Int8Property does, then tiled,
// planned, generated, built and run: every layer's output bit-exact with the integer
// reference (ref/int8_executor.h). 100 graphs on the host, 20 on gap8-emu.
#include <gtest/gtest.h>

#include <set>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "ops/window.h"
#include "quantize_random.h"
#include "random_ir_graph.h"

namespace at::quant {
namespace {

// The random graph of seed quantised to int8, and an int8 input for it.
void quantized_case(uint32_t seed, Quantized* q, std::vector<int16_t>* input) {
  std::string err;
  ASSERT_TRUE(test::quantize_graph_text(test::random_int8_codegen_graph(seed), "random.yaml", seed,
                                        4, q, input, &err))
      << err;
}

// The ops the cases ran, by name; "grouped conv" when a grouped conv did.
std::set<std::string> run_cases(Target target, uint32_t cases) {
  std::set<std::string> ops;
  for (uint32_t seed = 1; seed <= cases; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Quantized q;
    std::vector<int16_t> x;
    quantized_case(seed, &q, &x);
    if (::testing::Test::HasFatalFailure()) return ops;
    for (const Node& n : q.g.nodes)
      for (const Op& op : n.ops) ops.insert(to_string(op.kind));
    // Pools with padding or ceil_mode: each row tile has its own virtual padding.
    for (const Node& n : q.g.nodes)
      for (const Op& op : n.ops)
        if ((op.kind == OpKind::kMaxPool || op.kind == OpKind::kAvgPool) &&
            op.stage == Stage::kBody && (padded(op) || op.ceil_mode))
          ops.insert(std::string(to_string(op.kind)) + (op.ceil_mode ? " ceil" : " padded"));
    RunOptions o;
    o.target = target;
    o.input = &x;
    o.weights = &q.w;
    RunResult r;
    std::string err;
    const bool ran = run_graph(q.g, o, &r, &err);
    for (const NodeTiling& n : r.compiled.tiling.nodes) {
      if (n.nk.kind != OpKind::kConv) continue;
      if (n.nk.group > 1 && !n.nk.depthwise) ops.insert("grouped conv");
    }
    EXPECT_TRUE(ran) << err << "\n" << test::random_int8_codegen_graph(seed);
    if (!ran) return ops;
    EXPECT_TRUE(r.reference_checked);
    EXPECT_TRUE(r.bit_exact) << r.mismatches << " mismatches\n"
                             << layer_table(r) << test::random_int8_codegen_graph(seed);
  }
  for (const char* op : {"max_pool padded", "max_pool ceil", "avg_pool padded", "avg_pool ceil"}) {
    if (cases >= 100) {
      EXPECT_TRUE(ops.count(op)) << "no case ran " << op;
    }
  }
  return ops;
}

TEST(Int8CodegenProperty, HostBitExactWithTheIntegerReference) {
  const std::set<std::string> ops = run_cases(Target::kHost, 100);
  for (const char* op : {"conv", "max_pool", "avg_pool", "relu", "clip", "leaky_relu", "sigmoid",
                         "softmax", "add", "slice", "flatten", "linear", "global_avg_pool"})
    EXPECT_TRUE(ops.count(op)) << "no case ran " << op;
  EXPECT_TRUE(ops.count("grouped conv")) << "no case ran a grouped conv";
  EXPECT_TRUE(ops.count("concat")) << "no case ran concat";
}

TEST(Int8CodegenProperty, EmuBitExactWithTheIntegerReference) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  run_cases(Target::kEmu, 20);
}

}  // namespace
}  // namespace at::quant
