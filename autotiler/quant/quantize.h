// Post-training quantisation of a float graph (docs/quantization.md): the float reference
// over the calibration inputs, one range per tensor, types and scales (plan.h), quantised
// parameters (params.h), then the quantised graph over the same inputs for each tensor's
// SQNR against float.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "quant/plan.h"
#include "quant/range.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"

namespace at::quant {

// One calibration input: the model input's real values, and its 8-bit pixels when it is an
// image (fed to an int8 or fixed16 graph as they are).
struct CalibInput {
  std::string file;
  std::vector<float> real;
  std::vector<uint8_t> pixels;  // empty for a .npy tensor
};

// The real values of a float graph's parameters, per node (indexed like g.nodes).
struct FloatParams {
  std::vector<std::vector<float>> weights, bias;
};

// Runs the float graph on one input: every node's output, node order.
using FloatRunner = std::function<bool(const std::vector<float>& input,
                                       std::vector<std::vector<float>>* outputs, std::string* err)>;

struct QuantizeOptions {
  Scheme scheme = Scheme::kInt8;
  std::optional<Estimator> estimator;  // default: percentile for int8, minmax for fixed16
  double percentile = 99.99;
};
Estimator default_estimator(Scheme s);

struct TensorRow {
  std::string name;
  DType dtype = DType::kInt8;
  float min = 0, max = 0;  // float values over the calibration set
  double range = 0;
  float scale = 0;  // int8, uint8
  int frac = 0;     // fixed16
  double sqnr_db = 0;
};

struct Quantized {
  Graph g;                      // the quantised graph: tensor and parameter types and scales
  ref::WeightSet w;             // int8: weights_i8 and bias_i32; fixed16: weights and bias
  std::vector<TensorRow> rows;  // per tensor, graph order
};

bool quantize(const Graph& g, const FloatParams& p, const FloatRunner& run_float,
              const std::vector<CalibInput>& calib, const QuantizeOptions& o, Quantized* out,
              std::string* err);

// The quantised graph on one input, each node's output dequantised (node order): int8 with
// the integer reference, fixed16 with the fixed-point reference.
bool run_quantized(const Quantized& q, const CalibInput& in, std::vector<std::vector<float>>* out,
                   std::string* err);

// The per-tensor table (docs/quantization.md, "The table").
std::string format_table(const std::vector<TensorRow>& rows, Scheme s);

}  // namespace at::quant
