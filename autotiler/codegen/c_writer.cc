#include "codegen/c_writer.h"

#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <vector>

namespace at {

void CWriter::line(const std::string& s) {
  if (!s.empty()) out_.append(size_t(depth_) * 2, ' ');
  out_ += s;
  out_ += '\n';
}

namespace {

// "*/" would end the comment and "/*" inside one is a warning: a backslash between their
// characters keeps what the text says.
std::string without_comment_marks(const std::string& s) {
  std::string r;
  for (size_t i = 0; i < s.size(); ++i) {
    r += s[i];
    if (i + 1 < s.size() && ((s[i] == '*' && s[i + 1] == '/') || (s[i] == '/' && s[i + 1] == '*')))
      r += '\\';
  }
  return r;
}

// Control bytes and DEL as three-digit octal escapes.
void escape_byte(unsigned char u, std::string* r) {
  char b[8];
  std::snprintf(b, sizeof b, "\\%03o", u);
  *r += b;
}

}  // namespace

std::string c_string(const std::string& text) {
  std::string r = "\"";
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\' || c == '?') {
      r += '\\';
      r += c;
    } else if (u < 0x20 || u >= 0x7f) {
      escape_byte(u, &r);
    } else {
      r += c;
    }
  }
  return r + "\"";
}

std::string comment_text(const std::string& text) {
  std::string r;
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      escape_byte(u, &r);
    else
      r += c;
  }
  return without_comment_marks(r);
}

void CWriter::comment(const std::string& text) {
  std::vector<std::string> lines;
  size_t p = 0;
  while (true) {
    size_t q = text.find('\n', p);
    lines.push_back(
        without_comment_marks(text.substr(p, q == std::string::npos ? std::string::npos : q - p)));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  if (lines.size() == 1) {
    line("/* " + lines[0] + " */");
    return;
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string l = (i == 0 ? "/* " : " * ") + lines[i];
    while (!l.empty() && l.back() == ' ') l.pop_back();
    if (i + 1 == lines.size()) l += " */";
    line(l);
  }
}

void CWriter::open_scope(const std::string& head) {
  line(head.empty() ? "{" : head + " {");
  ++depth_;
}

void CWriter::close_scope(const std::string& tail) {
  --depth_;
  line("}" + tail);
}

std::string strf(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  char buf[1024];
  int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n < int(sizeof buf)) return std::string(buf, size_t(n < 0 ? 0 : n));
  std::string s(size_t(n) + 1, '\0');
  va_start(ap, fmt);
  std::vsnprintf(&s[0], s.size(), fmt, ap);
  va_end(ap);
  s.resize(size_t(n));
  return s;
}

std::string c_ident(const std::string& name) {
  std::string s;
  for (char c : name) {
    unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) ? char(std::tolower(u)) : '_';
  }
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "n_" + s;
  return s;
}

std::string upper(const std::string& s) {
  std::string r = s;
  for (char& c : r) c = char(std::toupper(static_cast<unsigned char>(c)));
  return r;
}

}  // namespace at
