#include "front/diag.h"

namespace at {

Diag::Diag(std::string file, const std::string& text) : file_(std::move(file)) {
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines_.push_back(line);
    start = end + 1;
  }
}

Loc Diag::loc(int line0, int col0) const {
  Loc l;
  l.file = file_;
  if (line0 >= 0 && col0 >= 0) {
    l.line = line0 + 1;
    l.col = col0 + 1;
  }
  return l;
}

bool Diag::error(const Loc& loc, const std::string& msg) {
  std::string line;
  if (loc.line >= 1 && size_t(loc.line) <= lines_.size()) line = lines_[size_t(loc.line - 1)];
  out_ += format_diag(loc, msg, line);
  return false;
}

std::string format_diag(const Loc& loc, const std::string& msg, const std::string& line_text) {
  std::string s = loc.file;
  if (loc.line > 0) s += ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col);
  s += ": error: " + msg + "\n";
  if (loc.line > 0) {
    s += line_text + "\n";
    // Tabs are copied so the caret lines up whatever the tab width.
    std::string caret;
    for (int i = 0; i + 1 < loc.col; ++i)
      caret += (size_t(i) < line_text.size() && line_text[size_t(i)] == '\t') ? '\t' : ' ';
    s += caret + "^\n";
  }
  return s;
}

}  // namespace at
