// Layers -> the project's IR: a Graph of float32 tensors (the ONNX names kept) and the float
// parameters of its nodes, in memory; import.h writes them as a graph file and .npy files.
#pragma once

#include <string>
#include <vector>

#include "front/onnx/import_options.h"
#include "front/onnx/layers.h"
#include "ir/graph.h"

namespace at::onnx_in {

// Float parameters of each node, indexed like Graph::nodes (empty: none).
struct FloatParams {
  std::vector<std::vector<float>> weights, bias;
};

// name: the graph's name. Every parameter file is "<stem>.npy" in the folder "weights".
bool lower(const Layers& ls, const std::string& name, const ImportOptions& opt, Graph* g,
           FloatParams* p, OnnxDiag* d);

}  // namespace at::onnx_in
