#include "front/onnx/import_options.h"

#include <cmath>
#include <cstdlib>

namespace at::onnx_in {
namespace {

// "A<sep>B" with A, B integers in [lo, 65535].
bool pair_of(const std::string& s, char sep, int lo, int* a, int* b) {
  const size_t k = s.find(sep);
  if (k == std::string::npos || k == 0 || k + 1 == s.size()) return false;
  auto num = [lo](const std::string& t, int* v) {
    if (t.empty() || t.size() > 5) return false;
    for (char c : t)
      if (c < '0' || c > '9') return false;
    *v = std::atoi(t.c_str());
    return *v >= lo && *v <= 65535;
  };
  return num(s.substr(0, k), a) && num(s.substr(k + 1), b);
}

bool real(const std::string& s, double* v) {
  if (s.empty() || s.size() > 40) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(*v);
}

}  // namespace

bool parse_pixel_scale(const std::string& s, double* v) {
  const size_t k = s.find('/');
  double a, b = 1;
  if (k == std::string::npos ? !real(s, &a)
                             : !real(s.substr(0, k), &a) || !real(s.substr(k + 1), &b))
    return false;
  if (!(b > 0) || !(a > 0)) return false;
  *v = a / b;
  return std::isfinite(*v) && *v > 0;
}

bool parse_import_options(const std::string& frame, const std::string& crop,
                          const std::string& pixel_scale, ImportOptions* o, std::string* err) {
  if (!frame.empty() && !pair_of(frame, 'x', 1, &o->frame_w, &o->frame_h)) {
    *err = "--frame: expected WxH with W, H in 1..65535, not '" + frame + "'";
    return false;
  }
  if (!crop.empty()) {
    if (frame.empty()) {
      *err = "--crop needs --frame";
      return false;
    }
    if (!pair_of(crop, ',', 0, &o->crop_x, &o->crop_y)) {
      *err = "--crop: expected X,Y with X, Y in 0..65535, not '" + crop + "'";
      return false;
    }
  }
  if (!pixel_scale.empty()) {
    if (!parse_pixel_scale(pixel_scale, &o->pixel_scale)) {
      *err = "--pixel-scale: expected a positive number or a fraction such as 1/255, not '" +
             pixel_scale + "'";
      return false;
    }
    o->pixel_scale_text = pixel_scale;
  }
  return true;
}

}  // namespace at::onnx_in
