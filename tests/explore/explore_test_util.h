// Helpers shared by the explore tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "explore/explore_input.h"
#include "explore/quadrotor.h"

namespace at::explore::test {

inline std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::string fixture_path(const std::string& name) {
  return std::string(AT_EXPLORE_TEST_DIR) + "/" + name;
}

inline ExploreInput load_fixture(const std::string& name) {
  ExploreInput in;
  std::string err;
  if (!parse_explore_json(read_text(fixture_path(name)), name, &in, &err)) in.graph_name = err;
  return in;
}

inline ExploreOptions default_options() {
  ExploreOptions o;
  o.urdf_text = default_urdf();
  return o;
}

}  // namespace at::explore::test
