#include "app/csv.h"

namespace at::app {

void csv_row(std::ostream& os, const std::vector<std::string>& fields) {
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) os << ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      os << f;
      continue;
    }
    os << '"';
    for (char c : f) {
      if (c == '"') os << '"';
      os << c;
    }
    os << '"';
  }
  os << '\n';
}

bool open_csv(const std::string& path, const std::vector<std::string>& header, OutputFile* f,
              std::string* err) {
  if (path.empty()) return true;
  if (!f->open(path, err)) {
    *err += "\n";
    return false;
  }
  csv_row(f->stream(), header);
  return true;
}

}  // namespace at::app
