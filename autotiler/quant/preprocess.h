// The input's preprocessing for grey images: a camera frame of frame_w x frame_h is cropped
// at (crop_x, crop_y) to the model's H x W; an image already of the model's size is used as
// it is. A pixel p means the real value p * pixel_scale (the float model's input); an int8
// graph takes p itself as a uint8 of that scale.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quant/image.h"

namespace at::quant {

struct Preprocess {
  int frame_w = 0, frame_h = 0;  // 0: no camera frame
  int crop_x = 0, crop_y = 0;
  double pixel_scale = 1.0 / 255;
};

// The model-sized pixels of img (w x h, row-major), or false with "PATH: error: the image is
// AxB, the model expects WxH (or a FWxFH camera frame)".
bool crop_pixels(const GreyImage& img, const Preprocess& p, int w, int h, const std::string& path,
                 std::vector<uint8_t>* out, std::string* err);

// p * pixel_scale for every pixel.
std::vector<float> to_real(const std::vector<uint8_t>& px, double pixel_scale);

}  // namespace at::quant
