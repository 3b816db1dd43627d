// The front end: graph file -> verified Graph with inferred shapes and shifts.
//
// parse_graph_* reads the YAML graph format (docs/graph-format.md), checks every key and
// type, then verifies the graph (names, edges, kernel compositions, kernel parameters,
// fractional bits, 32-bit sizes) and infers each tensor's shape and each node's shift.
// Nothing of yaml-cpp escapes: every failure is a located diagnostic in err.
#pragma once

#include <string>

#include "ir/graph.h"

namespace at {

// Parses, verifies and infers shapes. On failure err holds the diagnostics, each
// "file:line:col: error: message\n<source line>\n<caret line>\n".
bool parse_graph_file(const std::string& path, Graph* g, std::string* err);
bool parse_graph_text(const std::string& text, const std::string& file_name, Graph* g,
                      std::string* err);

// A copy of g with every accumulating node (conv, linear) set to arithmetic mode m.
Graph with_mode(const Graph& g, Mode m);

}  // namespace at
