// A run's graph outputs as .npy files (`ref --save`, `run --save`): DIR/<name>.npy holds the
// real values as float32 (a quantised graph's dequantised), DIR/<name>.raw.npy the integers
// of a fixed16 (int16) or int8/uint8 graph in their own type. Shapes are ONNX's:
// [1, C, H, W], or [1, N] for an N x 1 x 1 tensor.
//
//   ref::OutputData d = ref::fixed16_output(*g.tensor("steering"), values);
//   if (!ref::save_outputs(g, dir, [&](const std::string& name) { return ...; }, &err)) ...
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::ref {

struct OutputData {
  std::vector<float> real;   // the real values
  std::vector<int32_t> raw;  // the integers; empty for a float32 tensor
};

// A tensor name as part of a file name: letters, digits, '-', '_' and '.' stay, every other
// character becomes '_', so a name such as "/../x" names a file inside the folder.
std::string file_stem(const std::string& name);

// The file names (no folder) --save writes for g's outputs, in output order: <stem>.npy and,
// for a tensor with integers, <stem>.raw.npy. False with "DIR/FILE: error: ..." when two
// outputs would share a file.
bool output_files(const Graph& g, const std::string& dir, std::vector<std::string>* files,
                  std::string* err);

// The values of a fixed16 tensor: v / 2^frac, and v.
OutputData fixed16_output(const Tensor& t, const std::vector<int16_t>& v);

// Creates dir and writes every output of g (value(name) gives its data; the raw values'
// type is the tensor's). Checks every name before writing a file.
bool save_outputs(const Graph& g, const std::string& dir,
                  const std::function<OutputData(const std::string&)>& value, std::string* err);

}  // namespace at::ref
