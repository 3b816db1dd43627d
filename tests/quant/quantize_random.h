// A float graph with synthetic parameters quantised to int8 the way the int8 tests do it: from
// random calibration inputs (uniform in [lo, 1), lo -1 unless given), then a fresh random input
// after them, both drawn from the caller's generator.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "quant/quantize.h"

namespace at::test {

bool quantize_random(const Graph& g, int calib_inputs, std::mt19937* rng, quant::Quantized* q,
                     std::vector<float>* input, std::string* err, float lo = -1);

// The same for a graph's text (named `file` in diagnostics), the generator seeded with seed;
// the input quantised as the graph's input.
bool quantize_graph_text(const std::string& yaml, const std::string& file, uint32_t seed, int calib,
                         quant::Quantized* q, std::vector<int16_t>* input, std::string* err,
                         float lo = -1);

}  // namespace at::test
