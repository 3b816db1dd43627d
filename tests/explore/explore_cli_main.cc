// `autotiler explore` on its own, for tests and for trying the report without the full CLI.
#include <iostream>
#include <string>
#include <vector>

namespace at::cli {
int cmd_explore(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
}

int main(int argc, char** argv) {
  return at::cli::cmd_explore(std::vector<std::string>(argv + 1, argv + argc), std::cout,
                              std::cerr);
}
