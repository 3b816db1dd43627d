// The graph IR: tensors with shapes and Q formats, and node kernels in dependency order.
//
// A Graph is what the front end (parse + verify + shape inference) produces and what every
// later pass (reference executor, tiling, memory planning, emission) consumes. It is a
// plain value: passes take it by const reference and return new values.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace at {

// A position in a graph file, for diagnostics. line and col are 1-based; 0 means unknown.
struct Loc {
  std::string file;
  int line = 0;
  int col = 0;
};

// Channel-major (C x H x W) shape of a tensor. A 2-D tensor [1, N] (after flatten, or a
// linear's output) is N x 1 x 1: its N values are the channels, so the channel-major layout
// of a map and its flattening are the same bytes.
struct Shape {
  int c = 0;
  int h = 0;
  int w = 0;
  int64_t elems() const { return int64_t(c) * h * w; }
  bool operator==(const Shape& o) const { return c == o.c && h == o.h && w == o.w; }
  bool operator!=(const Shape& o) const { return !(*this == o); }
};
std::string to_string(const Shape& s);  // "32x50x50"

// Element type of a tensor or a parameter. kFixed16: int16 with a power-of-two scale
// (Tensor::frac); kInt8 / kUint8: 8-bit with a per-tensor real scale (real = scale * q, zero
// point 0); kFloat32: real values; kInt32: parameters only (an int8 node's bias).
enum class DType { kFixed16, kFloat32, kInt8, kUint8, kInt32 };
const char* to_string(DType t);  // "fixed16", "float32", "int8", "uint8", "int32"
std::optional<DType> dtype_from_string(const std::string& s);
int dtype_bytes(DType t);  // 2, 4, 1, 1, 4
int64_t bytes(const Shape& s, DType t);

// The arithmetic of a node that accumulates (conv, linear); see docs/graph-format.md.
enum class Mode {
  kPerInputChannel,  // GAP8 Fixed16 kernels: round and saturate to int16 after every input
                     // channel (the released DroNet checksums need this)
  kInt32,            // one 32-bit accumulation, one final round and saturate
};
const char* to_string(Mode m);  // "per_input_channel", "int32"
std::optional<Mode> mode_from_string(const std::string& s);

// Basic kernels a node kernel is composed of. The one list of them: ops.def.
enum class OpKind {
#define AT_OP(id, name, def) id,
#include "ir/ops.def"
#undef AT_OP
};
const char* to_string(OpKind k);  // the graph-file name: "set_bias", "conv", ...
std::optional<OpKind> op_from_string(const std::string& s);

enum class Stage { kPrologue, kBody, kEpilogue };

// One op of a node with its attributes (docs/graph-format.md, "Ops"); an op reads only the
// fields of its own attributes, the others keep their defaults.
struct Op {
  OpKind kind = OpKind::kConv;
  Stage stage = Stage::kBody;
  int kh = 1, kw = 1;  // conv: kernel; pools: window (the graph file's `k`)
  int sh = 1, sw = 1;  // conv, pools: stride (`stride`)
  // conv, pools: zero (max_pool: -inf) padding at each side (`pad`), ONNX's order of `pads`
  int pad_top = 0, pad_left = 0, pad_bottom = 0, pad_right = 0;
  int group = 1;              // conv: 1 dense; the input channels for depthwise (`group`)
  int out = 0;                // conv: output channels; linear: outputs (`out`)
  int ceil_mode = 0;          // pools: 1 = output size rounds up (`ceil_mode`)
  int count_include_pad = 0;  // avg_pool: 1 = padding counts in the divisor
  int begin = 0, end = 0;     // slice: channels [begin, end)
  float alpha = 0.01f;        // leaky_relu: slope below 0
  float lo = -INFINITY;       // clip: min
  float hi = INFINITY;        // clip: max
  Loc loc;

  // The kernel, stride and padding are one number each (the square, symmetric case).
  bool square() const {
    return kh == kw && sh == sw && pad_top == pad_left && pad_top == pad_bottom &&
           pad_top == pad_right;
  }
  // Output rows and columns of a window op over h x w (conv, pools), ONNX's formula:
  // floor or ceil((h + pads - k) / stride) + 1; with ceil_mode a window that would start in
  // the bottom or right padding is dropped.
  // (Verified graphs have outputs below 2^31.)
  int out_h(int h) const { return int(window_dim(h, kh, sh, pad_top, pad_bottom, ceil_mode)); }
  int out_w(int w) const { return int(window_dim(w, kw, sw, pad_left, pad_right, ceil_mode)); }

