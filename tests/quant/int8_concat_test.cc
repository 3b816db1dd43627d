// int8 concat through the code generator: a float graph with nested concats, a concat input
// read by another node too, the network input in a concat and a ReLU branch (whose output
// keeps its input's scale), quantised to int8. The quantiser gives the inputs it can the
// concat's scale, so their producers write them into their slices; the others are copied,
// requantised where their scale or type differs. Bit-exact with the integer reference on the
// host and on gap8-emu.
#include <gtest/gtest.h>

#include <random>

#include "flow/compile.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "quant/quantize.h"
#include "quantize_random.h"
#include "ref/float_ref.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"

namespace at::quant {
namespace {

const char* kGraph = R"(name: int8_concat
dtype: float32
input: {name: x, shape: [3, 9, 7]}
nodes:
  - name: ca
    inputs: [x]
    output: a
    prologue: [set_bias]
    body: [conv: {k: 3, pad: 1, out: 4}]
    weights: {synthetic: {seed: 1, range: [-64, 64]}}
    bias: {synthetic: {seed: 2, range: [-256, 255]}}
  - name: cb
    inputs: [x]
    output: b
    body: [conv: {k: 1, out: 3}]
    weights: {synthetic: {seed: 3, range: [-64, 64]}}
  - name: c1
    inputs: [a, b]
    output: c1
    body: [concat]
  - name: rb
    inputs: [b]
    output: r
    body: [relu]
  - name: c2
    inputs: [c1, r, x]
    output: c2
    body: [concat]
  - name: head
    inputs: [c2]
    output: h
    body: [conv: {k: 3, stride: 2, out: 5}]
    weights: {synthetic: {seed: 4, range: [-64, 64]}}
  - name: c3
    inputs: [r, r]
    output: c3
    body: [concat]
outputs: [h, c3]
)";

void quantized(Quantized* q, std::vector<int16_t>* input) {
  std::string err;
  ASSERT_TRUE(test::quantize_graph_text(kGraph, "int8_concat.yaml", 5, 4, q, input, &err)) << err;
}

TEST(Int8Concat, PlacedCopiedAndRequantised) {
  Quantized q;
  std::vector<int16_t> x;
  quantized(&q, &x);
  if (HasFatalFailure()) return;
  CompileOptions o;
  o.source_name = "int8_concat.yaml";
  Compiled c;
  std::string err;
  ASSERT_TRUE(compile_graph(q.g, o, &c, &err)) << err;
  const std::vector<std::vector<InputPlacement>>& p = c.memory.placement;
  // c1's inputs are read by nothing else (b also by rb: copied at its own scale).
  ASSERT_EQ(p[2].size(), 2u);
  EXPECT_TRUE(p[2][0].placed);
  ASSERT_EQ(p[4].size(), 3u);
  EXPECT_TRUE(p[4][0].placed);  // nested: c1 is a slice of c2
  EXPECT_EQ(p[4][2].why.substr(0, 17), "the network input");
  ASSERT_EQ(p[6].size(), 2u);
  EXPECT_EQ(p[6][1].why, "the same tensor as input 0");
  bool requant = false;
  for (const NodeTiling& n : c.tiling.nodes)
    for (bool r : n.nk.copy_requant) requant = requant || r;
  EXPECT_TRUE(requant) << "no input of another scale or type";
  for (Target t : {Target::kHost, Target::kEmu}) {
    std::string why;
    if (!target_available(t, &why)) GTEST_SKIP() << why;
    RunOptions ro;
    ro.target = t;
    ro.input = &x;
    ro.weights = &q.w;
    RunResult r;
    ASSERT_TRUE(run_graph(q.g, ro, &r, &err)) << err;
    EXPECT_TRUE(r.reference_checked);
    EXPECT_TRUE(r.bit_exact) << r.mismatches << " mismatches\n" << layer_table(r);
  }
}

}  // namespace
}  // namespace at::quant
