#include "structure_scan.h"

#include <cctype>
#include <cstdint>
#include <regex>
#include <sstream>

namespace at {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string message(const std::string& path, size_t line_index, const std::string& what,
                    const std::string& line) {
  return path + ":" + std::to_string(line_index + 1) + ": " + what + ": " + line;
}

bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

}  // namespace

std::vector<std::string> op_kind_violations(const std::string& path, const std::string& text) {
  static const std::regex kCase(R"(\bcase\s+OpKind\s*::)");
  static const std::regex kMention(R"(\bOpKind\s*::\s*k\w)");
  static const std::regex kMemberDefault(
      R"(^\s*OpKind\s+\w+\s*(=\s*OpKind\s*::\s*k\w+|\{\s*OpKind\s*::\s*k\w+\s*\})\s*;\s*(//.*)?$)");
  const bool header = ends_with(path, ".h");
  std::vector<std::string> out;
  const std::vector<std::string> lines = lines_of(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.find("OpKind") == std::string::npos) continue;  // the regexes are slow
    if (std::regex_search(line, kCase)) {
      out.push_back(message(path, i, "switch on the op kind outside autotiler/ops/", line));
    } else if (std::regex_search(line, kMention) &&
               !(header && std::regex_match(line, kMemberDefault))) {
      out.push_back(message(path, i, "op kind named outside autotiler/ops/", line));
    }
  }
  return out;
}

std::vector<std::string> address_violations(const std::string& path, const std::string& text) {
  static const std::regex kIsaRowPrefix(R"(^\s*\{\s*"[^"]*"\s*,\s*$)");
  const bool isa_table = path == "runtime/emu/isa.cc";
  std::vector<std::string> out;
  const std::vector<std::string> lines = lines_of(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    for (size_t p = 0; p + 1 < line.size(); ++p) {
      if (line[p] != '0' || (line[p + 1] != 'x' && line[p + 1] != 'X')) continue;
      if (p > 0 && is_ident_char(line[p - 1])) continue;
      // The literal's value, with C++14 digit separators; more than 8 significant digits is
      // above the range whatever they are.
      uint64_t value = 0;
      int significant = 0;
      size_t q = p + 2;
      for (; q < line.size() &&
             (std::isxdigit(static_cast<unsigned char>(line[q])) || line[q] == '\'');
           ++q) {
        if (line[q] == '\'') continue;
        const int digit = std::isdigit(static_cast<unsigned char>(line[q]))
                              ? line[q] - '0'
                              : std::tolower(static_cast<unsigned char>(line[q])) - 'a' + 10;
        if (significant > 0 || digit != 0) ++significant;
        if (significant <= 8) value = value * 16 + static_cast<uint64_t>(digit);
      }
      const bool in_range = significant <= 8 && value >= 0x10000000u && value <= 0x1FFFFFFFu;
      const bool isa_encoding = isa_table && std::regex_match(line.substr(0, p), kIsaRowPrefix);
      if (in_range && !isa_encoding) {
        out.push_back(message(
            path, i,
            "address literal " + line.substr(p, q - p) + " outside runtime/emu/address_map.def",
            line));
      }
      p = q - 1;
    }
  }
  return out;
}

}  // namespace at
