// The float reference: the same graph in float (Eigen), without rounding or saturation, to
// measure the quantisation error of the fixed-point result layer by layer.
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"
#include "ref/executor.h"
#include "ref/weights.h"

namespace at::ref {

// End to end: the real values of each node's output, node order, from the input and
// parameters read as value / 2^frac.
bool run_float(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
               std::vector<std::vector<float>>* outputs, std::string* err);
// The same from the input's real values: a float32 graph's reference (ONNX semantics, its
// float32 parameters), or any fixed16 graph in float (its parameters as value / 2^frac).
bool run_float_real(const Graph& g, const WeightSet& w, const std::vector<float>& input,
                    std::vector<std::vector<float>>* outputs, std::string* err);

// Each node alone in float, on the real values of its fixed-point inputs (fx, from
// run_reference): the error this layer adds, without the error it inherits.
bool run_float_layerwise(const Graph& g, const WeightSet& w, const std::vector<int16_t>& input,
                         const RefResult& fx, std::vector<std::vector<float>>* outputs,
                         std::string* err);

struct LayerError {
  double max_abs = 0, rms = 0;          // real values
  double max_abs_lsb = 0, rms_lsb = 0;  // in units of the output's LSB (2^-frac)
};
// Fixed (fx.outputs) vs float, per node.
std::vector<LayerError> quantisation_error(const Graph& g, const RefResult& fx,
                                           const std::vector<std::vector<float>>& fl);

}  // namespace at::ref
