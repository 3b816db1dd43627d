#include "json/json.h"

#include <cstdio>
#include <cstdlib>

namespace at::json {

namespace {

// The token reads back as exactly the double nlohmann printed (it prints a round-trip
// decimal, not always the shortest one, with ".0" on whole numbers), so "%.*g" of the token
// is "%.*g" of the double.
std::string format_double(const std::string& token, int digits) {
  const double d = std::strtod(token.c_str(), nullptr);
  if (d == 0) return "0";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, d);
  return buf;
}

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

}  // namespace

std::string dump(const Value& v, int digits) {
  const std::string s = v.dump(2, ' ', false, Value::error_handler_t::replace);
  // Outside strings, a number token with a '.' or an exponent is a double (nlohmann never
  // prints an integer that way); reprint it with the document's precision.
  std::string o;
  o.reserve(s.size() + 1);
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '"') {
      const size_t start = i++;
      while (s[i] != '"') i += s[i] == '\\' ? 2 : 1;
      ++i;
      o.append(s, start, i - start);
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      size_t end = i;
      while (end < s.size() && is_number_char(s[end])) ++end;
      const std::string token = s.substr(i, end - i);
      o += token.find_first_of(".eE") == std::string::npos ? token : format_double(token, digits);
      i = end;
    } else {
      o += c;
      ++i;
    }
  }
  return o + "\n";
}

}  // namespace at::json
