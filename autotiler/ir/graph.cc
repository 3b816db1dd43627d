#include "ir/graph.h"

namespace at {

std::string to_string(const Shape& s) {
  return std::to_string(s.c) + "x" + std::to_string(s.h) + "x" + std::to_string(s.w);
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
