// The tiler's view of one node kernel: its body op (the op table's row, ops/op.h) with the
// ops fused around it (a conv's bias, ReLU and max-pool; an add's ReLU), with the shapes and
// parameters the tiling, the cost model and the emitter need. Everything else in the tiler
// works on this, not on the raw op list.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"

namespace at {

struct NodeKernel {
  OpKind kind = OpKind::kConv;  // the body op
  int node = -1;
  Shape in;                         // first input
  Shape out;                        // final output (after pooling)
  Shape conv_out;                   // conv: the convolution's output before pooling; others: == out
  int k = 1, stride = 1, pad = 0;   // conv
  int pool_k = 0, pool_stride = 0;  // conv with fused pool, or pool
  bool has_bias = false;
  bool relu = false;
  int shift = 0;
  Mode mode = Mode::kPerInputChannel;
  int64_t macs = 0;

  // int8 graphs (every tensor int8 or uint8; docs/arithmetic.md, "int8 arithmetic"): the
  // node runs the op's int8 kernel row (ops/int8/, kernel_def), with 1-byte activations.
  bool int8 = false;
  bool in_unsigned = false, in2_unsigned = false, out_unsigned = false;
  double in_scale = 0, in2_scale = 0, out_scale = 0;  // real value of one step
  int lo = -128, hi = 127;  // the output's clamp: its type with the fused ReLU / Clip
  // The general window of an int8 conv or pool (k, stride, pad above are its rows: kh,
  // stride_h, pad_top): columns, bottom padding, depthwise; group: the conv's groups
  // (depthwise: the input channels), each output channel reading in.c / group input channels.
  int kw = 1, stride_w = 1, pad_left = 0, pad_right = 0, pad_bottom = 0;
  bool depthwise = false;
  int group = 1;
  // concat: per input, the elements the node copies into the input's slice of the output
  // (0: its producer writes it there, ops/placement.h), and whether the copy requantises
  // (int8: another scale or type). Empty: not known, every input is copied.
  std::vector<int64_t> copy_elems;
  std::vector<bool> copy_requant;
  int elem_bytes() const { return int8 ? 1 : 2; }
  int64_t taps() const { return int8 ? int64_t(k) * kw : int64_t(k) * k; }

  int cin() const { return in.c; }
  int cout() const { return out.c; }
  int64_t nin() const { return in.elems(); }  // linear, eltwise
};

// Input rows [y0, y0+rows) of a conv or pool that produce final output rows [o0, o1), with
// the virtual padding rows at each side (clipped at the map's border). A node without a conv
// is a 1x1 window of stride 1 before its pooling.
struct RowSpan {
  int in_y0 = 0, in_rows = 0;
  int pad_top = 0, pad_bottom = 0;
  int conv_rows = 0;  // conv output rows computed (pre-pool); pool: == output rows
};
RowSpan row_span(const NodeKernel& nk, int o0, int o1);

}  // namespace at
