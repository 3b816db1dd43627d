// Subcommand argument parsing: positionals and --options declared up front, so the usage
// text (--help) and the usage errors come from one declaration.
//
//   cli::Args a("ref", "run the reference executor");
//   std::string graph, weights; bool json = false;
//   a.positional("GRAPH", "graph file", &graph);
//   a.option("--weights", "DIR", "weights directory", &weights);
//   a.flag("--json", "JSON output", &json);
//   if (int rc = a.parse(args, out, err); rc >= 0) return rc;  // --help (0) or usage error (2)
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace at::cli {

class Args {
 public:
  Args(std::string command, std::string summary);
  // A required positional argument, in declaration order.
  void positional(const std::string& name, const std::string& help, std::string* out);
  // --name VALUE or --name=VALUE; *out keeps its value when not given.
  void option(const std::string& name, const std::string& metavar, const std::string& help,
              std::string* out);
  // A string option that takes one of choices; any other value is a usage error.
  void option_choice(const std::string& name, const std::string& metavar, const std::string& help,
                     const std::vector<std::string>& choices, std::string* out);
  // An integer option; out of range or not a number is a usage error.
  void option_int(const std::string& name, const std::string& metavar, const std::string& help,
                  int64_t lo, int64_t hi, int64_t* out);
  void flag(const std::string& name, const std::string& help, bool* out);
  // Free text appended to --help (examples, notes).
  void epilog(const std::string& text) { epilog_ = text; }

  // -1: go on. 0: --help was printed to out. 2: a usage error was printed to err.
  int parse(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
  // The options a command reads only in some cases (a target, a mode, another option): one
  // table per command, checked after parse(). An option given where it does not apply is a
  // usage error naming when it does, never silently ignored.
  //   a.check_applies({{"--mhz", target == "emu", "with --target emu"}}, err)
  struct Applies {
    std::string option;
    bool applies;
    std::string when;  // "with --target emu"
  };
  // -1: go on. 2: a usage error was printed to err.
  int check_applies(const std::vector<Applies>& table, std::ostream& err) const;
  // Whether an option or flag was given on the command line.
  bool given(const std::string& name) const;
  std::string usage() const;

 private:
  struct Spec {
    std::string name, metavar, help;
    enum Kind { kPositional, kString, kInt, kFlag } kind;
    std::string* s = nullptr;
    int64_t* i = nullptr;
    bool* b = nullptr;
    int64_t lo = 0, hi = 0;
    std::vector<std::string> choices = {};  // kString: empty means any value
    bool seen = false;
  };
  int fail(std::ostream& err, const std::string& msg) const;
  std::string command_, summary_, epilog_;
  std::vector<Spec> specs_;
};

}  // namespace at::cli
