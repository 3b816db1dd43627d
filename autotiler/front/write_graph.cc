#include "front/write_graph.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "ops/op.h"

namespace at {
namespace {

bool plain_char(char c, bool first) {
  const unsigned char u = static_cast<unsigned char>(c);
  if (std::isalpha(u) || c == '_') return true;
  return !first && (std::isdigit(u) || c == '-' || c == '.' || c == '/');
}

std::string list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s + "]";
}

std::string ints(std::initializer_list<int> v) {
  std::vector<std::string> s;
  for (int x : v) s.push_back(std::to_string(x));
  return list(s);
}

// Each attribute of op that differs from its default, as "key: value".
std::vector<std::string> attr_items(const Op& op) {
  const OpDef& d = op_def(op.kind);
  const Op def;
  std::vector<std::string> items;
  for (const AttrSpec& a : d.attrs) {
    std::string v;
    switch (a.type) {
      case AttrSpec::Type::kInt:
        if (!a.required && op.*a.f[0] == def.*a.f[0]) continue;
        v = std::to_string(op.*a.f[0]);
        break;
      case AttrSpec::Type::kBool:
        if (op.*a.f[0] == def.*a.f[0]) continue;
        v = op.*a.f[0] ? "true" : "false";
        break;
      case AttrSpec::Type::kFloat: {
        const float x = op.*a.ff, y = def.*a.ff;
        if (!a.required && (x == y || (std::isnan(x) && std::isnan(y)))) continue;
        v = yaml_real(x);
        break;
      }
      case AttrSpec::Type::kPair: {
        const int h = op.*a.f[0], w = op.*a.f[1];
        const int dh = a.default_k ? op.kh : def.*a.f[0], dw = a.default_k ? op.kw : def.*a.f[1];
        if (!a.required && h == dh && w == dw) continue;
        v = h == w ? std::to_string(h) : ints({h, w});
        break;
      }
      case AttrSpec::Type::kPads: {
        const int t = op.*a.f[0], l = op.*a.f[1], b = op.*a.f[2], r = op.*a.f[3];
        if (!t && !l && !b && !r) continue;
        v = t == l && t == b && t == r ? std::to_string(t)
            : t == b && l == r         ? ints({t, l})
                                       : ints({t, l, b, r});
        break;
      }
    }
    items.push_back(std::string(a.key) + ": " + v);
  }
  return items;
}

std::string op_text(const Op& op) {
  const std::vector<std::string> items = attr_items(op);
  if (items.empty()) return to_string(op.kind);
  std::string s = std::string(to_string(op.kind)) + ": {";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "}";
}

// The dtype a parameter gets when it names none (front/parse.cc).
DType default_param_dtype(DType graph, bool bias) {
  if (graph == DType::kInt8 || graph == DType::kUint8) return bias ? DType::kInt32 : DType::kInt8;
  return graph;
}

std::string param_text(const Param& p, DType def) {
  std::vector<std::string> items;
  if (p.src.kind == ParamSource::Kind::kFile) {
    items.push_back("file: " + yaml_name(p.src.file));
  } else {
    std::string s = "synthetic: {seed: " + std::to_string(p.src.seed);
    if (p.src.lo != -256 || p.src.hi != 255) s += ", range: " + ints({p.src.lo, p.src.hi});
    items.push_back(s + "}");
  }
  if (p.dtype != def) items.push_back(std::string("dtype: ") + to_string(p.dtype));
  if (p.dtype == DType::kFixed16) items.push_back("frac: " + std::to_string(p.frac));
  if (p.scale.size() == 1) {
    items.push_back("scale: " + yaml_real(p.scale[0]));
  } else if (!p.scale.empty()) {
    std::vector<std::string> v;
    for (float x : p.scale) v.push_back(yaml_real(x));
    items.push_back("scale: " + list(v));
  }
  if (p.src.has_sum) items.push_back("sum: " + std::to_string(p.src.sum));
  std::string s = "{";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "}";
}

bool is8(DType t) {
  return t == DType::kInt8 || t == DType::kUint8;
}

}  // namespace

