#include "flow/toolchain.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include "flow/flow_config.h"
#include "flow/process.h"

namespace at {

namespace {

// key=value lines.
std::vector<std::pair<std::string, std::string>> key_values(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> kv;
  size_t p = 0;
  while (p < text.size()) {
    size_t q = text.find('\n', p);
    if (q == std::string::npos) q = text.size();
    const std::string line = text.substr(p, q - p);
    p = q + 1;
    const size_t eq = line.find('=');
    if (eq != std::string::npos) kv.push_back({line.substr(0, eq), line.substr(eq + 1)});
  }
  return kv;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

// The build tree's autotiler_flow.txt, its {build} and {source} resolved: found from
// $AT_BUILD_DIR, else from the running executable's folder upwards (every program of the
// build tree lives below its root). An installed autotiler finds the install tree's file
// the same way, below its prefix (AT_FLOW_INSTALLED_CONFIG_FILE), {build} being the prefix.
struct FlowConfig {
  bool found = false;
  std::string root, file;
  std::vector<std::pair<std::string, std::string>> kv;
  std::string get(const std::string& k) const {
    for (const auto& e : kv)
      if (e.first == k) return e.second;
    return "";
  }
};

const FlowConfig& flow_config() {
  static const FlowConfig c = [] {
    FlowConfig f;
    std::vector<std::string> dirs;
    if (const char* e = std::getenv("AT_BUILD_DIR"); e && *e) {
      dirs.push_back(e);
    } else {
      char buf[4096];
      const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
      std::string d = n > 0 ? std::string(buf, size_t(n)) : std::string();
      for (size_t s = d.rfind('/'); s != std::string::npos && s > 0; s = d.rfind('/')) {
        d.resize(s);
        dirs.push_back(d);
      }
    }
    for (const std::string& d : dirs) {
      std::string text;
      for (const char* name : {AT_FLOW_CONFIG_FILE, AT_FLOW_INSTALLED_CONFIG_FILE}) {
        if (!read_file(d + "/" + name, &text)) continue;
        f.found = true;
        f.root = d;
        f.file = d + "/" + name;
        f.kv = key_values(text);
        break;
      }
      if (f.found) break;
    }
    if (!f.found) return f;
    std::string src = f.get("source");
    src = src.empty() || src == "." ? f.root : f.root + "/" + src;
    for (auto& e : f.kv)
      e.second = replace_all(replace_all(e.second, "{build}", f.root), "{source}", src);
    return f;
  }();
  return c;
}

bool need_config(std::string* err) {
  if (flow_config().found) return true;
  *err = std::string("cannot find the build tree's ") + AT_FLOW_CONFIG_FILE +
         " or the install tree's " + AT_FLOW_INSTALLED_CONFIG_FILE +
         " above this program (set AT_BUILD_DIR to the build folder)";
  return false;
}

std::string gap8_config_path() {
  return flow_config().get("gap8_config");
}

struct Gap8Flags {
  std::string cc;
  std::vector<std::string> cflags, ldflags, libs, pmsis_cflags, pmsis_libs;
};

bool read_gap8_flags(Gap8Flags* f, std::string* err) {
  std::string text;
  if (!need_config(err)) return false;
  if (!read_file(gap8_config_path(), &text)) {
    *err = "the GAP8 guest build has not written " + gap8_config_path() +
           " (build the gap8_guest target first)";
    return false;
  }
  // The install tree's file names the prefix as {build}; the build tree's has full paths.
  for (auto [k, v] : key_values(text)) {
    v = replace_all(v, "{build}", flow_config().root);
    if (k == "cc")
      f->cc = v;
    else if (k == "cflags")
      f->cflags = split_words(v);
    else if (k == "ldflags")
      f->ldflags = split_words(v);
    else if (k == "libs")
      f->libs = split_words(v);
    else if (k == "pmsis_cflags")
      f->pmsis_cflags = split_words(v);
    else if (k == "pmsis_libs")
      f->pmsis_libs = split_words(v);
  }
  if (f->cc.empty()) {
    *err = gap8_config_path() + ": no cc= line";
    return false;
  }
  return true;
}

}  // namespace

std::string emulator_path() {
  const char* e = std::getenv("AT_GAP8_EMU");
  return e && *e ? e : flow_config().get("emu");
}

bool target_available(Target target, std::string* why) {
  if (!need_config(why)) return false;
  if (target == Target::kHost) return true;
  struct stat sb;
  const std::string emu = emulator_path();
  if (emu.empty() || stat(emu.c_str(), &sb) != 0) {
    *why = "the emulator is not built (" + emu + ")";
    return false;
  }
  if (stat(gap8_config_path().c_str(), &sb) != 0) {
    *why = "the GAP8 guest build is missing (" + gap8_config_path() + ")";
    return false;
  }
  return true;
}

bool build_program(Target target, bool pmsis, const std::string& src_dir,
                   const std::vector<GeneratedFile>& files, const std::string& work_dir,
                   std::string* program, std::string* err) {
  std::vector<std::string> srcs;
  for (const GeneratedFile& f : files)
    if (f.name.size() > 2 && f.name.compare(f.name.size() - 2, 2, ".c") == 0)
      srcs.push_back(src_dir + "/" + f.name);
  std::vector<std::string> argv;
  // Generated code must compile cleanly: warnings are emitter bugs.
  const std::vector<std::string> strict = {"-Wall", "-Wextra", "-Werror", "-Wshadow"};
  if (target == Target::kHost) {
    if (!need_config(err)) return false;
    const FlowConfig& fc = flow_config();
    *program = work_dir + "/program";
    argv.push_back(fc.get("host_cc"));
    for (const std::string& w : split_words(fc.get("host_cflags"))) argv.push_back(w);
    if (pmsis)
      for (const std::string& w : split_words(fc.get("pmsis_host_cflags"))) argv.push_back(w);
    for (const std::string& w : strict) argv.push_back(w);
    argv.push_back("-I" + src_dir);
    for (const std::string& s : srcs) argv.push_back(s);
    if (pmsis)
      for (const std::string& w : split_words(fc.get("pmsis_host_libs"))) argv.push_back(w);
    for (const std::string& w : split_words(fc.get("host_libs"))) argv.push_back(w);
    // PMSIS holds L1 and L2 addresses in uint32_t: the runtime's arenas (static) must lie
    // in the low 4 GB, as they do in an executable that is not position-independent.
    if (pmsis) argv.push_back("-no-pie");
  } else {
    Gap8Flags f;
    if (!read_gap8_flags(&f, err)) return false;
    *program = work_dir + "/program.elf";
    argv.push_back(f.cc);
    for (const std::string& w : f.cflags) argv.push_back(w);
    if (pmsis)
      for (const std::string& w : f.pmsis_cflags) argv.push_back(w);
    for (const std::string& w : strict) argv.push_back(w);
    argv.push_back("-I" + src_dir);
    for (const std::string& s : srcs) argv.push_back(s);
    for (const std::string& w : f.ldflags) argv.push_back(w);
    if (pmsis)
      for (const std::string& w : f.pmsis_libs) argv.push_back(w);
    for (const std::string& w : f.libs) argv.push_back(w);
  }
  argv.push_back("-o");
  argv.push_back(*program);
  ProcessResult pr;
  // The compiler's own temporary files go into the work folder, which a signal removes.
  if (!run_process(argv, {"TMPDIR=" + work_dir}, work_dir, &pr, err)) return false;
  if (pr.status != 0) {
    *err = "building the generated code failed:\n" + command_line(argv) + "\n" + pr.out + pr.err;
    return false;
  }
  return true;
}

}  // namespace at
