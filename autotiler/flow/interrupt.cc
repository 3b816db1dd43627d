#include "flow/interrupt.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace at {
namespace {

enum SlotState : int { kFree = 0, kWriting = 1, kReady = 2 };

char g_paths[kMaxCleanupPaths][PATH_MAX];
std::atomic<int> g_state[kMaxCleanupPaths];
std::atomic<pid_t> g_child{0};
std::atomic<pid_t> g_owner{0};  // the process that installed the handlers (not a forked child)

// The layout of one getdents64 record (linux_dirent64).
struct Dirent64 {
  uint64_t ino;
  int64_t off;
  unsigned short reclen;
  unsigned char type;
  char name[1];
};

// Removes name (relative to dir_fd) and, when it is a folder, everything under it.
void remove_at(int dir_fd, const char* name, int depth) {
  if (unlinkat(dir_fd, name, 0) == 0 || errno == ENOENT) return;
  if (depth > 64) return;
  const int fd = openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  char buf[2048];
  // Entries removed while reading may shift the rest: read again until a pass removes none.
  for (int pass = 0; pass < 1000; ++pass) {
    bool removed = false;
    lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        const Dirent64* d = reinterpret_cast<const Dirent64*>(buf + off);
        off += d->reclen;
        if (std::strcmp(d->name, ".") == 0 || std::strcmp(d->name, "..") == 0) continue;
        remove_at(fd, d->name, depth + 1);
        removed = true;
      }
    }
    if (!removed) break;
  }
  close(fd);
  unlinkat(dir_fd, name, AT_REMOVEDIR);
}

extern "C" void on_signal(int sig) {
  if (getpid() == g_owner.load()) {
    if (const pid_t child = g_child.load(); child > 0) {
      kill(-child, SIGKILL);  // the child's group (run_process): the compiler's cc1 and as too
      kill(child, SIGKILL);
      waitpid(child, nullptr, 0);
    }
    for (int i = 0; i < kMaxCleanupPaths; ++i)
      if (g_state[i].load() == kReady) remove_at(AT_FDCWD, g_paths[i], 0);
  }
  _exit(128 + sig);
}

}  // namespace

void install_interrupt_cleanup() {
  g_owner = getpid();
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigfillset(&sa.sa_mask);  // one handler run at a time
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

void CleanupPath::track(const std::string& path) {
  release();
  if (path.empty() || path.size() >= PATH_MAX) return;
  for (int i = 0; i < kMaxCleanupPaths; ++i) {
    int expected = kFree;
    if (!g_state[i].compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
    g_state[i] = kReady;
    slot_ = i;
    return;
  }
}

void CleanupPath::release() {
  if (slot_ >= 0) g_state[slot_] = kFree;
  slot_ = -1;
}

void set_interrupt_child(pid_t pid) {
  g_child = pid;
}

}  // namespace at
