// Random float graphs over every op (tests/ir/random_ir_graph.h), quantised to int8 from
// random calibration inputs, run through the integer reference. Per node, the int8 output
// must be the float reference of the same node on the dequantised int8 inputs, weights and
// biases, rounded to the output's scale: within half a step (plus the multiplier's 2^-30
// relative error), once both are clamped to the output type's range. Ops that only move or
// clamp values (pools of max, relu, clip, slice, flatten, concat at one scale) are exact up
// to float rounding; sigmoid and softmax are within their tables' rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "front/parse.h"
#include "ops/op.h"
#include "quant/quantize.h"
#include "quantize_random.h"
#include "random_ir_graph.h"
#include "ref/float_ref.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"

namespace at::quant {
namespace {

#ifndef AT_INT8_PROPERTY_CASES
#define AT_INT8_PROPERTY_CASES 100
#endif

// The node alone in float on given real inputs and parameters.
std::vector<float> float_node(const Graph& g, size_t i, const std::vector<float>& w,
                              const std::vector<float>& b,
                              const std::vector<std::vector<float>>& ins) {
  const Node& n = g.nodes[i];
  Shape s = g.tensor(n.inputs.at(0))->shape;
  std::vector<float> cur = ins.at(0);
  const FloatCtx fc{n,
                    w,
                    b,
                    g.tensor(n.output)->shape.c,
                    [&](size_t k) { return ins.at(k); },
                    [&](size_t k) { return k < n.inputs.size() ? g.tensor(n.inputs[k]) : nullptr; },
                    g.tensor(n.output)};
  for (const Op& op : n.ops) op_def(op.kind).reference_float(op, fc, &cur, &s);
  return cur;
}

TEST(Int8Property, EveryNodeIsItsFloatResultRounded) {
  int checked_nodes = 0;
  for (uint32_t seed = 1; seed <= AT_INT8_PROPERTY_CASES; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Graph g;
    std::string err;
    ASSERT_TRUE(parse_graph_text(test::random_ir_graph(seed, "float32"), "random.yaml", &g, &err))
        << err;
    std::mt19937 rng(seed);
    Quantized q;
    std::vector<float> x;
    ASSERT_TRUE(test::quantize_random(g, 4, &rng, &q, &x, &err)) << err;

    // A fresh input, then every node of the int8 graph against float on its own inputs.
    const Tensor& it = *q.g.tensor(q.g.input.tensor);
    const std::vector<int32_t> xq = ref::quantize_input(x, it);
    ref::Int8Result r;
    ASSERT_TRUE(ref::run_int8(q.g, q.w, xq, &r, &err)) << err;
    auto real = [&](const std::string& t) {
      const int p = q.g.producer(t);
      return ref::dequantize(p < 0 ? xq : r.outputs[size_t(p)], *q.g.tensor(t));
    };
    for (size_t i = 0; i < q.g.nodes.size(); ++i) {
      const Node& n = q.g.nodes[i];
      std::vector<std::vector<float>> ins;
      for (const std::string& t : n.inputs) ins.push_back(real(t));
      std::vector<float> wr, br;
      if (n.weights) {
        const size_t rows = size_t(q.g.tensor(n.output)->shape.c);
        const size_t per = q.w.nodes[i].weights_i8.size() / rows;
        for (size_t k = 0; k < q.w.nodes[i].weights_i8.size(); ++k)
          wr.push_back(float(double(q.w.nodes[i].weights_i8[k]) * n.weights->scale[k / per]));
        for (size_t k = 0; k < q.w.nodes[i].bias_i32.size(); ++k)
          br.push_back(float(double(q.w.nodes[i].bias_i32[k]) *
                             double(q.g.tensor(n.inputs[0])->scale) * n.weights->scale[k]));
      }
      const std::vector<float> f = float_node(q.g, i, wr, br, ins);
      const Tensor& ot = *q.g.tensor(n.output);
      const double s = ot.scale;
      const bool us = ot.dtype == DType::kUint8;
      const double lo = (us ? 0 : -128) * s, hi = (us ? 255 : 127) * s;
      const std::vector<float> got = ref::dequantize(r.outputs[i], ot);
      ASSERT_EQ(got.size(), f.size()) << n.name;
      const OpDef* body = body_def(n);
      const bool table = body && body->quant_scale == OpDef::QuantScale::kUnit;
      for (size_t k = 0; k < f.size(); ++k) {
        const double want = std::clamp(double(f[k]), lo, hi);
        const double tol = (table ? 1.5 : 0.5) * s * (1 + 1e-6) + std::fabs(want) * 1e-6 + 1e-7;
        ASSERT_LE(std::fabs(got[k] - want), tol)
            << "node " << n.name << " (" << to_string(body ? body->kind : n.ops[0].kind)
            << ") element " << k << ": int8 " << got[k] << ", float " << f[k] << ", scale " << s;
      }
      ++checked_nodes;
    }
  }
  EXPECT_GT(checked_nodes, AT_INT8_PROPERTY_CASES);
}

}  // namespace
}  // namespace at::quant
