#include "ref/save_outputs.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <system_error>

#include "data/npy.h"

namespace at::ref {
namespace {

bool has_raw(const Tensor& t) {
  return t.dtype != DType::kFloat32;
}

std::vector<int64_t> onnx_shape(const Shape& s) {
  if (s.h == 1 && s.w == 1) return {1, s.c};
  return {1, s.c, s.h, s.w};
}

// The integers in the tensor's own type.
npy::Array raw_array(const Tensor& t, const std::vector<int64_t>& shape,
                     const std::vector<int32_t>& v) {
  switch (t.dtype) {
    case DType::kUint8:
      return npy::from_u8(shape, std::vector<uint8_t>(v.begin(), v.end()));
    case DType::kInt8:
      return npy::from_i8(shape, std::vector<int8_t>(v.begin(), v.end()));
    case DType::kInt32:
      return npy::from_i32(shape, v);
    default:
      return npy::from_i16(shape, std::vector<int16_t>(v.begin(), v.end()));
  }
}

}  // namespace

std::string file_stem(const std::string& name) {
  std::string s;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) || c == '-' || c == '_' || c == '.' ? c : '_';
  }
  return s;
}

bool output_files(const Graph& g, const std::string& dir, std::vector<std::string>* files,
                  std::string* err) {
  files->clear();
  std::map<std::string, std::string> owner;  // file -> the output that writes it
  for (const std::string& o : g.outputs) {
    const Tensor* t = g.tensor(o);
    std::vector<std::string> mine = {file_stem(o) + ".npy"};
    if (t && has_raw(*t)) mine.push_back(file_stem(o) + ".raw.npy");
    for (const std::string& f : mine) {
      if (auto [it, fresh] = owner.emplace(f, o); !fresh) {
        *err = dir + "/" + f + ": error: the outputs '" + it->second + "' and '" + o +
               "' would both be saved to this file (names are made file names by keeping "
               "letters, digits, '-', '_' and '.')\n";
        return false;
      }
      files->push_back(f);
    }
  }
  return true;
}

OutputData fixed16_output(const Tensor& t, const std::vector<int16_t>& v) {
  OutputData d;
  for (int16_t y : v) {
    d.real.push_back(float(std::ldexp(double(y), -t.frac)));
    d.raw.push_back(y);
  }
  return d;
}

bool save_outputs(const Graph& g, const std::string& dir,
                  const std::function<OutputData(const std::string&)>& value, std::string* err) {
  std::vector<std::string> files;
  if (!output_files(g, dir, &files, err)) return false;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    *err =
        dir + ": error: cannot create the output folder" + (ec ? ": " + ec.message() : "") + "\n";
    return false;
  }
  for (const std::string& o : g.outputs) {
    const Tensor& t = *g.tensor(o);
    const std::vector<int64_t> shape = onnx_shape(t.shape);
    const OutputData d = value(o);
    const size_t n = size_t(t.shape.elems());
    if (d.real.size() != n || (has_raw(t) && d.raw.size() != n)) {
      *err = dir + ": error: output '" + o + "' has " + std::to_string(d.real.size()) +
             " values, its tensor " + std::to_string(n) + "\n";
      return false;
    }
    const std::string base = dir + "/" + file_stem(o);
    if (!npy::write_file(base + ".npy", npy::from_f32(shape, d.real), err)) return false;
    if (has_raw(t) && !npy::write_file(base + ".raw.npy", raw_array(t, shape, d.raw), err))
      return false;
  }
  return true;
}

}  // namespace at::ref
