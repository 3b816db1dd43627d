#include "cli/json.h"

#include <cmath>
#include <cstdio>

namespace at::cli {

std::string json_escape(const std::string& s) {
  std::string o = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"')
      o += "\\\"";
    else if (c == '\\')
      o += "\\\\";
    else if (c == '\n')
      o += "\\n";
    else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

Json::~Json() {
  os_ << "\n";
}

void Json::newline() {
  os_ << "\n" << std::string(2 * stack_.size(), ' ');
}

void Json::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!stack_.empty()) {
    if (stack_.back().count++) os_ << ",";
    newline();
  }
}

void Json::begin_object() {
  before_value();
  os_ << "{";
  stack_.push_back({false, 0});
}

void Json::end_object() {
  const bool any = stack_.back().count > 0;
  stack_.pop_back();
  if (any) newline();
  os_ << "}";
}

void Json::begin_array() {
  before_value();
  os_ << "[";
  stack_.push_back({true, 0});
}

void Json::end_array() {
  const bool any = stack_.back().count > 0;
  stack_.pop_back();
  if (any) newline();
  os_ << "]";
}

void Json::key(const std::string& k) {
  before_value();
  os_ << json_escape(k) << ": ";
  after_key_ = true;
}

void Json::value(const std::string& s) {
  before_value();
  os_ << json_escape(s);
}

void Json::value(int64_t v) {
  before_value();
  os_ << v;
}

void Json::value(double v) {
  before_value();
  if (!std::isfinite(v)) {
    os_ << "null";
    return;
  }
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  os_ << b;
}

void Json::value(bool v) {
  before_value();
  os_ << (v ? "true" : "false");
}

}  // namespace at::cli
