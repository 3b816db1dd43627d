#include "model_builder.h"

#include <fstream>

namespace at::onnx_test {

onnx::AttributeProto* NodeBuilder::add(const std::string& name,
                                       onnx::AttributeProto::AttributeType t) {
  onnx::AttributeProto* a = n_->add_attribute();
  a->set_name(name);
  a->set_type(t);
  return a;
}
NodeBuilder& NodeBuilder::i(const std::string& name, int64_t v) {
  add(name, onnx::AttributeProto::INT)->set_i(v);
  return *this;
}
NodeBuilder& NodeBuilder::f(const std::string& name, float v) {
  add(name, onnx::AttributeProto::FLOAT)->set_f(v);
  return *this;
}
NodeBuilder& NodeBuilder::s(const std::string& name, const std::string& v) {
  add(name, onnx::AttributeProto::STRING)->set_s(v);
  return *this;
}
NodeBuilder& NodeBuilder::ints(const std::string& name, const std::vector<int64_t>& v) {
  onnx::AttributeProto* a = add(name, onnx::AttributeProto::INTS);
  for (int64_t x : v) a->add_ints(x);
  return *this;
}
NodeBuilder& NodeBuilder::floats(const std::string& name, const std::vector<float>& v) {
  onnx::AttributeProto* a = add(name, onnx::AttributeProto::FLOATS);
  for (float x : v) a->add_floats(x);
  return *this;
}
NodeBuilder& NodeBuilder::t(const std::string& name, const onnx::TensorProto& v) {
  *add(name, onnx::AttributeProto::TENSOR)->mutable_t() = v;
  return *this;
}

onnx::TensorProto float_tensor(const std::string& name, const std::vector<int64_t>& dims,
                               const std::vector<float>& v) {
  onnx::TensorProto t;
  t.set_name(name);
  t.set_data_type(onnx::TensorProto::FLOAT);
  for (int64_t d : dims) t.add_dims(d);
  for (float x : v) t.add_float_data(x);
  return t;
}

onnx::TensorProto int64_tensor(const std::string& name, const std::vector<int64_t>& dims,
                               const std::vector<int64_t>& v) {
  onnx::TensorProto t;
  t.set_name(name);
  t.set_data_type(onnx::TensorProto::INT64);
  for (int64_t d : dims) t.add_dims(d);
  for (int64_t x : v) t.add_int64_data(x);
  return t;
}

ModelBuilder::ModelBuilder(int opset, const std::string& graph_name) {
  m_.set_ir_version(7);
  m_.set_producer_name("autotiler-tests");
  onnx::OperatorSetIdProto* o = m_.add_opset_import();
  o->set_domain("");
  o->set_version(opset);
  m_.mutable_graph()->set_name(graph_name);
}

ModelBuilder& ModelBuilder::input(const std::string& name, const std::vector<int64_t>& dims,
                                  int elem_type) {
  onnx::ValueInfoProto* v = m_.mutable_graph()->add_input();
  v->set_name(name);
  onnx::TypeProto::Tensor* t = v->mutable_type()->mutable_tensor_type();
  t->set_elem_type(elem_type);
  for (int64_t d : dims) t->mutable_shape()->add_dim()->set_dim_value(d);
  return *this;
}

ModelBuilder& ModelBuilder::output(const std::string& name) {
  onnx::ValueInfoProto* v = m_.mutable_graph()->add_output();
  v->set_name(name);
  v->mutable_type()->mutable_tensor_type()->set_elem_type(onnx::TensorProto::FLOAT);
  return *this;
}

std::string ModelBuilder::init(const std::string& name, const std::vector<int64_t>& dims,
                               const std::vector<float>& v) {
  *m_.mutable_graph()->add_initializer() = float_tensor(name, dims, v);
  return name;
}

std::string ModelBuilder::init_i64(const std::string& name, const std::vector<int64_t>& dims,
                                   const std::vector<int64_t>& v) {
  *m_.mutable_graph()->add_initializer() = int64_tensor(name, dims, v);
  return name;
}

std::string ModelBuilder::random_init(const std::string& name, const std::vector<int64_t>& dims,
                                      float scale) {
  int64_t n = 1;
  for (int64_t d : dims) n *= d;
  std::vector<float> v(static_cast<size_t>(n));
  for (float& x : v) {
    // SplitMix64: the same values on every platform.
    uint64_t z = (rng_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    x = scale * (float(double(z >> 11) / double(1ull << 53)) * 2.f - 1.f);
  }
  return init(name, dims, v);
}

NodeBuilder ModelBuilder::node(const std::string& op, const std::vector<std::string>& inputs,
                               const std::vector<std::string>& outputs, const std::string& name) {
  onnx::NodeProto* n = m_.mutable_graph()->add_node();
  n->set_op_type(op);
  n->set_name(name);
  for (const std::string& i : inputs) n->add_input(i);
  for (const std::string& o : outputs) n->add_output(o);
  return NodeBuilder(n);
}

std::string ModelBuilder::bytes() const {
  return m_.SerializeAsString();
}

bool ModelBuilder::save(const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  f << bytes();
  return bool(f);
}

}  // namespace at::onnx_test
