// What the importer turns an ONNX graph into before the IR: layers in execution order, each
// one op of the project (conv, pools, activations, add, concat, linear, flatten, slice) with
// ONNX's attributes resolved and its float parameters, plus the two ONNX ops that fold away
// (BatchNormalization into the conv before it, Pad into the window op after it).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "front/onnx/onnx_diag.h"

namespace at::onnx_in {

enum class LayerKind {
  kConv,
  kMaxPool,
  kAvgPool,
  kGlobalAvgPool,
  kRelu,
  kClip,
  kLeakyRelu,
  kSigmoid,
  kSoftmax,  // over the channels of the IR tensor
  kAdd,
  kConcat,  // on channels
  kLinear,
  kFlatten,    // C x H x W -> (C*H*W) x 1 x 1, the same values in the same order
  kSlice,      // channels [begin, end)
  kPad,        // folded into the next window op by fold_layers
  kBatchNorm,  // per channel y = x * weights[c] + bias[c]; folded or made a depthwise conv
};
const char* to_string(LayerKind k);

struct Layer {
  LayerKind kind = LayerKind::kRelu;
  NodeRef src;  // the ONNX node it comes from, for diagnostics
  std::vector<std::string> inputs;
  std::string output;
  int kh = 1, kw = 1, sh = 1, sw = 1;
  int pad_top = 0, pad_left = 0, pad_bottom = 0, pad_right = 0;
  int group = 1, out = 0;
  bool ceil_mode = false, count_include_pad = false;
  int begin = 0, end = 0;
  float alpha = 0.01f, lo = -INFINITY, hi = INFINITY;
  // conv: [out][in / group][kh][kw]; linear: [out][in]; batch norm: per-channel scale.
  std::vector<float> weights;
  std::vector<float> bias;  // empty: none
};

// A value's ONNX shape as the IR's C x H x W: [1,C,H,W] and [C,H,W] as they are, [1,N] and
// [N] as N x 1 x 1, [A,B] (A > 1) as A x B x 1, a scalar as 1 x 1 x 1. The row-major order
// of the ONNX tensor is the channel-major order of the IR one, so no data moves.
struct Chw {
  int64_t c = 1, h = 1, w = 1;
  bool operator==(const Chw& o) const { return c == o.c && h == o.h && w == o.w; }
};
Chw to_chw(const std::vector<int64_t>& dims);
// The ONNX axis that becomes the IR's channels (see to_chw).
int channel_axis(const std::vector<int64_t>& dims);

struct Layers {
  std::string input;
  std::vector<int64_t> input_dims;
  std::vector<Layer> layers;
  std::vector<std::string> outputs;
  // The ONNX shape of every tensor layers read or write.
  std::vector<std::pair<std::string, std::vector<int64_t>>> shapes;
  const std::vector<int64_t>* dims(const std::string& name) const;
};

}  // namespace at::onnx_in
