#include "cli/args.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

namespace at::cli {

Args::Args(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

void Args::positional(const std::string& name, const std::string& help, std::string* out) {
  Spec s{name, "", help, Spec::kPositional};
  s.s = out;
  specs_.push_back(s);
}

void Args::option(const std::string& name, const std::string& metavar, const std::string& help,
                  std::string* out) {
  Spec s{name, metavar, help, Spec::kString};
  s.s = out;
  specs_.push_back(s);
}

void Args::option_choice(const std::string& name, const std::string& metavar,
                         const std::string& help, const std::vector<std::string>& choices,
                         std::string* out) {
  Spec s{name, metavar, help, Spec::kString};
  s.s = out;
  s.choices = choices;
  specs_.push_back(s);
}

void Args::option_int(const std::string& name, const std::string& metavar, const std::string& help,
                      int64_t lo, int64_t hi, int64_t* out) {
  Spec s{name, metavar, help, Spec::kInt};
  s.i = out;
  s.lo = lo;
  s.hi = hi;
  specs_.push_back(s);
}

void Args::flag(const std::string& name, const std::string& help, bool* out) {
  Spec s{name, "", help, Spec::kFlag};
  s.b = out;
  specs_.push_back(s);
}

bool Args::given(const std::string& name) const {
  for (const Spec& s : specs_)
    if (s.name == name) return s.seen;
  return false;
}

std::string Args::usage() const {
  std::string u = "usage: autotiler " + command_;
  for (const Spec& s : specs_)
    if (s.kind == Spec::kPositional) u += " " + s.name;
  for (const Spec& s : specs_) {
    if (s.kind == Spec::kPositional) continue;
    u += " [" + s.name + (s.metavar.empty() ? "" : " " + s.metavar) + "]";
  }
  u += "\n\n" + summary_ + "\n\n";
  size_t w = 6;
  for (const Spec& s : specs_)
    w = std::max(w, s.name.size() + (s.metavar.empty() ? 0 : s.metavar.size() + 1));
  auto line = [&](const std::string& left, const std::string& help) {
    u += "  " + left + std::string(w + 2 - left.size(), ' ') + help + "\n";
  };
  for (const Spec& s : specs_)
    if (s.kind == Spec::kPositional) line(s.name, s.help);
  for (const Spec& s : specs_)
    if (s.kind != Spec::kPositional)
      line(s.name + (s.metavar.empty() ? "" : " " + s.metavar), s.help);
  line("--help", "print this help");
  line("--", "the arguments after it are not options (a file name starting with -)");
  if (!epilog_.empty()) u += "\n" + epilog_;
  return u;
}

int Args::fail(std::ostream& err, const std::string& msg) const {
  err << "autotiler " << command_ << ": " << msg << "\n"
      << "(see autotiler " << command_ << " --help)\n";
  return 2;
}

int Args::check_applies(const std::vector<Applies>& table, std::ostream& err) const {
  for (const Applies& a : table)
    if (!a.applies && given(a.option))
      return fail(err, "option " + a.option + " applies only " + a.when);
  return -1;
}

int Args::parse(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  size_t next_pos = 0;
  bool options_done = false;  // after "--" every argument is a positional
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!options_done && a == "--") {
      options_done = true;
      continue;
    }
    if (!options_done && (a == "--help" || a == "-h")) {
      out << usage();
      return 0;
    }
    if (!options_done && a.size() > 1 && a[0] == '-') {
      const size_t eq = a.find('=');
      const std::string name = a.substr(0, eq);
      Spec* spec = nullptr;
      for (Spec& s : specs_)
        if (s.kind != Spec::kPositional && s.name == name) spec = &s;
      if (!spec) return fail(err, "unknown option '" + name + "'");
      if (spec->seen) return fail(err, "option " + name + " given twice");
      spec->seen = true;
      if (spec->kind == Spec::kFlag) {
        if (eq != std::string::npos) return fail(err, "option " + name + " takes no value");
        *spec->b = true;
        continue;
      }
      std::string v;
      if (eq != std::string::npos) {
        v = a.substr(eq + 1);
      } else {
        if (i + 1 >= args.size()) return fail(err, "option " + name + " needs a value");
        v = args[++i];
      }
      if (spec->kind == Spec::kString) {
        if (v.empty()) return fail(err, "option " + name + " needs a non-empty value");
        const std::vector<std::string>& c = spec->choices;
        if (!c.empty() && std::find(c.begin(), c.end(), v) == c.end()) {
          std::string list;
          for (const std::string& x : c) list += (list.empty() ? "" : ", ") + x;
          return fail(err, "option " + name + " takes one of " + list + ", got '" + v + "'");
        }
        *spec->s = v;
      } else {
        char* end = nullptr;
        errno = 0;
        const long long x = std::strtoll(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || errno == ERANGE || x < spec->lo || x > spec->hi)
          return fail(err, "option " + name + " needs an integer in " + std::to_string(spec->lo) +
                               ".." + std::to_string(spec->hi) + ", got '" + v + "'");
        *spec->i = x;
      }
      continue;
    }
    Spec* spec = nullptr;
    size_t k = 0;
    for (Spec& s : specs_)
      if (s.kind == Spec::kPositional && k++ == next_pos) spec = &s;
    if (!spec) return fail(err, "unexpected argument '" + a + "'");
    if (a.empty()) return fail(err, spec->name + " is empty");
    *spec->s = a;
    spec->seen = true;
    ++next_pos;
  }
  for (const Spec& s : specs_)
    if (s.kind == Spec::kPositional && !s.seen) return fail(err, "missing " + s.name);
  return -1;
}

}  // namespace at::cli
