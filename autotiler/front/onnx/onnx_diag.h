// Located diagnostics for ONNX models. A model has no lines, so the location is the node:
//   MODEL.onnx: node 'NAME' (OpType, opset N): error: MESSAGE
// (a node without a name is named by its index: "node #3"), or a graph input, initializer
// or output, or the model as a whole.
#pragma once

#include <string>

namespace at::onnx_in {

// The node a diagnostic points at.
struct NodeRef {
  int index = -1;  // position in the model's node list
  std::string name;
  std::string op_type;
  int opset = 0;
};

// A name as it appears in a message: quoted, control characters and quotes escaped, long
// names cut, so a hostile name cannot break the line.
std::string quoted(const std::string& name);
std::string escaped(const std::string& name);  // the same without the quotes

// "node 'NAME' (OpType, opset N)" or "node #I (OpType, opset N)".
std::string describe(const NodeRef& n);

// Collects the diagnostics of one model file; every error method returns false so callers
// can `return d.error(...)`.
class OnnxDiag {
 public:
  explicit OnnxDiag(std::string file) : file_(std::move(file)) {}
  bool error(const std::string& msg);  // the model as a whole
  bool node_error(const NodeRef& n, const std::string& msg);
  // what: "input", "initializer", "output", "tensor"
  bool value_error(const char* what, const std::string& name, const std::string& msg);
  bool ok() const { return out_.empty(); }
  const std::string& str() const { return out_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::string out_;
};

}  // namespace at::onnx_in
