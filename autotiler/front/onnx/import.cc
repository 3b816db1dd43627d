#include "front/onnx/import.h"

#include <filesystem>

#include "front/onnx/convert.h"
#include "front/onnx/model.h"

namespace at::onnx_in {
namespace {

std::string graph_name(const Net& net) {
  const std::string stem = std::filesystem::path(net.file).stem().string();
  return stem.empty() ? std::string("model") : stem;
}

// The preprocessing against the model's input: a frame needs one channel and must hold
// the crop.
bool check_options(const Graph& g, const ImportOptions& o, OnnxDiag* d) {
  if (o.frame_w == 0) return true;
  const Shape s = g.tensor(g.input.tensor)->shape;
  if (s.c != 1)
    return d->value_error("input", g.input.tensor,
                          "has " + std::to_string(s.c) +
                              " channels; a camera frame (--frame) feeds a one-channel input");
  if (int64_t(o.crop_x) + s.w > o.frame_w || int64_t(o.crop_y) + s.h > o.frame_h)
    return d->value_error("input", g.input.tensor,
                          "the crop of " + std::to_string(s.w) + "x" + std::to_string(s.h) +
                              " at " + std::to_string(o.crop_x) + "," + std::to_string(o.crop_y) +
                              " does not fit the " + std::to_string(o.frame_w) + "x" +
                              std::to_string(o.frame_h) + " frame");
  return true;
}

bool finish(Net& net, const ImportOptions& opt, Graph* g, FloatParams* p, std::string* err) {
  OnnxDiag d(net.file);
  Layers ls;
  if (convert(net, &ls, &d) && lower(ls, graph_name(net), opt, g, p, &d))
    check_options(*g, opt, &d);
  *err = d.str();
  return d.ok();
}

}  // namespace

bool import_onnx_file(const std::string& path, const ImportOptions& opt, Graph* g, FloatParams* p,
                      std::string* err) {
  Net net;
  return read_model(path, &net, err) && finish(net, opt, g, p, err);
}

bool import_onnx_bytes(const void* data, size_t size, const std::string& file,
                       const ImportOptions& opt, Graph* g, FloatParams* p, std::string* err) {
  Net net;
  return read_model_bytes(data, size, file, &net, err) && finish(net, opt, g, p, err);
}

bool is_onnx_path(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".onnx") == 0;
}

}  // namespace at::onnx_in
