// What a command leaves behind when SIGINT, SIGTERM or SIGHUP stops it: nothing. Temporary
// folders and files not yet complete are registered while they exist; the handler stops the
// running child process (the compiler, gap8-emu), removes every registered path and exits
// with 128 + the signal's number (130 for SIGINT, 143 for SIGTERM).
//
//   at::install_interrupt_cleanup();            // once, in main()
//   at::CleanupPath tmp(dir);                   // removed on a signal while tmp lives
//
// The handler uses only async-signal-safe calls (kill, waitpid, openat, getdents64,
// unlinkat, _exit), so it may run at any point of the command, in any thread.
#pragma once

#include <sys/types.h>

#include <string>

namespace at {

// Installs the handlers for SIGINT, SIGTERM and SIGHUP. Without it (tests that run the
// commands in memory) a signal keeps its default action.
void install_interrupt_cleanup();

// A path (file or folder tree) removed if a signal stops the process while this lives.
// Registration is bounded (kMaxCleanupPaths at once); beyond that a path is not tracked.
class CleanupPath {
 public:
  CleanupPath() = default;
  explicit CleanupPath(const std::string& path) { track(path); }
  CleanupPath(const CleanupPath&) = delete;
  CleanupPath& operator=(const CleanupPath&) = delete;
  ~CleanupPath() { release(); }
  void track(const std::string& path);
  // The path is complete (or was removed by its owner): no longer removed on a signal.
  void release();

 private:
  int slot_ = -1;
};
constexpr int kMaxCleanupPaths = 32;

// The child process the handler stops (SIGKILL to it and its process group) and reaps before
// removing the paths, so it writes nothing more into them. 0: none.
void set_interrupt_child(pid_t pid);

}  // namespace at
