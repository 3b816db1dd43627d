// The types and scales of a quantised graph, from the calibrated ranges of a float graph's
// tensors (docs/quantization.md, "Schemes"). Which op keeps its input's scale, makes a
// probability or cannot go negative is asked of the op table (OpDef::quant_scale,
// nonnegative, ...), never listed here.
//
// int8 example: input (pixels) -> conv -> clip(0, 6): the input is uint8 at the pixel scale,
// the node's output uint8 at R / 255 (R its range, at most 6 in practice).
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"
#include "quant/range.h"

namespace at::quant {

enum class Scheme { kInt8, kFixed16 };
const char* to_string(Scheme s);  // "int8", "fixed16"

struct PlanOptions {
  Scheme scheme = Scheme::kInt8;
  Estimator estimator = Estimator::kMse;
  double percentile = 99.99;
  // int8: the input is camera pixels (uint8 at the pixel scale); otherwise it is quantised
  // from its range like any tensor.
  bool pixel_input = false;
  double pixel_scale = 1.0 / 255;
};

struct TensorPlan {
  DType dtype = DType::kInt8;
  double range = 0;  // the estimator's R (after any cap)
  float scale = 0;   // int8, uint8
  int frac = 0;      // fixed16
};

// One entry per graph tensor (indexed like g.tensors); ranges likewise.
std::vector<TensorPlan> plan_tensors(const Graph& g, const std::vector<RangeObserver>& ranges,
                                     const PlanOptions& o);

// The Q format of a node's weights (fixed16: per tensor, from max |w|).
int weight_frac(const std::vector<float>& w);

// The index of a tensor in g.tensors, or -1.
int tensor_index(const Graph& g, const std::string& name);

}  // namespace at::quant
