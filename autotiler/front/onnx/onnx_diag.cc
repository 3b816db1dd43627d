#include "front/onnx/onnx_diag.h"

#include <cstdio>

namespace at::onnx_in {

std::string escaped(const std::string& name) {
  constexpr size_t kMaxShown = 80;
  std::string s;
  for (size_t i = 0; i < name.size(); ++i) {
    if (i == kMaxShown) {
      s += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (c < 0x20 || c == 0x7f || c == '\'' || c == '\\') {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      s += b;
    } else {
      s += char(c);
    }
  }
  return s;
}

std::string quoted(const std::string& name) {
  return "'" + escaped(name) + "'";
}

std::string describe(const NodeRef& n) {
  std::string s = n.name.empty() ? "node #" + std::to_string(n.index) : "node " + quoted(n.name);
  return s + " (" + (n.op_type.empty() ? std::string("?") : escaped(n.op_type)) + ", opset " +
         std::to_string(n.opset) + ")";
}

bool OnnxDiag::error(const std::string& msg) {
  out_ += file_ + ": error: " + msg + "\n";
  return false;
}

bool OnnxDiag::node_error(const NodeRef& n, const std::string& msg) {
  out_ += file_ + ": " + describe(n) + ": error: " + msg + "\n";
  return false;
}

bool OnnxDiag::value_error(const char* what, const std::string& name, const std::string& msg) {
  out_ += file_ + ": " + what + " " + quoted(name) + ": error: " + msg + "\n";
  return false;
}

}  // namespace at::onnx_in
