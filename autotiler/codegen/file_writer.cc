#include "codegen/file_writer.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace at {

namespace {

bool same_bytes(const std::string& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str() == text;
}

}  // namespace

bool write_files(const std::string& dir, const std::vector<GeneratedFile>& files,
                 std::string* err) {
  if (mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST) {
    *err = "cannot create " + dir + ": " + std::strerror(errno);
    return false;
  }
  for (const GeneratedFile& f : files) {
    const std::string path = dir + "/" + f.name;
    if (same_bytes(path, f.text)) continue;
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << f.text;
      if (!out) {
        *err = "cannot write " + tmp;
        return false;
      }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
      *err = "cannot rename " + tmp + " to " + path + ": " + std::strerror(errno);
      std::remove(tmp.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace at
