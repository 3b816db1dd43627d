#include "app/dataset.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "ref/input.h"

namespace at::app {
namespace fs = std::filesystem;
namespace {

// N when name is exactly frame_N.pgm, else -1.
long frame_number(const std::string& name) {
  const std::string pre = "frame_", suf = ".pgm";
  if (name.size() <= pre.size() + suf.size() || name.compare(0, pre.size(), pre) != 0 ||
      name.compare(name.size() - suf.size(), suf.size(), suf) != 0)
    return -1;
  const std::string digits = name.substr(pre.size(), name.size() - pre.size() - suf.size());
  if (digits.size() > 9) return -1;
  for (char c : digits)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  return std::stol(digits);
}

bool read_labels(const std::string& path, std::vector<int>* labels, std::string* err) {
  // A label a line: a megabyte is far more than any folder of frames has.
  std::vector<uint8_t> bytes;
  if (!ref::read_user_file(path, "labels file", size_t(1) << 20, &bytes, err)) return false;
  std::istringstream f(std::string(bytes.begin(), bytes.end()));
  std::string line;
  for (int ln = 1; std::getline(f, line); ++ln) {
    size_t b = 0, e = line.size();
    while (b < e && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(line[e - 1]))) --e;
    if (b == e) continue;  // blank lines (a trailing newline) carry no label
    const std::string v = line.substr(b, e - b);
    if (v != "0" && v != "1") {
      *err = path + ":" + std::to_string(ln) + ":" + std::to_string(b + 1) +
             ": error: a label is 0 or 1, not '" + v + "'\n";
      return false;
    }
    labels->push_back(v == "1");
  }
  return true;
}

bool labelled_folder(const std::string& dir, const std::string& sequence,
                     std::vector<Frame>* frames, std::string* err) {
  std::vector<Frame> fr;
  if (!list_frames(dir, &fr, err)) return false;
  std::vector<int> labels;
  const std::string lp = (fs::path(dir) / "labels.txt").string();
  if (!read_labels(lp, &labels, err)) return false;
  if (labels.size() != fr.size()) {
    *err = lp + ": error: " + std::to_string(labels.size()) + " labels for " +
           std::to_string(fr.size()) + " frames\n";
    return false;
  }
  for (size_t i = 0; i < fr.size(); ++i) {
    fr[i].label = labels[i];
    fr[i].sequence = sequence;
    if (!sequence.empty()) fr[i].name = sequence + "/" + fr[i].name;
    frames->push_back(fr[i]);
  }
  return true;
}

}  // namespace

bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i]));
    const bool db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      std::string x = a.substr(i, ie - i), y = b.substr(j, je - j);
      x.erase(0, std::min(x.find_first_not_of('0'), x.size()));
      y.erase(0, std::min(y.find_first_not_of('0'), y.size()));
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;  // equal up to leading zeros: any fixed order
}

bool list_frames(const std::string& dir, std::vector<Frame>* frames, std::string* err) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *err = dir + ": error: not a directory\n";
    return false;
  }
  std::vector<Frame> fr;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long n = frame_number(name);
    if (n < 0 || !it->is_regular_file(ec)) continue;
    Frame f;
    f.path = it->path().string();
    f.name = name;
    f.index = n;
    fr.push_back(f);
  }
  if (ec) {
    *err = dir + ": error: cannot list the directory: " + ec.message() + "\n";
    return false;
  }
  if (fr.empty()) {
    *err = dir + ": error: no frame_N.pgm files\n";
    return false;
  }
  std::sort(fr.begin(), fr.end(), [](const Frame& a, const Frame& b) {
    return a.index != b.index ? a.index < b.index : a.name < b.name;
  });
  for (size_t i = 1; i < fr.size(); ++i)
    if (fr[i].index == fr[i - 1].index) {
      *err = dir + ": error: " + fr[i - 1].name + " and " + fr[i].name + " have the same number\n";
      return false;
    }
  frames->insert(frames->end(), fr.begin(), fr.end());
  return true;
}

bool load_dataset(const std::string& dir, std::vector<Frame>* frames, std::string* err) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *err = dir + ": error: not a directory\n";
    return false;
  }
  if (fs::exists(fs::path(dir) / "labels.txt", ec)) return labelled_folder(dir, "", frames, err);
  std::vector<std::string> subs;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec) && fs::exists(it->path() / "labels.txt", ec))
      subs.push_back(it->path().filename().string());
  if (subs.empty()) {
    *err = dir + ": error: no labels.txt in the folder or its sub-folders (expected the HiMax " +
           "layout: sub-folders with frame_N.pgm and labels.txt)\n";
    return false;
  }
  std::sort(subs.begin(), subs.end(), natural_less);
  for (const std::string& s : subs)
    if (!labelled_folder((fs::path(dir) / s).string(), s, frames, err)) return false;
  return true;
}

}  // namespace at::app
