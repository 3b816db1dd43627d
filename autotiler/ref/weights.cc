#include "ref/weights.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

#include "host_file.h"

#include "data/npy.h"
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

bool checked_sum(const Param& p, const std::vector<int16_t>& v, std::string* err) {
  if (!p.src.has_sum) return true;
  const uint32_t sum = checksum(v);
  if (sum == p.src.sum) return true;
  *err = where(p) + ": error: " +
         (p.src.kind == ParamSource::Kind::kFile ? p.src.file : std::string("synthetic")) +
         ": checksum " + std::to_string(sum) + " differs from the graph's " +
         std::to_string(p.src.sum) + "\n";
  return false;
}

bool is_npy(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char m[6] = {};
  f.read(m, 6);
  return f && std::memcmp(m, "\x93NUMPY", 6) == 0;
}

// The npy type that holds a parameter of dtype t.
npy::Type npy_type(DType t) {
  switch (t) {
    case DType::kFloat32:
      return npy::Type::kFloat32;
    case DType::kInt8:
      return npy::Type::kInt8;
    case DType::kUint8:
      return npy::Type::kUint8;
    case DType::kInt32:
      return npy::Type::kInt32;
    case DType::kFixed16:
      break;
  }
  return npy::Type::kInt16;
}

bool read_npy(const std::string& path, const Param& p, npy::Array* a, std::string* err) {
  std::string e;
  if (!npy::read_file(path, a, &e)) {
    *err = where(p) + ": error: weights file " + e;
    return false;
  }
  const npy::Type want = npy_type(p.dtype);
  if (a->type != want) {
    *err = where(p) + ": error: " + path + " holds " + npy::to_string(a->type) + ", the " +
           to_string(p.dtype) + " parameter needs " + npy::to_string(want) + "\n";
    return false;
  }
  if (a->count() != p.count) {
    std::string dims;
    for (int64_t d : a->shape) dims += (dims.empty() ? "" : "x") + std::to_string(d);
    *err = where(p) + ": error: " + path + " holds " + std::to_string(a->count()) + " values (" +
           (dims.empty() ? "a scalar" : dims) + "), the graph needs " + std::to_string(p.count) +
           "\n";
    return false;
  }
  return true;
}

template <typename T>
bool narrowed(const Param& p, const std::vector<int16_t>& v, std::vector<T>* out,
              std::string* err) {
  out->clear();
  for (int16_t x : v) {
    if (x < std::numeric_limits<T>::min() || x > std::numeric_limits<T>::max()) {
      *err = where(p) + ": error: synthetic value " + std::to_string(x) + " does not fit " +
             to_string(p.dtype) + "\n";
      return false;
    }
    out->push_back(T(x));
  }
  return true;
}

// One parameter into the vector of its dtype (i16, f32, i8 or i32).
bool load_param(const std::string& dir, const Param& p, std::vector<int16_t>* i16,
                std::vector<float>* f32, std::vector<int8_t>* i8, std::vector<int32_t>* i32,
                std::string* err) {
  if (p.src.kind == ParamSource::Kind::kSynthetic) {
    const std::vector<int16_t> v = synthetic_values(p.src.seed, p.src.lo, p.src.hi, p.count);
    switch (p.dtype) {
      case DType::kFloat32:
        f32->clear();
        for (int16_t x : v) f32->push_back(float(x) / 256.0f);
        return true;
      case DType::kInt8:
        return narrowed(p, v, i8, err);
      case DType::kInt32:
        i32->assign(v.begin(), v.end());
        return true;
      default:
        *i16 = v;
        return checked_sum(p, *i16, err);
    }
  }
  if (dir.empty()) {
    *err = where(p) + ": error: weights file " + p.src.file +
           ": no weights directory given (--weights DIR, or 'weights' in the graph file)\n";
    return false;
  }
  const std::string path = dir + "/" + p.src.file;
  if (is_npy(path)) {
    npy::Array a;
    if (!read_npy(path, p, &a, err)) return false;
    *f32 = a.f32();
    *i8 = a.i8();
    *i32 = a.i32();
    *i16 = a.i16();
    return p.dtype != DType::kFixed16 || checked_sum(p, *i16, err);
  }
  if (p.dtype != DType::kFixed16) {
    *err = where(p) + ": error: " + path + " is not a .npy file: a " + to_string(p.dtype) +
           " parameter is read from .npy only\n";
    return false;
  }
  return read_file(dir, p, i16, err) && checked_sum(p, *i16, err);
}

}  // namespace

std::vector<int16_t> synthetic_values(uint32_t seed, int lo, int hi, int64_t count) {
  SplitMix64 g{seed};
  const uint64_t span = uint64_t(int64_t(hi) - lo + 1);
  std::vector<int16_t> v(size_t(count > 0 ? count : 0));
  for (int16_t& x : v) x = int16_t(lo + int64_t(g.next() % span));
  return v;
}

bool load_weights(const Graph& g, const std::string& dir_given, WeightSet* w, std::string* err) {
  const std::string dir = dir_given.empty() ? g.weights_dir : dir_given;
  w->nodes.assign(g.nodes.size(), NodeParams{});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    NodeParams& np = w->nodes[i];
    std::vector<int8_t> no_i8;
    std::vector<int32_t> no_i32;
    if (n.weights &&
        !load_param(dir, *n.weights, &np.weights, &np.weights_f, &np.weights_i8, &no_i32, err))
      return false;
    if (n.bias && !load_param(dir, *n.bias, &np.bias, &np.bias_f, &no_i8, &np.bias_i32, err))
      return false;
  }
  return true;
}

}  // namespace at::ref
