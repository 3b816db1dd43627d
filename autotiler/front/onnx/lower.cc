#include "front/onnx/lower.h"

#include <cctype>
#include <map>
#include <set>

namespace at::onnx_in {
namespace {

// A node or file name from an ONNX name: ONNX allows empty and repeated node names, the
// IR needs unique non-empty ones.
std::string unique(std::string base, std::set<std::string>* taken) {
  if (base.empty()) base = "node";
  std::string s = base;
  for (int k = 2; !taken->insert(s).second; ++k) s = base + "_" + std::to_string(k);
  return s;
}

// A name as the graph format takes it: control characters (which it refuses) written as
// "\xNN"; everything else is kept (the writer quotes, the code generator escapes).
std::string graph_text(const std::string& name) {
  std::string s;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      static const char kHex[] = "0123456789abcdef";
      s += std::string("\\x") + kHex[u >> 4] + kHex[u & 15];
    } else {
      s += c;
    }
  }
  return s;
}

// Tensor names of the graph, each ONNX name mapped once (kept unique after graph_text).
class TensorNames {
 public:
  const std::string& operator()(const std::string& onnx_name) {
    auto it = map_.find(onnx_name);
    if (it != map_.end()) return it->second;
    return map_.emplace(onnx_name, unique(graph_text(onnx_name), &taken_)).first->second;
  }

 private:
  std::map<std::string, std::string> map_;
  std::set<std::string> taken_;
};

// File-name-safe: letters, digits, '-', '_' and '.' (not leading), the rest '_'.
std::string file_stem(const std::string& name) {
  std::string s;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) || c == '-' || c == '_' || (c == '.' && !s.empty()) ? c : '_';
  }
  if (s.size() > 64) s.resize(64);
  return s.empty() ? "p" : s;
}

Shape shape_of(const std::vector<int64_t>& dims) {
  const Chw c = to_chw(dims);
  return Shape{int(c.c), int(c.h), int(c.w)};
}

Op op(const char* kind, Stage stage = Stage::kBody) {
  Op o;
  o.kind = *op_from_string(kind);
  o.stage = stage;
  return o;
}

Op window(const char* kind, const Layer& l) {
  Op o = op(kind);
  o.kh = l.kh;
  o.kw = l.kw;
  o.sh = l.sh;
  o.sw = l.sw;
  o.pad_top = l.pad_top;
  o.pad_left = l.pad_left;
  o.pad_bottom = l.pad_bottom;
  o.pad_right = l.pad_right;
  o.ceil_mode = l.ceil_mode;
  o.count_include_pad = l.count_include_pad;
  return o;
}

Param float_param(int64_t count, const std::string& file) {
  Param p;
  p.count = count;
  p.dtype = DType::kFloat32;
  p.src.kind = ParamSource::Kind::kFile;
  p.src.file = file;
  return p;
}

}  // namespace

bool lower(const Layers& ls, const std::string& name, const ImportOptions& opt, Graph* g,
           FloatParams* p, OnnxDiag* d) {
  *g = Graph{};
  *p = FloatParams{};
  TensorNames tn;
  g->name = graph_text(name);
  g->file = d->file();
  g->weights = "weights";
  g->input.tensor = tn(ls.input);
  g->input.frame_w = opt.frame_w;
  g->input.frame_h = opt.frame_h;
  g->input.crop_x = opt.crop_x;
  g->input.crop_y = opt.crop_y;
  g->input.pixel_scale = opt.pixel_scale;
  g->input.pixel_scale_text = opt.pixel_scale_text;
  Tensor in;
  in.name = tn(ls.input);
  in.shape = shape_of(ls.input_dims);
  in.dtype = DType::kFloat32;
  g->tensors.push_back(in);
  std::set<std::string> names, files;
  for (const Layer& l : ls.layers) {
    Node n;
    n.name = unique(l.src.name.empty()
                        ? std::string(to_string(l.kind)) + "_" + std::to_string(l.src.index)
                        : graph_text(l.src.name),
                    &names);
    for (const std::string& i : l.inputs) n.inputs.push_back(tn(i));
    n.output = tn(l.output);
    std::vector<float> w, b;
    switch (l.kind) {
      case LayerKind::kConv: {
        if (!l.bias.empty()) n.ops.push_back(op("set_bias", Stage::kPrologue));
        Op o = window("conv", l);
        o.group = l.group;
        o.out = l.out;
        n.ops.push_back(o);
        w = l.weights;
        b = l.bias;
        break;
      }
      case LayerKind::kLinear: {
        Op o = op("linear");
        o.out = l.out;
        n.ops.push_back(o);
        w = l.weights;
        b = l.bias;
        break;
      }
      case LayerKind::kMaxPool:
        n.ops.push_back(window("max_pool", l));
        break;
      case LayerKind::kAvgPool:
        n.ops.push_back(window("avg_pool", l));
        break;
      case LayerKind::kClip: {
        Op o = op("clip");
        o.lo = l.lo;
        o.hi = l.hi;
        n.ops.push_back(o);
        break;
      }
      case LayerKind::kLeakyRelu: {
        Op o = op("leaky_relu");
        o.alpha = l.alpha;
        n.ops.push_back(o);
        break;
      }
      case LayerKind::kSlice: {
        Op o = op("slice");
        o.begin = l.begin;
        o.end = l.end;
        n.ops.push_back(o);
        break;
      }
      case LayerKind::kPad:
      case LayerKind::kBatchNorm:
        return d->node_error(l.src, "internal: a layer was not folded");
      default:
        n.ops.push_back(op(to_string(l.kind)));
        break;
    }
    const std::string stem = unique(file_stem(n.name), &files);
    if (!w.empty()) n.weights = float_param(int64_t(w.size()), stem + ".weight.npy");
    if (!b.empty()) n.bias = float_param(int64_t(b.size()), stem + ".bias.npy");
    Tensor t;
    t.name = tn(l.output);
    const std::vector<int64_t>* dims = ls.dims(l.output);
    if (!dims) return d->node_error(l.src, "internal: no shape for " + quoted(l.output));
    t.shape = shape_of(*dims);
    t.dtype = DType::kFloat32;
    g->tensors.push_back(t);
    g->nodes.push_back(std::move(n));
    p->weights.push_back(std::move(w));
    p->bias.push_back(std::move(b));
  }
  for (const std::string& o : ls.outputs) g->outputs.push_back(tn(o));
  return true;
}

}  // namespace at::onnx_in
