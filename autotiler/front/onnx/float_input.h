// The input of a float32 graph from a file: a NumPy .npy or an ONNX TensorProto .pb of the
// input's values (the model's own units, fed as they are), or an 8-bit PGM through the
// graph's preprocessing (the camera frame cropped, or an image of the input's size used as
// it is; each pixel times the pixel scale, 1 when the graph gives none).
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::onnx_in {

bool load_float_input(const Graph& g, const std::string& path, std::vector<float>* x,
                      std::string* err);

// The same for a PGM already in memory (the frame's bytes).
bool pgm_to_input(const Graph& g, const std::vector<uint8_t>& pgm, const std::string& name,
                  std::vector<float>* x, std::string* err);

}  // namespace at::onnx_in
