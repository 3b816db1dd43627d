// A small JSON writer: keys in the order written (deterministic), two-space indentation.
//
//   Json j(os); j.begin_object(); j.key("macs"); j.value(int64_t(8000000)); j.end_object();
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace at::cli {

class Json {
 public:
  explicit Json(std::ostream& os) : os_(os) {}
  ~Json();  // ends the document with a newline
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  void key(const std::string& k);
  void value(const std::string& s);
  void value(const char* s) { value(std::string(s)); }
  void value(int64_t v);
  void value(int v) { value(int64_t(v)); }
  void value(uint32_t v) { value(int64_t(v)); }
  void value(double v);
  void value(bool v);
  // key + value in one call.
  template <typename T>
  void field(const std::string& k, const T& v) {
    key(k);
    value(v);
  }

 private:
  void before_value();
  void newline();
  std::ostream& os_;
  struct Level {
    bool array;
    int count;
  };
  std::vector<Level> stack_;
  bool after_key_ = false;
};

std::string json_escape(const std::string& s);

}  // namespace at::cli
