// autotiler: a thin main; the subcommands live in cmd_<name>.cc, listed in commands.def.
#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "flow/interrupt.h"

int main(int argc, char** argv) {
  // A signal removes the temporary folders and partial outputs (flow/interrupt.h).
  at::install_interrupt_cleanup();
  try {
    return at::cli::run_main(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
  } catch (const std::exception& e) {
    // Not a user error: an internal failure that must still not look like a crash.
    std::cerr << "autotiler: internal error: " << e.what() << "\n";
    return 3;
  }
}
