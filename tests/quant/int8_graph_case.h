// A float graph's text quantised to int8 as the int8 code generator's tests take it: the
// calibration inputs and the run's input drawn uniformly in [-1, 1) from one seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quant/quantize.h"

namespace at::test {

// The graph of `yaml` (named `file` in diagnostics) quantised from `calib` random inputs of
// seed, and the next random input quantised as the graph's input; false with a message.
bool quantize_graph_text(const std::string& yaml, const std::string& file, uint32_t seed, int calib,
                         quant::Quantized* q, std::vector<int16_t>* input, std::string* err);

}  // namespace at::test
