#include "front/onnx/float_input.h"

#include <cctype>

#include "data/npy.h"
#include "front/onnx/tensor.h"
#include "host_file.h"
#include "pgm.h"

namespace at::onnx_in {
namespace {

bool ends_with(const std::string& s, const char* e) {
  const std::string t = e;
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

bool check_count(const Tensor& t, int64_t n, const std::string& path, std::string* err) {
  if (n == t.shape.elems()) return true;
  *err = path + ": error: holds " + std::to_string(n) + " values; the input " + t.name + " (" +
         to_string(t.shape) + ") needs " + std::to_string(t.shape.elems()) + "\n";
  return false;
}

}  // namespace

bool pgm_to_input(const Graph& g, const std::vector<uint8_t>& b, const std::string& path,
                  std::vector<float>* x, std::string* err) {
  const Tensor& t = *g.tensor(g.input.tensor);
  gap8emu::PgmHeader ph;
  if (!gap8emu::parse_pgm_header(b, &ph) || ph.maxval < 1 || ph.maxval > 255 ||
      int64_t(b.size() - ph.raster) != ph.width * ph.height) {
    *err = path + ": error: not an 8-bit binary PGM (P5) of width x height pixels\n";
    return false;
  }
  const bool whole = ph.width == t.shape.w && ph.height == t.shape.h;
  const bool frame = g.input.frame_w && ph.width == g.input.frame_w && ph.height == g.input.frame_h;
  if (t.shape.c != 1 || (!whole && !frame)) {
    *err = path + ": error: the image is " + std::to_string(ph.width) + "x" +
           std::to_string(ph.height) + "; the input " + t.name + " (" + to_string(t.shape) +
           ") takes a one-channel image of " + std::to_string(t.shape.w) + "x" +
           std::to_string(t.shape.h) +
           (g.input.frame_w ? " or a frame of " + std::to_string(g.input.frame_w) + "x" +
                                  std::to_string(g.input.frame_h)
                            : std::string()) +
           "\n";
    return false;
  }
  const int cx = whole ? 0 : g.input.crop_x, cy = whole ? 0 : g.input.crop_y;
  const double scale = g.input.pixel_scale > 0 ? g.input.pixel_scale : 1.0;
  x->resize(size_t(t.shape.elems()));
  for (int y = 0; y < t.shape.h; ++y)
    for (int c = 0; c < t.shape.w; ++c)
      (*x)[size_t(int64_t(y) * t.shape.w + c)] =
          float(double(b[ph.raster + size_t((int64_t(y) + cy) * ph.width + c + cx)]) * scale);
  return true;
}

bool load_float_input(const Graph& g, const std::string& path, std::vector<float>* x,
                      std::string* err) {
  const Tensor& t = *g.tensor(g.input.tensor);
  if (ends_with(path, ".npy")) {
    npy::Array a;
    if (!npy::read_file(path, &a, err)) return false;
    if (a.type != npy::Type::kFloat32) {
      *err = path + ": error: a " + npy::to_string(a.type) + " array; the input is float32\n";
      return false;
    }
    *x = a.f32();
    return check_count(t, int64_t(x->size()), path, err);
  }
  if (ends_with(path, ".pb")) {
    Dense d;
    if (!read_tensor_file(path, &d, err)) return false;
    if (!d.is_float) {
      *err = path + ": error: an integer tensor; the input is float32\n";
      return false;
    }
    *x = d.f;
    return check_count(t, int64_t(x->size()), path, err);
  }
  std::vector<uint8_t> b;
  std::string why;
  if (!gap8emu::read_input_file(path, size_t(1) << 28, &b, &why)) {
    *err = file_error(path, why);
    return false;
  }
  if (b.size() >= 3 && b[0] == 'P' && b[1] == '5' && std::isspace(b[2]))
    return pgm_to_input(g, b, path, x, err);
  *err = path + ": error: not a .npy, .pb or P5 PGM input\n";
  return false;
}

}  // namespace at::onnx_in
