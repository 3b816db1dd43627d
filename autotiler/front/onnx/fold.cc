#include "front/onnx/fold.h"

#include <algorithm>
#include <set>

namespace at::onnx_in {
namespace {

int producer(const Layers& ls, const std::string& t) {
  for (size_t k = 0; k < ls.layers.size(); ++k)
    if (ls.layers[k].output == t) return int(k);
  return -1;
}

std::vector<int> consumers(const Layers& ls, const std::string& t) {
  std::vector<int> r;
  for (size_t k = 0; k < ls.layers.size(); ++k)
    for (const std::string& in : ls.layers[k].inputs)
      if (in == t) {
        r.push_back(int(k));
        break;
      }
  return r;
}

bool is_output(const Layers& ls, const std::string& t) {
  return std::find(ls.outputs.begin(), ls.outputs.end(), t) != ls.outputs.end();
}

// Scales every output row of a conv or linear by s[o] and adds b[o] to its bias.
void scale_rows(Layer* p, const std::vector<float>& s, const std::vector<float>& b) {
  const size_t rows = size_t(p->out), per = p->weights.size() / rows;
  if (p->bias.empty()) p->bias.assign(rows, 0.f);
  for (size_t o = 0; o < rows; ++o) {
    for (size_t k = 0; k < per; ++k) p->weights[o * per + k] *= s[o];
    p->bias[o] = p->bias[o] * s[o] + b[o];
  }
}

bool non_negative(const Layers& ls, const std::string& t) {
  const int p = producer(ls, t);
  if (p < 0) return false;
  const Layer& l = ls.layers[size_t(p)];
  return l.kind == LayerKind::kRelu || l.kind == LayerKind::kSigmoid ||
         (l.kind == LayerKind::kClip && l.lo >= 0);
}

}  // namespace

bool fold_layers(Layers* ls, OnnxDiag* d) {
  std::vector<bool> gone(ls->layers.size(), false);
  for (size_t k = 0; k < ls->layers.size(); ++k) {
    Layer& bn = ls->layers[k];
    if (bn.kind != LayerKind::kBatchNorm) continue;
    const int p = producer(*ls, bn.inputs[0]);
    Layer* prev = p < 0 ? nullptr : &ls->layers[size_t(p)];
    if (prev && (prev->kind == LayerKind::kConv || prev->kind == LayerKind::kLinear) &&
        prev->out == bn.out && consumers(*ls, prev->output).size() == 1 &&
        !is_output(*ls, prev->output)) {
      scale_rows(prev, bn.weights, bn.bias);
      prev->output = bn.output;
      gone[k] = true;
      continue;
    }
    // y = x * s + b per channel: a depthwise 1x1 conv.
    bn.kind = LayerKind::kConv;
    bn.group = bn.out;
  }
  for (size_t k = 0; k < ls->layers.size(); ++k) {
    const Layer& pad = ls->layers[k];
    if (pad.kind != LayerKind::kPad) continue;
    const std::vector<int> users = consumers(*ls, pad.output);
    if (is_output(*ls, pad.output))
      return d->node_error(pad.src,
                           "a Pad cannot be a graph output: it folds into the window op after it");
    for (int u : users) {
      const Layer& l = ls->layers[size_t(u)];
      const bool ok =
          l.kind == LayerKind::kConv ||
          (l.kind == LayerKind::kAvgPool &&
           (l.count_include_pad || !(l.pad_top || l.pad_left || l.pad_bottom || l.pad_right))) ||
          (l.kind == LayerKind::kMaxPool && non_negative(*ls, pad.inputs[0]));
      if (!ok)
        return d->node_error(pad.src,
                             "a zero Pad folds into the Conv or AveragePool that reads it (or a "
                             "MaxPool after Relu); " +
                                 describe(l.src) + " reads it");
    }
    for (int u : users) {
      Layer& l = ls->layers[size_t(u)];
      l.pad_top += pad.pad_top;
      l.pad_left += pad.pad_left;
      l.pad_bottom += pad.pad_bottom;
      l.pad_right += pad.pad_right;
      if (l.kind == LayerKind::kAvgPool) l.count_include_pad = true;
      if (l.pad_top >= l.kh || l.pad_bottom >= l.kh || l.pad_left >= l.kw || l.pad_right >= l.kw)
        return d->node_error(pad.src, "folded into " + describe(l.src) +
                                          ", the padding would reach a whole kernel or more");
      for (std::string& in : l.inputs)
        if (in == pad.output) in = pad.inputs[0];
    }
    gone[k] = true;
  }
  std::vector<Layer> kept;
  for (size_t k = 0; k < ls->layers.size(); ++k)
    if (!gone[k]) kept.push_back(std::move(ls->layers[k]));
  ls->layers = std::move(kept);
  return true;
}

void drop_dead_layers(Layers* ls) {
  std::set<std::string> live(ls->outputs.begin(), ls->outputs.end());
  std::vector<bool> keep(ls->layers.size(), false);
  for (size_t k = ls->layers.size(); k-- > 0;) {
    const Layer& l = ls->layers[k];
    if (!live.count(l.output)) continue;
    keep[k] = true;
    live.insert(l.inputs.begin(), l.inputs.end());
  }
  std::vector<Layer> kept;
  for (size_t k = 0; k < ls->layers.size(); ++k)
    if (keep[k]) kept.push_back(std::move(ls->layers[k]));
  ls->layers = std::move(kept);
}

}  // namespace at::onnx_in
