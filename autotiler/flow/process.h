// Running a command (the C compiler, a native program): argv in, exit status and captured
// output out. The one place the flow starts processes.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "flow/interrupt.h"

namespace at {

struct ProcessResult {
  int status = -1;  // exit code; 128 + signal when killed by a signal; -1 if not started
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs argv[0] (searched in PATH) with extra "NAME=value" environment entries; stdout and
// stderr are captured through files in scratch_dir. False only when it could not start.
bool run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                 const std::string& scratch_dir, ProcessResult* r, std::string* err);

// Milliseconds of wall clock since t0 (build and run times).
double ms_since(std::chrono::steady_clock::time_point t0);

// Shell-like rendering of argv, for messages.
std::string command_line(const std::vector<std::string>& argv);

// Splits a space-separated flag string into words (no quoting: paths come from CMake).
std::vector<std::string> split_words(const std::string& s);

bool read_file(const std::string& path, std::string* out);
bool write_file(const std::string& path, const std::string& bytes);
// A new empty folder under $TMPDIR (or /tmp) named prefix-XXXXXX.
bool make_temp_dir(const std::string& prefix, std::string* dir, std::string* err);
void remove_tree(const std::string& dir);

// The work folder of one build-and-run: the given folder (kept), or when none is given a new
// temporary one, removed when this object goes unless keep is set, and on a signal
// (flow/interrupt.h) unless keep is set.
class WorkDir {
 public:
  WorkDir() = default;
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  ~WorkDir();
  bool open(const std::string& given, const std::string& prefix, bool keep, std::string* err);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool remove_ = false;
  CleanupPath on_signal_;
};

}  // namespace at
