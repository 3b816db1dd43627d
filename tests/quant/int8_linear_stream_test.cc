// An int8 linear layer whose weights are larger than L2 (4096 inputs x 128 outputs: 512 KiB
// of int8 weights, over the 448 KiB the plan may use): without streaming the plan overflows
// L2 and names --stream; with --stream's options (prefetch, 16 KB chunks) the weights come
// from L3 in chunks of whole K_out tiles into two L2 slots (ops/int8/linear8.cc), the plan's
// peak stays within the capacity, and the program is bit-exact with the integer reference
// on the host and gap8-emu.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "flow/compile.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "quantize_random.h"

namespace at::quant {
namespace {

const char* kGraph =
    "name: big_linear8\n"
    "dtype: float32\n"
    "input: {name: x, shape: [256, 4, 4]}\n"
    "nodes:\n"
    "  - name: fc\n"
    "    inputs: [x]\n"
    "    output: y\n"
    "    body: [linear: {out: 128}]\n"
    "    weights: {synthetic: {seed: 3, range: [-64, 64]}}\n"
    "    bias: {synthetic: {seed: 4, range: [-256, 255]}}\n";

// The graph quantised to int8 once, and an int8 input for it.
struct Case {
  Quantized q;
  std::vector<int16_t> x;
};

const Case& quantized() {
  static const Case c = [] {
    Case r;
    std::string err;
    EXPECT_TRUE(test::quantize_graph_text(kGraph, "big_linear8.yaml", 7, 2, &r.q, &r.x, &err))
        << err;
    return r;
  }();
  return c;
}

CompileOptions stream_options() {
  CompileOptions o;
  o.memory.prefetch_weights = true;
  o.memory.weight_chunk_bytes = 16 * 1024;  // --stream
  return o;
}

TEST(Int8StreamingLinear, WeightsLargerThanL2StreamInChunksOfOutputTiles) {
  const Case& c = quantized();
  if (::testing::Test::HasFailure()) return;
  Compiled cp;
  std::string err;
  EXPECT_FALSE(compile_graph(c.q.g, CompileOptions{}, &cp, &err));
  EXPECT_NE(err.find("try --stream"), std::string::npos) << err;
  const CompileOptions o = stream_options();
  ASSERT_TRUE(compile_graph(c.q.g, o, &cp, &err)) << err;
  const Tiling& t = cp.tiling.nodes[0].best;
  const mem::WeightStream& ws = cp.memory.stream[0];
  EXPECT_TRUE(t.int8);
  EXPECT_NE(t.wmode, WeightsMode::kResident);
  EXPECT_GE(ws.chunks, 3) << ws.reason;
  EXPECT_EQ(ws.out_channels_per_chunk % t.kout_tile, 0) << t.label();
  EXPECT_EQ(ws.chunk_bytes, int64_t(ws.out_channels_per_chunk) * 4096);
  EXPECT_LE(ws.chunk_bytes, o.memory.weight_chunk_bytes);
  EXPECT_LE(cp.memory.plan.peak, kDefaultL2Capacity);
  bool chunk_fetch = false;
  for (const GeneratedFile& f : cp.files)
    chunk_fetch = chunk_fetch || f.text.find("(const int8_t*)net_chunk(c0 / ") != std::string::npos;
  EXPECT_TRUE(chunk_fetch) << "no chunked weight fetch";
}

void run_streamed(Target target) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  const Case& c = quantized();
  if (::testing::Test::HasFailure()) return;
  RunOptions o;
  o.target = target;
  o.input = &c.x;
  o.weights = &c.q.w;
  o.compile = stream_options();
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(c.q.g, o, &r, &err)) << err;
  EXPECT_GE(r.compiled.memory.stream[0].chunks, 3);
  EXPECT_TRUE(r.reference_checked);
  EXPECT_TRUE(r.bit_exact) << r.mismatches << " mismatches\n" << layer_table(r);
  EXPECT_LE(r.l2_peak, kDefaultL2Capacity);
  std::cout << "big_linear8 (" << to_string(target) << ", "
            << r.compiled.tiling.nodes[0].best.label()
            << "): " << r.compiled.memory.stream[0].reason << "; L2 " << r.l2_peak << " B, "
            << r.total_cycles << " cycles, L3 not hidden " << r.l3_cycles << "\n";
}

TEST(Int8StreamingLinear, BitExactOnTheHost) {
  run_streamed(Target::kHost);
}

TEST(Int8StreamingLinear, BitExactOnGap8Emu) {
  run_streamed(Target::kEmu);
}

}  // namespace
}  // namespace at::quant
