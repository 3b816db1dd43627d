#include "quant/preprocess.h"

namespace at::quant {
namespace {

std::string size_str(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

}  // namespace

bool crop_pixels(const GreyImage& img, const Preprocess& p, int w, int h, const std::string& path,
                 std::vector<uint8_t>* out, std::string* err) {
  if (img.width == w && img.height == h) {
    *out = img.pixels;
    return true;
  }
  const bool frame = p.frame_w > 0 && img.width == p.frame_w && img.height == p.frame_h;
  if (!frame || p.crop_x < 0 || p.crop_y < 0 || p.crop_x + w > p.frame_w ||
      p.crop_y + h > p.frame_h) {
    *err = path + ": error: the image is " + size_str(img.width, img.height) +
           ", the model expects " + size_str(w, h) +
           (p.frame_w > 0 ? " (or a " + size_str(p.frame_w, p.frame_h) + " camera frame)" : "") +
           "\n";
    return false;
  }
  out->resize(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      (*out)[size_t(y) * size_t(w) + size_t(x)] =
          img.pixels[size_t(y + p.crop_y) * size_t(img.width) + size_t(x + p.crop_x)];
  return true;
}

std::vector<float> to_real(const std::vector<uint8_t>& px, double pixel_scale) {
  std::vector<float> v(px.size());
  for (size_t i = 0; i < px.size(); ++i) v[i] = float(px[i] * pixel_scale);
  return v;
}

}  // namespace at::quant
