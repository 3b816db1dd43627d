// Runs an imported float32 graph with its float parameters in memory through the op table's
// float reference (each op's reference_float, ONNX semantics), node by node.
#pragma once

#include <string>
#include <vector>

#include "front/onnx/lower.h"
#include "front/onnx/tensor.h"
#include "ir/graph.h"

namespace at::onnx_in {

// outputs: the values of each node's output, in node order. x: the input tensor's values,
// channel-major.
bool run_float_graph(const Graph& g, const FloatParams& p, const std::vector<float>& x,
                     std::vector<std::vector<float>>* outputs, std::string* err);

// The values of tensor t after run_float_graph (the input's or a node's output).
const std::vector<float>& tensor_values(const Graph& g, const std::vector<float>& x,
                                        const std::vector<std::vector<float>>& outputs,
                                        const std::string& t);

// Imports a model from memory (import.h) and runs it on x; names and values of the graph
// outputs in the model's order. The conformance runner's entry.
bool import_and_run_float(const void* data, size_t size, const std::string& file, const Dense& x,
                          std::vector<std::string>* names, std::vector<std::vector<float>>* values,
                          std::string* err);

}  // namespace at::onnx_in
