#include "ref/input.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "data/npy.h"
#include "host_file.h"
#include "pgm.h"
#include "ref/ops.h"
#include "ref/weights.h"

namespace at::ref {
namespace {

constexpr int64_t kMaxPgmHeader = 4096;

bool load_pgm(const Graph& g, const Tensor& t, const std::string& path,
              const std::vector<uint8_t>& b, std::vector<int16_t>* out, std::string* err) {
  gap8emu::PgmHeader ph;
  if (!gap8emu::parse_pgm_header(b, &ph)) {
    *err = path + ": error: malformed PGM header\n";
    return false;
  }
  const int64_t w = ph.width, h = ph.height, maxval = ph.maxval;
  const size_t pos = ph.raster;
  if (maxval < 1 || maxval > 255) {
    *err = path + ": error: PGM maxval " + std::to_string(maxval) + ": only 8-bit PGM is read\n";
    return false;
  }
  const int fw = g.input.frame_w ? g.input.frame_w : t.shape.w;
  const int fh = g.input.frame_w ? g.input.frame_h : t.shape.h;
  if (w != fw || h != fh || t.shape.c != 1) {
    *err = path + ": error: the frame is " + std::to_string(w) + "x" + std::to_string(h) +
           ", the graph's input expects " +
           (t.shape.c != 1 ? "a " + to_string(t.shape) + " tensor, not a grey image"
                           : std::to_string(fw) + "x" + std::to_string(fh)) +
           "\n";
    return false;
  }
  if (const std::string why = gap8emu::pgm_raster_problem(b, ph); !why.empty()) {
    *err = path + ": error: " + why + "\n";
    return false;
  }
  out->resize(size_t(t.shape.elems()));
  const int cx = g.input.frame_w ? g.input.crop_x : 0, cy = g.input.frame_w ? g.input.crop_y : 0;
  for (int y = 0; y < t.shape.h; ++y)
    for (int x = 0; x < t.shape.w; ++x)
      (*out)[size_t(int64_t(y) * t.shape.w + x)] =
          int16_t(b[pos + size_t((int64_t(y) + cy) * w + x + cx)]);
  return true;
}

bool starts_npy(const std::vector<uint8_t>& b) {
  return b.size() >= 6 && b[0] == 0x93 && std::memcmp(b.data() + 1, "NUMPY", 5) == 0;
}

bool load_npy(const Tensor& t, const std::string& path, const std::vector<uint8_t>& b,
              npy::Array* a, std::string* err) {
  if (!npy::decode(b, path, a, err)) return false;
  if (a->count() != t.shape.elems()) {
    *err = path + ": error: the array has " + std::to_string(a->count()) +
           " values, the graph's input " + to_string(t.shape) + " needs " +
           std::to_string(t.shape.elems()) + "\n";
    return false;
  }
  return true;
}

size_t most_bytes(const Graph& g, const Tensor& t) {
  const int64_t fw = g.input.frame_w ? g.input.frame_w : t.shape.w;
  const int64_t fh = g.input.frame_w ? g.input.frame_h : t.shape.h;
  const int64_t npy_most = t.shape.elems() * 4 + 65536;
  return size_t(std::max({t.bytes(), fw * fh + kMaxPgmHeader, npy_most}));
}

}  // namespace

bool load_input_real(const Graph& g, const std::string& path, std::vector<float>* input,
                     std::string* err) {
  const Tensor* t = g.tensor(g.input.tensor);
  if (!t) {
    *err = g.file + ": error: the graph has no input tensor\n";
    return false;
  }
  std::vector<uint8_t> b;
  if (!read_user_file(path, "input file", most_bytes(g, *t), &b, err)) return false;
  if (starts_npy(b)) {
    npy::Array a;
    if (!load_npy(*t, path, b, &a, err)) return false;
    if (a.type != npy::Type::kFloat32) {
      *err = path + ": error: the array is " + std::string(npy::to_string(a.type)) +
             ": a float32 graph reads float32 inputs\n";
      return false;
    }
    *input = a.f32();
    return true;
  }
  if (b.size() >= 3 && b[0] == 'P' && b[1] == '5' && std::isspace(b[2])) {
    std::vector<int16_t> px;
    if (!load_pgm(g, *t, path, b, &px, err)) return false;
    if (!(g.input.pixel_scale > 0)) {
      *err = path + ": error: the graph's input has no pixel_scale: a frame cannot be read\n";
      return false;
    }
    input->resize(px.size());
    for (size_t i = 0; i < px.size(); ++i) (*input)[i] = float(px[i] * g.input.pixel_scale);
    return true;
  }
  *err = path + ": error: expected a .npy tensor or a P5 PGM frame\n";
  return false;
}

std::vector<float> synthetic_input_real(const Graph& g, uint32_t seed) {
  const Tensor* t = g.tensor(g.input.tensor);
  if (!t) return {};
  std::vector<float> out;
  if (g.input.frame_w) {
    for (int16_t p : synthetic_values(seed, 0, 255, t->shape.elems()))
      out.push_back(float(p * g.input.pixel_scale));
    return out;
  }
  for (int16_t v : synthetic_values(seed, -256, 255, t->shape.elems())) out.push_back(v / 256.f);
  return out;
}

bool load_input(const Graph& g, const std::string& path, std::vector<int16_t>* input,
                std::string* err) {
  const Tensor* t = g.tensor(g.input.tensor);
  if (!t) {
    *err = g.file + ": error: the graph has no input tensor\n";
    return false;
  }
  // A raw tensor, or an 8-bit PGM of the frame (or of the tensor's size) with a header of a
  // few kilobytes at most: nothing larger is read.
  std::vector<uint8_t> b;
  if (!read_user_file(path, "input file", most_bytes(g, *t), &b, err)) return false;
  if (b.size() >= 3 && b[0] == 'P' && b[1] == '5' && std::isspace(b[2]))
    return load_pgm(g, *t, path, b, input, err);
  if (starts_npy(b)) {
    npy::Array a;
    if (!load_npy(*t, path, b, &a, err)) return false;
    if (a.type == npy::Type::kInt16) {
      *input = a.i16();
      return true;
    }
    if (a.type != npy::Type::kFloat32) {
      *err = path + ": error: the array is " + std::string(npy::to_string(a.type)) +
             ": a fixed16 input reads int16 (as they are) or float32 (real values)\n";
      return false;
    }
    input->clear();
    for (float v : a.f32()) input->push_back(round_sat16(std::ldexp(double(v), t->frac)));
    return true;
  }
  if (g.input.frame_w) {
    *err = path + ": error: the graph reads a camera frame: expected a P5 PGM file\n";
    return false;
  }
  if (int64_t(b.size()) != t->bytes()) {
    *err = path + ": error: expected " + std::to_string(t->bytes()) + " bytes (" +
           to_string(t->shape) + " int16), the file has " + std::to_string(b.size()) + "\n";
    return false;
  }
  input->resize(size_t(t->shape.elems()));
  for (size_t i = 0; i < input->size(); ++i)
    (*input)[i] = int16_t(uint16_t(b[2 * i]) | uint16_t(uint16_t(b[2 * i + 1]) << 8));
  return true;
}

bool read_user_file(const std::string& path, const std::string& what, size_t max_bytes,
                    std::vector<uint8_t>* bytes, std::string* err) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    *err = path + ": error: cannot open the " + what + "\n";
    return false;
  }
  std::string why;
  if (gap8emu::read_input_file(path, max_bytes, bytes, &why)) return true;
  // The reader's message starts with the path; the reason follows.
  const std::string reason = why.rfind(path + ": ", 0) == 0 ? why.substr(path.size() + 2) : why;
  *err = path + ": error: cannot open the " + what + " (" + reason + ")\n";
  return false;
}

std::vector<int16_t> synthetic_input(const Graph& g, uint32_t seed) {
  const Tensor* t = g.tensor(g.input.tensor);
  if (!t) return {};
  if (g.input.frame_w) return synthetic_values(seed, 0, 255, t->shape.elems());
  // An 8-bit input: values of its type.
  if (t->dtype == DType::kUint8) return synthetic_values(seed, 0, 255, t->shape.elems());
  if (t->dtype == DType::kInt8) return synthetic_values(seed, -128, 127, t->shape.elems());
  const int lo = std::max(-32768, -(1 << t->frac));
  const int hi = std::min(32767, (1 << t->frac) - 1);
  return synthetic_values(seed, lo, hi, t->shape.elems());
}

}  // namespace at::ref