std::string yaml_name(const std::string& s) {
  static const char* kWords[] = {"true", "false", "null", "yes", "no", "on", "off", "y", "n"};
  bool plain = !s.empty();
  for (size_t i = 0; plain && i < s.size(); ++i) plain = plain_char(s[i], i == 0);
  std::string lower;
  for (char c : s) lower += char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* w : kWords) plain = plain && lower != w;
  if (plain) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string yaml_real(float v) {
  if (std::isinf(v)) return v < 0 ? "-.inf" : ".inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", double(v));
  return b;
}

std::string write_graph(const Graph& g) {
  const Tensor& in = *g.tensor(g.input.tensor);
  const DType gd = in.dtype;
  std::string o;
  o += "name: " + yaml_name(g.name) + "\n";
  if (gd != DType::kFixed16) o += std::string("dtype: ") + to_string(gd) + "\n";
  // The graph's mode: the most common one; the nodes with another say theirs.
  std::map<Mode, int> modes;
  for (const Node& n : g.nodes) ++modes[n.mode];
  Mode mode = Mode::kPerInputChannel;
  for (const auto& [m, c] : modes)
    if (c > modes[mode]) mode = m;
  if (mode != Mode::kPerInputChannel) o += std::string("mode: ") + to_string(mode) + "\n";
  if (!g.weights.empty()) o += "weights: " + yaml_name(g.weights) + "\n";
  o += "input:\n";
  o += "  name: " + yaml_name(in.name) + "\n";
  o += "  shape: " + ints({in.shape.c, in.shape.h, in.shape.w}) + "\n";
  if (in.dtype == DType::kFixed16) o += "  frac: " + std::to_string(in.frac) + "\n";
  const bool scale_from_frame = is8(in.dtype) && g.input.frame_w && g.input.pixel_scale > 0;
  if (is8(in.dtype) && !scale_from_frame) o += "  scale: " + yaml_real(in.scale) + "\n";
  if (g.input.frame_w) {
    o += "  frame: {width: " + std::to_string(g.input.frame_w) +
         ", height: " + std::to_string(g.input.frame_h);
    if (g.input.crop_x) o += ", x: " + std::to_string(g.input.crop_x);
    if (g.input.crop_y) o += ", y: " + std::to_string(g.input.crop_y);
    if (!g.input.pixel_scale_text.empty()) o += ", pixel_scale: " + g.input.pixel_scale_text;
    o += "}\n";
  }
  o += "nodes:\n";
  for (const Node& n : g.nodes) {
    const Tensor& out = *g.tensor(n.output);
    const Tensor& first = *g.tensor(n.inputs.at(0));
    o += "  - name: " + yaml_name(n.name) + "\n";
    std::vector<std::string> ins;
    for (const std::string& s : n.inputs) ins.push_back(yaml_name(s));
    o += "    inputs: " + list(ins) + "\n";
    std::vector<std::string> oi;
    if (out.dtype != first.dtype) oi.push_back(std::string("dtype: ") + to_string(out.dtype));
    if (out.dtype == DType::kFixed16) oi.push_back("frac: " + std::to_string(out.frac));
    if (is8(out.dtype)) oi.push_back("scale: " + yaml_real(out.scale));
    if (oi.empty()) {
      o += "    output: " + yaml_name(out.name) + "\n";
    } else {
      std::string s = "{name: " + yaml_name(out.name);
      for (const std::string& x : oi) s += ", " + x;
      o += "    output: " + s + "}\n";
    }
    const char* keys[] = {"prologue", "body", "epilogue"};
    const Stage stages[] = {Stage::kPrologue, Stage::kBody, Stage::kEpilogue};
    for (int k = 0; k < 3; ++k) {
      std::vector<std::string> ops;
      for (const Op& op : n.ops)
        if (op.stage == stages[k]) ops.push_back(op_text(op));
      if (!ops.empty() || k == 1) o += std::string("    ") + keys[k] + ": " + list(ops) + "\n";
    }
    if (n.weights)
      o += "    weights: " + param_text(*n.weights, default_param_dtype(gd, false)) + "\n";
    if (n.bias) o += "    bias: " + param_text(*n.bias, default_param_dtype(gd, true)) + "\n";
    if (n.mode != mode) o += std::string("    mode: ") + to_string(n.mode) + "\n";
  }
  std::vector<std::string> outs;
  for (const std::string& s : g.outputs) outs.push_back(yaml_name(s));
  o += "outputs: " + list(outs) + "\n";
  return o;
}

}  // namespace at
