// Typed, checked access to a node's attributes. Every attribute read is marked; after the op
// has read what it understands, unread() names the first attribute it does not support, so
// an unknown attribute is an error, never silently ignored.
#pragma once

#include <onnx/onnx_pb.h>

#include <cstdint>
#include <string>
#include <vector>

#include "front/onnx/tensor.h"

namespace at::onnx_in {

class Attrs {
 public:
  explicit Attrs(const onnx::NodeProto& n);
  bool has(const char* name) const { return find(name) != nullptr; }
  // Each getter returns false (with *why) when the attribute exists with another type; a
  // missing attribute leaves *v at its default and returns true.
  bool get_int(const char* name, int64_t* v, std::string* why);
  bool get_ints(const char* name, std::vector<int64_t>* v, std::string* why);
  bool get_float(const char* name, float* v, std::string* why);
  bool get_floats(const char* name, std::vector<float>* v, std::string* why);
  bool get_string(const char* name, std::string* v, std::string* why);
  bool get_tensor(const char* name, Dense* v, std::string* why);
  // The first attribute no getter asked for, or nullptr.
  const onnx::AttributeProto* unread() const;

 private:
  const onnx::AttributeProto* find(const char* name) const;
  const onnx::AttributeProto* take(const char* name, onnx::AttributeProto::AttributeType type,
                                   std::string* why, bool* bad);
  const onnx::NodeProto& n_;
  std::vector<bool> read_;
};

}  // namespace at::onnx_in
