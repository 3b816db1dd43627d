// A small streaming JSON writer with deterministic formatting: keys in the order written,
// two-space indentation, numbers with a fixed number of significant digits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace at {
namespace explore {

class JsonWriter {
 public:
  void BeginObject(const char* key = nullptr);
  void EndObject();
  void BeginArray(const char* key = nullptr);
  void EndArray();
  void Num(const char* key, double v);  // NaN and infinities become null
  void Int(const char* key, int64_t v);
  void Str(const char* key, const std::string& v);
  void Bool(const char* key, bool v);
  // Array elements (key = nullptr).
  void Num(double v) { Num(nullptr, v); }
  void Str(const std::string& v) { Str(nullptr, v); }
  std::string Take();

  static std::string FormatNumber(double v);  // also used by the HTML writer

 private:
  void Key(const char* key);
  std::string out_;
  std::vector<bool> first_;  // per open scope: no element written yet
};

}  // namespace explore
}  // namespace at
