#include "flow/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace at {

OutputFile::~OutputFile() {
  if (tmp_.empty()) return;
  out_.close();
  unlink(tmp_.c_str());
}

bool OutputFile::open(const std::string& path, std::string* err) {
  struct stat st;
  if (path.empty() || path.back() == '/' ||
      (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))) {
    *err = path + ": error: cannot write the file (not a regular file)";
    return false;
  }
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string tmpl = dir + "." + base + ".XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0) {
    *err = path + ": error: cannot write the file (" + std::strerror(errno) + ")";
    return false;
  }
  close(fd);
  tmp_ = buf.data();
  on_signal_.track(tmp_);
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    unlink(tmp_.c_str());
    tmp_.clear();
    on_signal_.release();
    *err = path + ": error: cannot write the file";
    return false;
  }
  path_ = path;
  return true;
}

bool OutputFile::commit(std::string* err) {
  out_.close();
  // mkstemp makes the file 0600; a result file gets the usual permissions.
  const mode_t mask = umask(0);
  umask(mask);
  chmod(tmp_.c_str(), 0666 & ~mask);
  const bool written = !out_.fail();
  const bool ok = written && rename(tmp_.c_str(), path_.c_str()) == 0;
  if (!ok) {
    *err = path_ + ": error: cannot write the file" +
           (written ? " (" + std::string(std::strerror(errno)) + ")" : "");
    unlink(tmp_.c_str());
  }
  tmp_.clear();
  on_signal_.release();
  return ok;
}

}  // namespace at
