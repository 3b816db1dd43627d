// The input preprocessing an import records in the graph (docs/graph-format.md,
// `input.frame`): a camera frame of frame_w x frame_h cropped at (crop_x, crop_y) to the
// model's input, each pixel times pixel_scale. From the command line's --frame WxH,
// --crop X,Y and --pixel-scale S (S: "1/255" or a decimal).
#pragma once

#include <string>

namespace at::onnx_in {

struct ImportOptions {
  int frame_w = 0, frame_h = 0;  // 0: no camera frame
  int crop_x = 0, crop_y = 0;
  double pixel_scale = 0;        // 0: not given
  std::string pixel_scale_text;  // as written ("1/255")
};

// Empty strings are options not given. On a bad value, false and *err names the option
// ("--frame: expected WxH with W, H in 1..65535, not '3x'").
bool parse_import_options(const std::string& frame, const std::string& crop,
                          const std::string& pixel_scale, ImportOptions* o, std::string* err);

// "1/255" or a decimal, finite and > 0.
bool parse_pixel_scale(const std::string& s, double* v);

}  // namespace at::onnx_in
