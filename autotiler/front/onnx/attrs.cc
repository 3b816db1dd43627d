#include "front/onnx/attrs.h"

#include <cstring>

#include "front/onnx/onnx_diag.h"

namespace at::onnx_in {
namespace {

const char* type_name(int t) {
  switch (t) {
    case onnx::AttributeProto::FLOAT:
      return "FLOAT";
    case onnx::AttributeProto::INT:
      return "INT";
    case onnx::AttributeProto::STRING:
      return "STRING";
    case onnx::AttributeProto::TENSOR:
      return "TENSOR";
    case onnx::AttributeProto::GRAPH:
      return "GRAPH";
    case onnx::AttributeProto::FLOATS:
      return "FLOATS";
    case onnx::AttributeProto::INTS:
      return "INTS";
    case onnx::AttributeProto::STRINGS:
      return "STRINGS";
    default:
      return "another type";
  }
}

}  // namespace

Attrs::Attrs(const onnx::NodeProto& n) : n_(n), read_(size_t(n.attribute_size()), false) {}

const onnx::AttributeProto* Attrs::find(const char* name) const {
  for (const onnx::AttributeProto& a : n_.attribute())
    if (a.name() == name) return &a;
  return nullptr;
}

const onnx::AttributeProto* Attrs::take(const char* name, onnx::AttributeProto::AttributeType type,
                                        std::string* why, bool* bad) {
  *bad = false;
  for (int k = 0; k < n_.attribute_size(); ++k) {
    const onnx::AttributeProto& a = n_.attribute(k);
    if (a.name() != name) continue;
    read_[size_t(k)] = true;
    // Writers may leave `type` unset (0); then the field that holds a value decides.
    const int t = a.type();
    if (t != type && t != onnx::AttributeProto::UNDEFINED) {
      *why = std::string("attribute '") + name + "' must be " + type_name(type) + ", not " +
             type_name(t);
      *bad = true;
      return nullptr;
    }
    return &a;
  }
  return nullptr;
}

bool Attrs::get_int(const char* name, int64_t* v, std::string* why) {
  bool bad;
  const onnx::AttributeProto* a = take(name, onnx::AttributeProto::INT, why, &bad);
  if (a) *v = a->i();
  return !bad;
}

bool Attrs::get_ints(const char* name, std::vector<int64_t>* v, std::string* why) {
  bool bad;
  const onnx::AttributeProto* a = take(name, onnx::AttributeProto::INTS, why, &bad);
  if (a) v->assign(a->ints().begin(), a->ints().end());
  return !bad;
}

bool Attrs::get_float(const char* name, float* v, std::string* why) {
  bool bad;
  const onnx::AttributeProto* a = take(name, onnx::AttributeProto::FLOAT, why, &bad);
  if (a) *v = a->f();
  return !bad;
}

bool Attrs::get_floats(const char* name, std::vector<float>* v, std::string* why) {
  bool bad;
  const onnx::AttributeProto* a = take(name, onnx::AttributeProto::FLOATS, why, &bad);
  if (a) v->assign(a->floats().begin(), a->floats().end());
  return !bad;
}

bool Attrs::get_string(const char* name, std::string* v, std::string* why) {
  bool bad;
  const onnx::AttributeProto* a = take(name, onnx::AttributeProto::STRING, why, &bad);
  if (a) *v = a->s();
  return !bad;
}

bool Attrs::get_tensor(const char* name, Dense* v, std::string* why) {
  bool bad;
  const onnx::AttributeProto* a = take(name, onnx::AttributeProto::TENSOR, why, &bad);
  if (bad) return false;
  if (!a) return true;
  std::string w;
  if (!from_proto(a->t(), v, &w)) {
    *why = std::string("attribute '") + name + "': " + w;
    return false;
  }
  return true;
}

const onnx::AttributeProto* Attrs::unread() const {
  for (int k = 0; k < n_.attribute_size(); ++k)
    if (!read_[size_t(k)]) return &n_.attribute(k);
  return nullptr;
}

}  // namespace at::onnx_in
