// Helpers shared by the explore tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "explore/explore_input.h"
#include "explore/quadrotor.h"

namespace at::explore::test {

inline std::string ReadText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::string FixturePath(const std::string& name) {
  return std::string(AT_EXPLORE_TEST_DIR) + "/" + name;
}

inline ExploreInput LoadFixture(const std::string& name) {
  ExploreInput in;
  std::string err;
  if (!ParseExploreJson(ReadText(FixturePath(name)), name, &in, &err)) in.graph_name = err;
  return in;
}

inline ExploreOptions DefaultOptions() {
  ExploreOptions o;
  o.urdf_text = DefaultUrdf();
  return o;
}

}  // namespace at::explore::test
