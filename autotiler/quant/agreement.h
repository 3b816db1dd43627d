// How closely a quantised graph follows its float original on a set of inputs: for one output
// (a probability thresholded at 0.5, or a logit at 0), the share of inputs where both give
// the same decision, and the mean and largest |quantised - float| of its value.
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"
#include "quant/quantize.h"

namespace at::quant {

struct Agreement {
  int inputs = 0, same = 0;
  double sum_abs = 0, max_abs = 0;
  double same_rate() const { return inputs ? double(same) / inputs : 0; }
  double mean_abs() const { return inputs ? sum_abs / inputs : 0; }
  void add(float f, float q, float threshold);
};

// Runs float (run_float on g) and quantised (q) on each file (calibration.h's loader) and
// compares the first value of the output tensor `output`.
bool compare_output(const Graph& g, const FloatRunner& run_float, const Quantized& q,
                    const std::vector<std::string>& files, const std::string& output,
                    float threshold, Agreement* a, std::string* err);

}  // namespace at::quant
