#include "front/onnx/layers.h"

namespace at::onnx_in {

const char* to_string(LayerKind k) {
  static const char* const kNames[] = {"conv",    "max_pool", "avg_pool",   "global_avg_pool",
                                       "relu",    "clip",     "leaky_relu", "sigmoid",
                                       "softmax", "add",      "concat",     "linear",
                                       "flatten", "slice",    "pad",        "batch_norm"};
  return kNames[size_t(k)];
}

Chw to_chw(const std::vector<int64_t>& d) {
  switch (d.size()) {
    case 0:
      return {};
    case 1:
      return {d[0], 1, 1};
    case 2:
      return d[0] == 1 ? Chw{d[1], 1, 1} : Chw{d[0], d[1], 1};
    case 3:
      return {d[0], d[1], d[2]};
    default:
      return {d[1], d[2], d[3]};
  }
}

int channel_axis(const std::vector<int64_t>& d) {
  if (d.size() == 4) return 1;
  if (d.size() == 2 && d[0] == 1) return 1;
  return 0;
}

const std::vector<int64_t>* Layers::dims(const std::string& name) const {
  for (const auto& [n, d] : shapes)
    if (n == name) return &d;
  return nullptr;
}

}  // namespace at::onnx_in
