#include "quant/calibration.h"

#include "data/npy.h"
#include "quant/calibration_set.h"
#include "quant/image.h"
#include "quant/preprocess.h"

namespace at::quant {

Preprocess preprocess_of(const Graph& g) {
  Preprocess p;
  p.frame_w = g.input.frame_w;
  p.frame_h = g.input.frame_h;
  p.crop_x = g.input.crop_x;
  p.crop_y = g.input.crop_y;
  p.pixel_scale = g.input.pixel_scale > 0 ? g.input.pixel_scale : 1.0 / 255;
  return p;
}

bool load_calibration_input(const Graph& g, const std::string& path, CalibInput* in,
                            std::string* err) {
  const Tensor* t = g.tensor(g.input.tensor);
  if (!t) {
    *err = g.file + ": error: the graph has no input tensor\n";
    return false;
  }
  in->file = path;
  in->pixels.clear();
  if (is_npy_path(path)) {
    npy::Array a;
    if (!npy::read_file(path, &a, err)) return false;
    if (a.type != npy::Type::kFloat32 || a.count() != t->shape.elems()) {
      *err = path + ": error: expected float32 values of the input " + to_string(t->shape) + " (" +
             std::to_string(t->shape.elems()) + " values), the file has " +
             std::to_string(a.count()) + " " + npy::to_string(a.type) + "\n";
      return false;
    }
    in->real = a.f32();
    return true;
  }
  if (t->shape.c != 1) {
    *err = path + ": error: the graph's input " + to_string(t->shape) +
           " is not a grey image: calibrate with .npy tensors\n";
    return false;
  }
  GreyImage img;
  if (!read_image(path, &img, err)) return false;
  const Preprocess p = preprocess_of(g);
  if (!crop_pixels(img, p, t->shape.w, t->shape.h, path, &in->pixels, err)) return false;
  in->real = to_real(in->pixels, p.pixel_scale);
  return true;
}

bool load_calibration_dir(const Graph& g, const std::string& dir, std::vector<CalibInput>* ins,
                          std::string* err) {
  std::vector<std::string> files;
  if (!list_calibration_files(dir, &files, err)) return false;
  ins->assign(files.size(), {});
  for (size_t i = 0; i < files.size(); ++i)
    if (!load_calibration_input(g, files[i], &(*ins)[i], err)) return false;
  return true;
}

}  // namespace at::quant
