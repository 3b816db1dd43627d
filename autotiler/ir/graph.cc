#include "ir/graph.h"

namespace at {

std::string to_string(const Shape& s) {
  return std::to_string(s.c) + "x" + std::to_string(s.h) + "x" + std::to_string(s.w);
}

namespace {
constexpr const char* kDTypeNames[] = {"fixed16", "float32", "int8", "uint8", "int32"};
constexpr int kDTypeBytes[] = {2, 4, 1, 1, 4};
}  // namespace

const char* to_string(DType t) {
  return kDTypeNames[size_t(t)];
}

std::optional<DType> dtype_from_string(const std::string& s) {
  for (size_t i = 0; i < sizeof kDTypeNames / sizeof kDTypeNames[0]; ++i)
    if (s == kDTypeNames[i]) return DType(i);
  return std::nullopt;
}

int dtype_bytes(DType t) {
  return kDTypeBytes[size_t(t)];
}

int64_t bytes(const Shape& s, DType t) {
  return s.elems() * dtype_bytes(t);
}

const char* to_string(Mode m) {
  return m == Mode::kInt32 ? "int32" : "per_input_channel";
}

std::optional<Mode> mode_from_string(const std::string& s) {
  if (s == "per_input_channel") return Mode::kPerInputChannel;
  if (s == "int32") return Mode::kInt32;
  return std::nullopt;
}

namespace {
// The names in OpKind order (both come from ops.def).
constexpr const char* kOpNames[] = {
#define AT_OP(id, name, def) name,
#include "ir/ops.def"
#undef AT_OP
};
constexpr size_t kOps = sizeof kOpNames / sizeof kOpNames[0];
}  // namespace

const char* to_string(OpKind k) {
  return size_t(k) < kOps ? kOpNames[size_t(k)] : "?";
}

std::optional<OpKind> op_from_string(const std::string& s) {
  for (size_t i = 0; i < kOps; ++i)
    if (s == kOpNames[i]) return OpKind(i);
  return std::nullopt;
}

const Tensor* Graph::tensor(const std::string& n) const {
  for (const Tensor& t : tensors)
    if (t.name == n) return &t;
  return nullptr;
}

const Node* Graph::node(const std::string& n) const {
  for (const Node& x : nodes)
    if (x.name == n) return &x;
  return nullptr;
}

int Graph::producer(const std::string& t) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].output == t) return int(i);
  return -1;
}

}  // namespace at
