// Located diagnostics: "file:line:col: error: message", the source line and a caret.
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"

namespace at {

// Collects errors against one source text, so every message can quote its line.
class Diag {
 public:
  Diag(std::string file, const std::string& text);
  // Records an error; always returns false so callers can `return d->error(...)`.
  bool error(const Loc& loc, const std::string& msg);
  bool ok() const { return out_.empty(); }
  const std::string& str() const { return out_; }
  // Adds already formatted diagnostics (of another file).
  void append(const std::string& formatted) { out_ += formatted; }
  Loc loc(int line0, int col0) const;  // from yaml-cpp's 0-based marks; negative: unknown
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> lines_;
  std::string out_;
};

// One diagnostic, formatted; line is shown (with a caret under col) when known.
std::string format_diag(const Loc& loc, const std::string& msg, const std::string& line_text);

}  // namespace at
