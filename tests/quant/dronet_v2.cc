#include "dronet_v2.h"

#include <algorithm>
#include <filesystem>

namespace at::quant::testing {
namespace {

std::vector<std::string> files_with(const std::string& dir, const std::string& ext) {
  std::vector<std::string> f;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ext) f.push_back(e.path().string());
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

FloatParams float_params(const onnx_in::FloatParams& p) {
  return FloatParams{p.weights, p.bias};
}

bool load_dronet_v2(const std::string& shared, DronetV2* v, std::string* why) {
  const std::string root = shared + "/pulp-dronet-v2";
  const std::string model = root + "/models/model_original_himax.onnx";
  if (!std::filesystem::exists(model) || !std::filesystem::is_directory(shared + "/himax-dev")) {
    *why = "no PULP-DroNet v2 data (../shared/pulp-dronet-v2, ../shared/himax-dev)";
    return false;
  }
  onnx_in::ImportOptions o;
  if (!onnx_in::parse_import_options("324x244", "62,44", "1/255", &o, why)) return false;
  if (!onnx_in::import_onnx_file(model, o, &v->g, &v->fp, why)) return false;
  if (!load_calibration_dir(v->g, root + "/calibration", &v->calib, why)) return false;
  v->run = [v](const std::vector<float>& x, std::vector<std::vector<float>>* out,
               std::string* err) { return onnx_in::run_float_graph(v->g, v->fp, x, out, err); };
  v->sets = {{"test_2", files_with(shared + "/himax-dev/test_2", ".pgm")},
             {"frames", files_with(root + "/frames", ".pgm")},
             {"calibration", files_with(root + "/calibration", ".jpg")}};
  return true;
}

}  // namespace at::quant::testing
