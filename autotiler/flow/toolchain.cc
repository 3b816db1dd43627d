#include "flow/toolchain.h"

#include <sys/stat.h>

#include <cstdlib>

#include "flow/flow_config.h"
#include "flow/process.h"

namespace at {

namespace {

struct Gap8Flags {
  std::string cc;
  std::vector<std::string> cflags, ldflags, libs;
};

bool read_gap8_flags(Gap8Flags* f, std::string* err) {
  std::string text;
  if (!read_file(AT_FLOW_GAP8_CONFIG, &text)) {
    *err = std::string("the GAP8 guest build has not written ") + AT_FLOW_GAP8_CONFIG +
           " (build the gap8_guest target first)";
    return false;
  }
  size_t p = 0;
  while (p < text.size()) {
    size_t q = text.find('\n', p);
    if (q == std::string::npos) q = text.size();
    const std::string line = text.substr(p, q - p);
    p = q + 1;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    if (k == "cc")
      f->cc = v;
    else if (k == "cflags")
      f->cflags = split_words(v);
    else if (k == "ldflags")
      f->ldflags = split_words(v);
    else if (k == "libs")
      f->libs = split_words(v);
  }
  if (f->cc.empty()) {
    *err = std::string(AT_FLOW_GAP8_CONFIG) + ": no cc= line";
    return false;
  }
  return true;
}

}  // namespace

std::string emulator_path() {
  const char* e = std::getenv("AT_GAP8_EMU");
  return e && *e ? e : AT_FLOW_EMU;
}

bool target_available(Target target, std::string* why) {
  if (target == Target::kHost) return true;
  struct stat sb;
  const std::string emu = emulator_path();
  if (emu.empty() || stat(emu.c_str(), &sb) != 0) {
    *why = "the emulator is not built (" + emu + ")";
    return false;
  }
  if (stat(AT_FLOW_GAP8_CONFIG, &sb) != 0) {
    *why = std::string("the GAP8 guest build is missing (") + AT_FLOW_GAP8_CONFIG + ")";
    return false;
  }
  return true;
}

bool build_program(Target target, const std::string& src_dir,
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
    *program = work_dir + "/program";
    argv.push_back(AT_FLOW_HOST_CC);
    for (const std::string& w : split_words(AT_FLOW_HOST_CFLAGS)) argv.push_back(w);
    for (const std::string& w : strict) argv.push_back(w);
    argv.push_back("-I" + src_dir);
    for (const std::string& s : srcs) argv.push_back(s);
    for (const std::string& w : split_words(AT_FLOW_HOST_LIBS)) argv.push_back(w);
  } else {
    Gap8Flags f;
    if (!read_gap8_flags(&f, err)) return false;
    *program = work_dir + "/program.elf";
    argv.push_back(f.cc);
    for (const std::string& w : f.cflags) argv.push_back(w);
    for (const std::string& w : strict) argv.push_back(w);
    argv.push_back("-I" + src_dir);
    for (const std::string& s : srcs) argv.push_back(s);
    for (const std::string& w : f.ldflags) argv.push_back(w);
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
