#include "cli/common.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "cli/args.h"
#include "front/onnx/import.h"
#include "front/onnx/tensor.h"
#include "front/parse.h"
#include "ref/input.h"
#include "ref/ops.h"

namespace at::cli {

bool load_fixed16_input(const Graph& g, const std::string& path, std::vector<int16_t>* x,
                        std::string* err) {
  if (path.size() <= 3 || path.compare(path.size() - 3, 3, ".pb") != 0)
    return ref::load_input(g, path, x, err);
  onnx_in::Dense pb;
  if (!onnx_in::read_tensor_file(path, &pb, err)) return false;
  const Tensor& t = *g.tensor(g.input.tensor);
  if (!pb.is_float || pb.count() != t.shape.elems()) {
    *err = path + ": error: a tensor of " + std::to_string(pb.count()) + " " +
           (pb.is_float ? "float" : "integer") + " values; the input " + t.name + " needs " +
           std::to_string(t.shape.elems()) + " float values\n";
    return false;
  }
  x->clear();
  for (float v : pb.f) x->push_back(ref::round_sat16(std::ldexp(double(v), t.frac)));
  return true;
}

int load_graph(const std::string& path, const std::string& mode, Graph* g, std::ostream& err) {
  std::optional<Mode> m;
  if (!mode.empty()) {
    m = mode_from_string(mode);
    if (!m) {
      err << "autotiler: unknown mode '" << mode << "' (expected per_input_channel or int32)\n";
      return 2;
    }
  }
  std::string e;
  if (onnx_in::is_onnx_path(path)) {
    onnx_in::FloatParams p;
    if (!onnx_in::import_onnx_file(path, onnx_in::ImportOptions{}, g, &p, &e)) {
      err << e;
      return 1;
    }
    return -1;  // float32: no arithmetic mode to override
  }
  if (!parse_graph_file(path, g, &e)) {
    err << e;
    return 1;
  }
  if (m) *g = with_mode(*g, *m);
  return -1;
}

void add_model_options(Args* a, ModelOptions* o) {
  a->option("--frame", "WxH", "ONNX model: the camera frame its input is cropped from", &o->frame);
  a->option("--crop", "X,Y", "ONNX model: where the crop starts in the frame (default 0,0)",
            &o->crop);
  a->option("--pixel-scale", "S", "ONNX model: its input is pixel * S (1/255 or a decimal)",
            &o->pixel_scale);
}

int load_graph_or_model(const std::string& path, const std::string& mode, const ModelOptions& o,
                        Graph* g, ref::WeightSet* w, bool* has_weights, std::ostream& err) {
  *has_weights = false;
  if (!onnx_in::is_onnx_path(path)) {
    if (!o.frame.empty() || !o.crop.empty() || !o.pixel_scale.empty()) {
      err << "autotiler: --frame, --crop and --pixel-scale are for ONNX models; " << path
          << " holds its own preprocessing\n";
      return 2;
    }
    return load_graph(path, mode, g, err);
  }
  if (!mode.empty()) {
    err << "autotiler: --mode is for fixed16 graphs; " << path << " is a float32 ONNX model\n";
    return 2;
  }
  onnx_in::ImportOptions io;
  std::string e;
  if (!onnx_in::parse_import_options(o.frame, o.crop, o.pixel_scale, &io, &e)) {
    err << "autotiler: " << e << "\n";
    return 2;
  }
  onnx_in::FloatParams p;
  if (!onnx_in::import_onnx_file(path, io, g, &p, &e)) {
    err << e;
    return 1;
  }
  w->nodes.assign(g->nodes.size(), ref::NodeParams{});
  for (size_t i = 0; i < g->nodes.size(); ++i) {
    w->nodes[i].weights_f = std::move(p.weights[i]);
    w->nodes[i].bias_f = std::move(p.bias[i]);
  }
  *has_weights = true;
  return -1;
}

bool parse_real(const std::string& s, double lo, double hi, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(x) || x < lo || x > hi) return false;
  *v = x;
  return true;
}

std::string grouped(int64_t v) {
  const bool neg = v < 0;
  std::string d = std::to_string(neg ? -(v + 1) + uint64_t(1) : uint64_t(v));
  std::string s;
  for (size_t i = 0; i < d.size(); ++i) {
    if (i && (d.size() - i) % 3 == 0) s += ',';
    s += d[i];
  }
  return neg ? "-" + s : s;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void Table::print(std::ostream& os) const {
  std::vector<size_t> w;
  for (const auto& r : rows_)
    for (size_t i = 0; i < r.size(); ++i) {
      if (w.size() <= i) w.push_back(0);
      w[i] = std::max(w[i], r[i].size());
    }
  size_t total = 0;
  for (size_t x : w) total += x + 2;
  for (size_t ri = 0; ri < rows_.size(); ++ri) {
    const auto& r = rows_[ri];
    if (r.empty()) {
      os << std::string(total > 2 ? total - 2 : 0, '-') << "\n";
      continue;
    }
    std::string line;
    for (size_t i = 0; i < r.size(); ++i) {
      const std::string& c = r[i];
      const bool num =
          ri > 0 && !c.empty() &&
          (std::isdigit(static_cast<unsigned char>(c[0])) || (c[0] == '-' && c.size() > 1));
      const std::string pad(w[i] - c.size(), ' ');
      line += num ? pad + c : c + pad;
      if (i + 1 < r.size()) line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    os << line << "\n";
  }
}

}  // namespace at::cli
