// What an ONNX op's conversion sees (onnx_ops.h): its node, attributes and opset, the shape
// and (for constants) the value of each input, and where it records its outputs and layers.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "front/onnx/attrs.h"
#include "front/onnx/layers.h"
#include "front/onnx/model.h"

namespace at::onnx_in {

using Dims = std::vector<int64_t>;

// What the converter knows of a tensor.
struct Val {
  Dims dims;
  std::optional<Dense> constant;  // its value, when it is known at import time
};

// The state of one conversion: values by name, aliases (Identity, Dropout, a Reshape that
// keeps the layout), the layers so far.
struct ConvertState {
  std::map<std::string, Val> vals;
  std::map<std::string, std::string> alias;  // a name -> the tensor it is
  Layers out;
  const std::string& resolve(const std::string& name) const;
};

class OpCtx {
 public:
  OpCtx(const onnx::NodeProto& n, const NodeRef& ref, ConvertState* s, OnnxDiag* d)
      : node(n), attrs(n), opset(ref.opset), ref_(ref), s_(s), d_(d) {}
  const onnx::NodeProto& node;
  Attrs attrs;
  const int opset;

  bool error(const std::string& msg) { return d_->node_error(ref_, msg); }

  bool has_input(int k) const { return k < node.input_size() && !node.input(k).empty(); }
  const std::string& input(int k) const { return s_->resolve(node.input(k)); }
  // The input's value description (the input must exist: the converter checked the names).
  const Val* val(int k) const;
  // Input k must be present (what names it in the message) / be a constant.
  bool need(int k, const char* what, const Val** v);
  bool need_const(int k, const char* what, const Dense** v);
  // Input k, a computed (non-constant) tensor of any rank.
  bool need_tensor(int k, const Dims** dims);
  // Input k, a computed tensor of rank 4 ([1,C,H,W]).
  bool need_map(int k, const Dims** dims);
  // Attribute getters that report a wrong type as the node's error.
  bool get_int(const char* name, int64_t* v);
  bool get_ints(const char* name, std::vector<int64_t>* v);
  bool get_float(const char* name, float* v);
  bool get_string(const char* name, std::string* v);
  bool get_tensor(const char* name, Dense* v);
  // Outputs after the first k must be absent (optional outputs the op does not produce).
  bool at_most_outputs(int k);

  void set_output(int k, Dims dims);
  void set_constant(int k, Dense v);
  // Output k is the tensor of (no data moves); dims: its ONNX shape.
  void set_alias(int k, const std::string& of, Dims dims);
  // A new layer writing output 0 (or output k) from input 0.
  Layer& emit(LayerKind kind, int out = 0);

  // Checks no attribute was left unread; called by the converter after the op's function.
  bool finish();

 private:
  NodeRef ref_;
  ConvertState* s_;
  OnnxDiag* d_;
};

}  // namespace at::onnx_in
