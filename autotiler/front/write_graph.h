// The graph writer: a verified Graph as a readable graph file (docs/graph-format.md), such
// that parse_graph_text(write_graph(g)) gives g again (locations aside). The importer and the
// quantiser write their graphs with it. Every attribute that differs from its default is
// written (pairs and quadruples only where the sides differ), every tensor format explicitly,
// the outputs always; an `extends` graph is written whole.
#pragma once

#include <string>

#include "ir/graph.h"

namespace at {

std::string write_graph(const Graph& g);

// A name as a YAML scalar: plain when that reads back as the same string, else quoted.
std::string yaml_name(const std::string& s);
// A float32 value that reads back exactly (%.9g; .inf, -.inf).
std::string yaml_real(float v);

}  // namespace at
