// The subcommand table (commands.def) and the entry point main() calls.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace at::cli {

using CommandFn = int (*)(const std::vector<std::string>& args, std::ostream& out,
                          std::ostream& err);
struct Command {
  const char* name;
  const char* summary;
  CommandFn run;
};
const std::vector<Command>& commands();

// Runs `autotiler ARGS...` (args excludes the program name); returns the exit code.
int run_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace at::cli
