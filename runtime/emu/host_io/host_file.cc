#include "host_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gap8emu {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

bool usable(const std::string& path, const struct stat& st, size_t max_bytes, std::string* err) {
  if (!S_ISREG(st.st_mode)) {
    *err = path + ": " + kind_of(st.st_mode) + ", not a regular file";
    return false;
  }
  if (static_cast<uint64_t>(st.st_size) > max_bytes) {
    *err = path + ": larger than " + std::to_string(max_bytes) + " bytes";
    return false;
  }
  return true;
}

}  // namespace

bool check_input_file(const std::string& path, size_t max_bytes, std::string* err) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return *err = path + ": cannot open", false;
  return usable(path, st, max_bytes, err);
}

bool read_input_file(const std::string& path, size_t max_bytes, std::vector<uint8_t>* out,
                     std::string* err) {
  out->clear();
  if (!check_input_file(path, max_bytes, err)) return false;
  // O_NONBLOCK: should the path have become a FIFO since the check, opening it must not
  // wait for a writer; the descriptor's own status is checked again below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return *err = path + ": cannot open", false;
  struct stat st;
  bool ok = ::fstat(fd, &st) == 0 ? usable(path, st, max_bytes, err)
                                  : (*err = path + ": read error", false);
  uint8_t buf[65536];
  while (ok) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      *err = path + ": read error";
      ok = false;
    } else if (n == 0) {
      break;
    } else if (out->size() + static_cast<size_t>(n) > max_bytes) {  // grew since the check
      *err = path + ": larger than " + std::to_string(max_bytes) + " bytes";
      ok = false;
    } else {
      out->insert(out->end(), buf, buf + n);
    }
  }
  ::close(fd);
  if (!ok) out->clear();
  return ok;
}

bool open_output_file(const std::string& path, const char* option, File* out, std::string* err) {
  out->reset(std::fopen(path.c_str(), "wb"));
  if (*out) return true;
  *err = path + ": cannot write (" + option + "): " + std::strerror(errno);
  return false;
}

}  // namespace gap8emu
