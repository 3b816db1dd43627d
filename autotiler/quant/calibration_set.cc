#include "quant/calibration_set.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace at::quant {
namespace {

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

bool is_npy_path(const std::string& path) {
  return lower_ext(path) == ".npy";
}

bool list_calibration_files(const std::string& dir, std::vector<std::string>* files,
                            std::string* err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *err = dir + ": error: the calibration folder does not exist or is not a folder\n";
    return false;
  }
  files->clear();
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string p = it->path().string();
    const std::string e = lower_ext(p);
    if (e == ".pgm" || e == ".jpg" || e == ".jpeg" || e == ".png" || e == ".npy")
      files->push_back(p);
  }
  if (ec) {
    *err = dir + ": error: cannot list the calibration folder (" + ec.message() + ")\n";
    return false;
  }
  std::sort(files->begin(), files->end());
  if (files->empty()) {
    *err = dir + ": error: no calibration files (.pgm, .jpg, .jpeg, .png or .npy) in the folder\n";
    return false;
  }
  return true;
}

}  // namespace at::quant
