// The autotiler command run in memory, for the tests: its exit code and what it printed on
// each stream (cli::run_main with string streams).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace at::test {

struct CliOut {
  int rc;
  std::string out, err;
};

inline CliOut run_cli(const std::vector<std::string>& args) {
  std::ostringstream o, e;
  const int rc = cli::run_main(args, o, e);
  return {rc, o.str(), e.str()};
}

}  // namespace at::test
