// PULP-DroNet v2 (../shared/pulp-dronet-v2) for the quantisation tests and benchmark:
// imported with the HiMax preprocessing, its calibration set, its three frame sets.
#pragma once

#include <string>
#include <vector>

#include "front/onnx/import.h"
#include "front/onnx/run_float.h"
#include "quant/agreement.h"
#include "quant/calibration.h"
#include "quant/quantize.h"

namespace at::quant::testing {

struct DronetV2 {
  Graph g;
  onnx_in::FloatParams fp;
  std::vector<CalibInput> calib;
  FloatRunner run;
  // name and files of each frame set: test_2 (324x244 HiMax frames), the 9 frames (200x200),
  // the calibration images.
  std::vector<std::pair<std::string, std::vector<std::string>>> sets;
};

// False (with the reason) when the data is absent or does not load.
bool load_dronet_v2(const std::string& shared, DronetV2* v, std::string* why);

FloatParams float_params(const onnx_in::FloatParams& p);

}  // namespace at::quant::testing
