// Reading an ONNX model file and checking its graph before any op is looked at.
//
// read_model parses the protobuf (with Debian's libonnx classes) and checks what every model
// must satisfy: an opset of the default domain in 9..17, a graph with nodes, exactly one
// float32 graph input of known shape with batch 1 (initializers listed as inputs are not
// inputs), initializers of supported types, every tensor a node reads defined, every tensor
// produced once, no cycle. The result, a Net, holds the nodes in a topological order.
#pragma once

#include <onnx/onnx_pb.h>

#include <map>
#include <string>
#include <vector>

#include "front/onnx/onnx_diag.h"
#include "front/onnx/tensor.h"

namespace at::onnx_in {

constexpr int kMinOpset = 9;
constexpr int kMaxOpset = 17;
constexpr size_t kMaxModelBytes = size_t(512) << 20;

struct Net {
  std::string file;  // as given, for diagnostics
  onnx::ModelProto model;
  int opset = 0;      // of the default domain
  std::string input;  // the one graph input
  std::vector<int64_t> input_dims;
  std::map<std::string, Dense> initializers;
  std::vector<int> order;            // node indices, each after the producers of its inputs
  std::vector<std::string> outputs;  // graph outputs, in the model's order

  const onnx::GraphProto& graph() const { return model.graph(); }
  NodeRef ref(int node) const;
};

// Reads and checks path. Errors are located diagnostics (OnnxDiag) in *err.
bool read_model(const std::string& path, Net* net, std::string* err);
// The same on bytes already in memory; file names the model in diagnostics.
bool read_model_bytes(const void* data, size_t size, const std::string& file, Net* net,
                      std::string* err);
// Checks a parsed model (net->model is set) and fills the rest of *net.
bool check_model(Net* net, OnnxDiag* d);

}  // namespace at::onnx_in
