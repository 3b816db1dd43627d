// A minimal CSV writer (RFC 4180 quoting) for per-frame results.
#pragma once

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "flow/output_file.h"

namespace at::app {

// Writes one row; fields with a comma, quote or newline are quoted, quotes doubled.
void csv_row(std::ostream& os, const std::vector<std::string>& fields);

// Opens path for writing and writes the header row; an empty path opens nothing and
// succeeds. On failure err says which file. The file appears at path on f->commit() only
// (flow/output_file.h): an error or a signal before leaves no partial CSV.
bool open_csv(const std::string& path, const std::vector<std::string>& header, OutputFile* f,
              std::string* err);

}  // namespace at::app
