#include "cli/commands.h"

#include "at_version.h"

namespace at::cli {

#define AT_COMMAND(name, summary) \
  int cmd_##name(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
#include "cli/commands.def"
#undef AT_COMMAND

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
#define AT_COMMAND(name, summary) {#name, summary, cmd_##name},
#include "cli/commands.def"
#undef AT_COMMAND
  };
  return table;
}

namespace {

void usage(std::ostream& os) {
  os << "usage: autotiler COMMAND [ARGS...]\n"
        "       autotiler COMMAND --help\n"
        "       autotiler --version\n\n"
        "commands:\n";
  size_t w = 0;
  for (const Command& c : commands()) w = std::max(w, std::string(c.name).size());
  for (const Command& c : commands())
    os << "  " << c.name << std::string(w + 2 - std::string(c.name).size(), ' ') << c.summary
       << "\n";
  os << "\nexit status: 0 success, 1 error in the input (located message), 2 usage error\n";
}

}  // namespace

int run_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    usage(err);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(out);
    return 0;
  }
  if (args[0] == "--version") {
    out << "autotiler " << AT_VERSION << "\n";
    return 0;
  }
  for (const Command& c : commands())
    if (args[0] == c.name)
      return c.run(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  err << "autotiler: unknown command '" << args[0] << "'\n\n";
  usage(err);
  return 2;
}

}  // namespace at::cli
