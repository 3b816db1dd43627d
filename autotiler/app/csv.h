// A minimal CSV writer (RFC 4180 quoting) for per-frame results.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace at::app {

// Writes one row; fields with a comma, quote or newline are quoted, quotes doubled.
void csv_row(std::ostream& os, const std::vector<std::string>& fields);

}  // namespace at::app