  // Along one axis: n inputs, window k, stride s, padding p0 before and p1 after; 0 when the
  // window does not fit.
  static int64_t window_dim(int64_t n, int k, int s, int p0, int p1, bool ceil) {
    const int64_t span = n + p0 + p1 - k;
    if (span < 0 || s < 1) return 0;
    int64_t o = ceil ? (span + s - 1) / s + 1 : span / s + 1;
    if (ceil && (o - 1) * s >= n + p0) --o;
    return o;
  }
};

// Where the values of a weights or bias tensor come from.
struct ParamSource {
  enum class Kind { kFile, kSynthetic } kind = Kind::kFile;
  std::string file;   // kFile: name resolved against the weights directory at run time
  uint32_t seed = 0;  // kSynthetic: deterministic generator seed
  int lo = -256;      // kSynthetic: inclusive value range
  int hi = 255;
  bool has_sum = false;  // the graph gives the expected checksum (sum of uint16 words)
  uint32_t sum = 0;
  Loc loc;
};

struct Param {
  int64_t count = 0;  // elements; weights: [out][in / group][kh][kw] or [out][in], bias: [out]
  DType dtype = DType::kFixed16;
  int frac = 0;  // kFixed16: fractional bits
  // kInt8 weights: one scale per output channel, or one for all; kInt32 bias: none (its
  // scale follows from the input's and the weights'). Empty for the other types.
  std::vector<float> scale;
  ParamSource src;

  Param() = default;
  Param(int64_t count_, int frac_, ParamSource src_ = {})  // a fixed16 parameter
      : count(count_), frac(frac_), src(std::move(src_)) {}
};

struct Node {
  std::string name;
  Loc loc;
  std::vector<std::string> inputs;  // tensor names; add takes two, concat two or more
  std::string output;               // tensor name
  std::vector<Op> ops;              // prologue, body, epilogue, in execution order
  std::optional<Param> weights;     // conv, linear
  std::optional<Param> bias;        // set_bias (conv), linear
  Mode mode = Mode::kPerInputChannel;

  // Filled by shape inference.
  int shift = 0;  // normalisation shift N = weight frac + input frac - output frac
  const Op* find(OpKind k) const {
    for (const Op& op : ops)
      if (op.kind == k) return &op;
    return nullptr;
  }
  bool has(OpKind k) const { return find(k) != nullptr; }
};

struct Tensor {
  std::string name;
  Shape shape;
  DType dtype = DType::kFixed16;
  int frac = 0;       // kFixed16: fractional bits of the int16 values, 0..15
  float scale = 0.f;  // kInt8, kUint8: real = scale * q (> 0)
  Loc loc;            // where it is declared (the input, or the node producing it)
  int64_t bytes() const { return at::bytes(shape, dtype); }

  Tensor() = default;
  Tensor(std::string name_, Shape shape_, int frac_, Loc loc_ = {})  // a fixed16 tensor
      : name(std::move(name_)), shape(shape_), frac(frac_), loc(std::move(loc_)) {}
};

// The network input and its preprocessing. A camera frame (8-bit grey) of frame_w x
// frame_h is cropped at (crop_x, crop_y) to the tensor's H x W. A pixel p becomes: fixed16,
// the int16 p read with the tensor's frac (8 for DroNet: p / 256); float32, the real value
// p * pixel_scale; int8/uint8, q = p with the tensor's scale = pixel_scale.
struct Input {
  std::string tensor;
  int frame_w = 0;  // 0: no camera frame, the input is the tensor itself
  int frame_h = 0;
  int crop_x = 0;
  int crop_y = 0;
  double pixel_scale = 0;        // 0: not given (fixed16 reads pixels with the frac)
  std::string pixel_scale_text;  // as written: "1/255" or a decimal ("0.00392156862")

  Input() = default;
  Input(std::string tensor_, int frame_w_ = 0, int frame_h_ = 0, int crop_x_ = 0, int crop_y_ = 0)
      : tensor(std::move(tensor_)),
        frame_w(frame_w_),
        frame_h(frame_h_),
        crop_x(crop_x_),
        crop_y(crop_y_) {}
};

struct Graph {
  std::string name;
  std::string file;  // the graph file it was read from (as given, for diagnostics)
  // The folder of the parameter files: the graph file's `weights`, as written (relative to
  // the graph file) and resolved against the graph file's folder; empty when not given.
  std::string weights;
  std::string weights_dir;
  Input input;
  std::vector<Tensor> tensors;       // input first, then node outputs in node order
  std::vector<Node> nodes;           // in a valid execution (dependency) order
  std::vector<std::string> outputs;  // network outputs (tensor names)

  const Tensor* tensor(const std::string& name) const;
  const Node* node(const std::string& name) const;
  // Index of the node that produces tensor, or -1 for the input.
  int producer(const std::string& tensor) const;
};

}  // namespace at
