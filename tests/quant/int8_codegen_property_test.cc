// Random float graphs of the ops the int8 code generator runs (tests/ir/random_ir_graph.h),
// quantised to int8 from random calibration inputs as Int8Property does, then tiled,
// planned, generated, built and run: every layer's output bit-exact with the integer
// reference (ref/int8_executor.h). 100 graphs on the host, 20 on gap8-emu.
#include <gtest/gtest.h>

#include <set>

#include <random>

#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "quant/quantize.h"
#include "random_ir_graph.h"
#include "ref/float_ref.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"

namespace at::quant {
namespace {

// The random graph of seed quantised to int8, and an int8 input for it.
void quantized_case(uint32_t seed, Quantized* q, std::vector<int16_t>* input) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_text(test::random_int8_codegen_graph(seed), "random.yaml", &g, &err))
      << err;
  ref::WeightSet w;
  ASSERT_TRUE(ref::load_weights(g, "", &w, &err)) << err;
  FloatParams fp;
  for (const ref::NodeParams& p : w.nodes) {
    fp.weights.push_back(p.weights_f);
    fp.bias.push_back(p.bias_f);
  }
  const FloatRunner run = [&](const std::vector<float>& x, std::vector<std::vector<float>>* o,
                              std::string* e) { return ref::run_float_real(g, w, x, o, e); };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<CalibInput> calib(4);
  for (CalibInput& c : calib) {
    c.real.resize(size_t(g.tensor(g.input.tensor)->shape.elems()));
    for (float& v : c.real) v = u(rng);
  }
  ASSERT_TRUE(quantize(g, fp, run, calib, QuantizeOptions{}, q, &err)) << err;
  std::vector<float> x(calib[0].real.size());
  for (float& v : x) v = u(rng);
  const std::vector<int32_t> xq = ref::quantize_input(x, *q->g.tensor(q->g.input.tensor));
  input->assign(xq.begin(), xq.end());
}

// The ops the cases ran, by name.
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
    RunOptions o;
    o.target = target;
    o.input = &x;
    o.weights = &q.w;
    RunResult r;
    std::string err;
    const bool ran = run_graph(q.g, o, &r, &err);
    EXPECT_TRUE(ran) << err << "\n" << test::random_int8_codegen_graph(seed);
    if (!ran) return ops;
    EXPECT_TRUE(r.reference_checked);
    EXPECT_TRUE(r.bit_exact) << r.mismatches << " mismatches\n"
                             << layer_table(r) << test::random_int8_codegen_graph(seed);
  }
  return ops;
}

TEST(Int8CodegenProperty, HostBitExactWithTheIntegerReference) {
  const std::set<std::string> ops = run_cases(Target::kHost, 100);
  for (const char* op : {"conv", "max_pool", "avg_pool", "relu", "clip", "leaky_relu", "sigmoid",
                         "softmax", "add", "slice", "flatten", "linear", "global_avg_pool"})
    EXPECT_TRUE(ops.count(op)) << "no case ran " << op;
  EXPECT_TRUE(ops.count("concat")) << "no case ran concat";
}

TEST(Int8CodegenProperty, EmuBitExactWithTheIntegerReference) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  run_cases(Target::kEmu, 20);
}

}  // namespace
}  // namespace at::quant
