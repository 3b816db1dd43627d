// Calibration inputs of a graph: images through the graph's preprocessing (its input's
// frame, crop and pixel scale) or .npy tensors of the input's shape in the model's units.
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"
#include "quant/preprocess.h"
#include "quant/quantize.h"

namespace at::quant {

// One file (an image: PGM, JPEG, PNG; or .npy float32 of the input's element count).
bool load_calibration_input(const Graph& g, const std::string& path, CalibInput* in,
                            std::string* err);

// Every calibration file of dir (calibration_set.h), in name order.
bool load_calibration_dir(const Graph& g, const std::string& dir, std::vector<CalibInput>* ins,
                          std::string* err);

// The graph's preprocessing (pixel scale 1/255 when the graph gives none).
Preprocess preprocess_of(const Graph& g);

}  // namespace at::quant
