// Whether two graphs are the same IR, locations and the file name aside; why says where
// they differ first.
#pragma once

#include <cstring>
#include <string>

#include "ir/graph.h"

namespace at::test {

inline bool same_op(const Op& a, const Op& b) {
  return a.kind == b.kind && a.stage == b.stage && a.kh == b.kh && a.kw == b.kw && a.sh == b.sh &&
         a.sw == b.sw && a.pad_top == b.pad_top && a.pad_left == b.pad_left &&
         a.pad_bottom == b.pad_bottom && a.pad_right == b.pad_right && a.group == b.group &&
         a.out == b.out && a.ceil_mode == b.ceil_mode &&
         a.count_include_pad == b.count_include_pad && a.begin == b.begin && a.end == b.end &&
         std::memcmp(&a.alpha, &b.alpha, sizeof(float)) == 0 &&
         std::memcmp(&a.lo, &b.lo, sizeof(float)) == 0 &&
         std::memcmp(&a.hi, &b.hi, sizeof(float)) == 0;
}

inline bool same_param(const std::optional<Param>& a, const std::optional<Param>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  const ParamSource &s = a->src, &t = b->src;
  return a->count == b->count && a->dtype == b->dtype && a->frac == b->frac &&
         a->scale == b->scale && s.kind == t.kind && s.file == t.file && s.seed == t.seed &&
         s.lo == t.lo && s.hi == t.hi && s.has_sum == t.has_sum && s.sum == t.sum;
}

inline bool same_graph(const Graph& a, const Graph& b, std::string* why) {
  auto no = [&](const std::string& w) {
    *why = w;
    return false;
  };
  if (a.name != b.name) return no("name");
  if (a.weights != b.weights || a.weights_dir != b.weights_dir) return no("weights");
  const Input &i = a.input, &j = b.input;
  if (i.tensor != j.tensor || i.frame_w != j.frame_w || i.frame_h != j.frame_h ||
      i.crop_x != j.crop_x || i.crop_y != j.crop_y || i.pixel_scale != j.pixel_scale ||
      i.pixel_scale_text != j.pixel_scale_text)
    return no("input");
  if (a.tensors.size() != b.tensors.size()) return no("tensor count");
  for (size_t k = 0; k < a.tensors.size(); ++k) {
    const Tensor &s = a.tensors[k], &t = b.tensors[k];
    if (s.name != t.name || s.shape != t.shape || s.dtype != t.dtype || s.frac != t.frac ||
        s.scale != t.scale)
      return no("tensor " + s.name);
  }
  if (a.nodes.size() != b.nodes.size()) return no("node count");
  for (size_t k = 0; k < a.nodes.size(); ++k) {
    const Node &m = a.nodes[k], &n = b.nodes[k];
    if (m.name != n.name || m.inputs != n.inputs || m.output != n.output || m.mode != n.mode ||
        m.shift != n.shift || m.ops.size() != n.ops.size())
      return no("node " + m.name);
    for (size_t o = 0; o < m.ops.size(); ++o)
      if (!same_op(m.ops[o], n.ops[o])) return no("node " + m.name + " op " + std::to_string(o));
    if (!same_param(m.weights, n.weights)) return no("node " + m.name + " weights");
    if (!same_param(m.bias, n.bias)) return no("node " + m.name + " bias");
  }
  if (a.outputs != b.outputs) return no("outputs");
  return true;
}

}  // namespace at::test
