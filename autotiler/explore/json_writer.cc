#include "explore/json_writer.h"

#include <cmath>
#include <cstdio>

namespace at {
namespace explore {

std::string JsonWriter::FormatNumber(double v) {
  if (!std::isfinite(v)) return "null";
  if (v == 0) return "0";  // also folds -0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return buf;
}

void JsonWriter::Key(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    out_ += "\n" + std::string(2 * first_.size(), ' ');
  }
  if (key) {
    out_ += "\"" + std::string(key) + "\": ";
  }
}

void JsonWriter::BeginObject(const char* key) {
  Key(key);
  out_ += "{";
  first_.push_back(true);
}

void JsonWriter::EndObject() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += "\n" + std::string(2 * first_.size(), ' ');
  out_ += "}";
}

void JsonWriter::BeginArray(const char* key) {
  Key(key);
  out_ += "[";
  first_.push_back(true);
}

void JsonWriter::EndArray() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += "\n" + std::string(2 * first_.size(), ' ');
  out_ += "]";
}

void JsonWriter::Num(const char* key, double v) {
  Key(key);
  out_ += FormatNumber(v);
}

void JsonWriter::Int(const char* key, int64_t v) {
  Key(key);
  out_ += std::to_string(v);
}

void JsonWriter::Bool(const char* key, bool v) {
  Key(key);
  out_ += v ? "true" : "false";
}

void JsonWriter::Str(const char* key, const std::string& v) {
  Key(key);
  out_ += "\"";
  for (char c : v) {
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out_ += buf;
        } else {
          out_ += c;
        }
    }
  }
  out_ += "\"";
}

std::string JsonWriter::Take() {
  std::string s;
  s.swap(out_);
  s += "\n";
  return s;
}

}  // namespace explore
}  // namespace at
