#include "ref/weights.h"

#include <filesystem>
#include <system_error>

#include "host_file.h"

#include "ref/ops.h"

namespace at::ref {
namespace {

// SplitMix64 (Steele, Lea, Flood 2014): tiny, well mixed, and exactly specified, so the
// synthetic values are the same on every machine and in every helper that regenerates them.
struct SplitMix64 {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

std::string where(const Param& p) {
  std::string s = p.src.loc.file;
  if (p.src.loc.line > 0)
    s += ":" + std::to_string(p.src.loc.line) + ":" + std::to_string(p.src.loc.col);
  return s;
}

bool read_file(const std::string& dir, const Param& p, std::vector<int16_t>* out,
               std::string* err) {
  if (dir.empty()) {
    *err = where(p) + ": error: weights file " + p.src.file +
           ": no weights directory given (--weights DIR)\n";
    return false;
  }
  const std::string path = dir + "/" + p.src.file;
  const int64_t expected = p.count * 2;
  auto wrong_size = [&](int64_t has) {
    *err = where(p) + ": error: " + path + ": expected " + std::to_string(expected) + " bytes (" +
           std::to_string(p.count) + " int16), the file has " + std::to_string(has) + "\n";
    return false;
  };
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) {
    *err = where(p) + ": error: cannot open weights file " + path + "\n";
    return false;
  }
  if (std::filesystem::is_regular_file(st)) {
    const int64_t size = int64_t(std::filesystem::file_size(path, ec));
    if (!ec && size != expected) return wrong_size(size);
  }
  std::vector<uint8_t> bytes;
  std::string why;
  if (!gap8emu::read_input_file(path, size_t(expected), &bytes, &why)) {
    *err = where(p) + ": error: cannot open weights file " + why + "\n";
    return false;
  }
  if (int64_t(bytes.size()) != expected) return wrong_size(int64_t(bytes.size()));
  out->resize(size_t(p.count));
  for (size_t i = 0; i < out->size(); ++i)
    (*out)[i] = int16_t(uint16_t(uint8_t(bytes[2 * i])) |
                        uint16_t(uint16_t(uint8_t(bytes[2 * i + 1])) << 8));
  return true;
}

bool load_param(const std::string& dir, const Param& p, std::vector<int16_t>* out,
                std::string* err) {
  if (p.src.kind == ParamSource::Kind::kSynthetic) {
    *out = synthetic_values(p.src.seed, p.src.lo, p.src.hi, p.count);
  } else if (!read_file(dir, p, out, err)) {
    return false;
  }
  if (p.src.has_sum) {
    const uint32_t sum = checksum(*out);
    if (sum != p.src.sum) {
      *err = where(p) + ": error: " +
             (p.src.kind == ParamSource::Kind::kFile ? p.src.file : std::string("synthetic")) +
             ": checksum " + std::to_string(sum) + " differs from the graph's " +
             std::to_string(p.src.sum) + "\n";
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<int16_t> synthetic_values(uint32_t seed, int lo, int hi, int64_t count) {
  SplitMix64 g{seed};
  const uint64_t span = uint64_t(int64_t(hi) - lo + 1);
  std::vector<int16_t> v(size_t(count > 0 ? count : 0));
  for (int16_t& x : v) x = int16_t(lo + int64_t(g.next() % span));
  return v;
}

bool load_weights(const Graph& g, const std::string& dir, WeightSet* w, std::string* err) {
  w->nodes.assign(g.nodes.size(), NodeParams{});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    if (n.weights && !load_param(dir, *n.weights, &w->nodes[i].weights, err)) return false;
    if (n.bias && !load_param(dir, *n.bias, &w->nodes[i].bias, err)) return false;
  }
  return true;
}

}  // namespace at::ref
