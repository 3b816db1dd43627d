// Builds small ONNX models in C++ with libonnx's protobuf classes, so tests need no Python.
//   ModelBuilder b(13);
//   b.input("x", {1, 3, 8, 8});
//   b.init("w", {4, 3, 3, 3}, values);
//   b.node("Conv", {"x", "w"}, {"y"}).ints("pads", {1, 1, 1, 1});
//   b.output("y");
//   std::string bytes = b.bytes();
#pragma once

#include <onnx/onnx_pb.h>

#include <cstdint>
#include <string>
#include <vector>

namespace at::onnx_test {

// Adds attributes to a node.
class NodeBuilder {
 public:
  explicit NodeBuilder(onnx::NodeProto* n) : n_(n) {}
  NodeBuilder& i(const std::string& name, int64_t v);
  NodeBuilder& f(const std::string& name, float v);
  NodeBuilder& s(const std::string& name, const std::string& v);
  NodeBuilder& ints(const std::string& name, const std::vector<int64_t>& v);
  NodeBuilder& floats(const std::string& name, const std::vector<float>& v);
  NodeBuilder& t(const std::string& name, const onnx::TensorProto& v);
  onnx::NodeProto& proto() { return *n_; }

 private:
  onnx::AttributeProto* add(const std::string& name, onnx::AttributeProto::AttributeType t);
  onnx::NodeProto* n_;
};

onnx::TensorProto float_tensor(const std::string& name, const std::vector<int64_t>& dims,
                               const std::vector<float>& v);
onnx::TensorProto int64_tensor(const std::string& name, const std::vector<int64_t>& dims,
                               const std::vector<int64_t>& v);

class ModelBuilder {
 public:
  explicit ModelBuilder(int opset = 13, const std::string& graph_name = "test");
  ModelBuilder& input(const std::string& name, const std::vector<int64_t>& dims,
                      int elem_type = onnx::TensorProto::FLOAT);
  ModelBuilder& output(const std::string& name);
  // An initializer; returns its name.
  std::string init(const std::string& name, const std::vector<int64_t>& dims,
                   const std::vector<float>& v);
  std::string init_i64(const std::string& name, const std::vector<int64_t>& dims,
                       const std::vector<int64_t>& v);
  // An initializer of deterministic pseudo-random values in [-scale, scale).
  std::string random_init(const std::string& name, const std::vector<int64_t>& dims,
                          float scale = 0.5f);
  // A node (without a name unless one is given).
  NodeBuilder node(const std::string& op, const std::vector<std::string>& inputs,
                   const std::vector<std::string>& outputs, const std::string& name = "");
  onnx::ModelProto& model() { return m_; }
  const onnx::ModelProto& proto() const { return m_; }
  std::string bytes() const;
  // Writes the model to path; false when it cannot.
  bool save(const std::string& path) const;

 private:
  onnx::ModelProto m_;
  uint64_t rng_ = 0x9E3779B97F4A7C15ull;
};

}  // namespace at::onnx_test
