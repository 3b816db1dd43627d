#include "front/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace at {

namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "a special file";
}

}  // namespace

bool read_input_file(const std::string& path, int64_t max_bytes, std::string* bytes,
                     std::string* why, int64_t* file_size) {
  if (file_size) *file_size = -1;
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the kind is then checked on the
  // open descriptor, so a file swapped after a check cannot slip through.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *why =
        errno == ENOENT ? "no such file" : std::string("cannot open it: ") + std::strerror(errno);
    return false;
  }
  struct stat sb;
  bool ok = fstat(fd, &sb) == 0;
  if (!ok) {
    *why = "cannot read it";
  } else if (!S_ISREG(sb.st_mode)) {
    *why = std::string("not a regular file (") + kind_of(sb.st_mode) + ")";
    ok = false;
  } else if (file_size && (*file_size = sb.st_size) > max_bytes) {
    *why = std::to_string(sb.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
           " expected";
    ok = false;
  } else if (sb.st_size > max_bytes) {
    *why = std::to_string(sb.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
           " expected";
    ok = false;
  }
  if (ok) {
    bytes->clear();
    char buf[65536];
    ssize_t n;
    while ((n = read(fd, buf, sizeof buf)) > 0) {
      bytes->append(buf, size_t(n));
      if (int64_t(bytes->size()) > max_bytes) break;
    }
    if (n < 0 || int64_t(bytes->size()) > max_bytes) {
      *why = n < 0 ? "cannot read it" : "it grew while being read";
      ok = false;
    }
  }
  close(fd);
  return ok;
}

}  // namespace at
