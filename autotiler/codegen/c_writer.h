// A small writer for readable C: lines, comment blocks, and indentation that only changes
// through open_scope()/close_scope(), so emitted code is always consistently indented.
#pragma once

#include <string>

namespace at {

class CWriter {
 public:
  // A line at the current indentation (an empty string gives an empty line).
  void line(const std::string& s);
  // "/* text */" lines; text may hold several lines separated by '\n'.
  void comment(const std::string& text);
  // `head {` then one level deeper; close_scope() writes `}` + tail.
  void open_scope(const std::string& head);
  void close_scope(const std::string& tail = "");
  void blank() { line(""); }
  const std::string& str() const { return out_; }
  int depth() const { return depth_; }

 private:
  std::string out_;
  int depth_ = 0;
};

// printf-style formatting into a std::string.
std::string strf(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Text from input files (names, paths) as it may appear in emitted C. c_string: a C string
// literal, quotes included, whose value is the text byte for byte (escapes for quotes,
// backslashes, '?' against trigraphs, control and non-ASCII bytes). comment_text: the text
// inside a block comment on one line (control bytes escaped, no comment start or end).
// CWriter::comment applies comment_text's comment rule to every line it writes.
std::string c_string(const std::string& text);
std::string comment_text(const std::string& text);

// A C identifier made of a name: letters, digits and '_'; lower-case; never empty.
std::string c_ident(const std::string& name);
std::string upper(const std::string& s);

}  // namespace at
