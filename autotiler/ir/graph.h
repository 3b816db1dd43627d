// The graph IR: tensors with shapes and Q formats, and node kernels in dependency order.
//
// A Graph is what the front end (parse + verify + shape inference) produces and what every
// later pass (reference executor, tiling, memory planning, emission) consumes. It is a
// plain value: passes take it by const reference and return new values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace at {

// A position in a graph file, for diagnostics. line and col are 1-based; 0 means unknown.
struct Loc {
  std::string file;
  int line = 0;
  int col = 0;
};

// Channel-major (C x H x W) shape of an int16 tensor.
struct Shape {
  int c = 0;
  int h = 0;
  int w = 0;
  int64_t elems() const { return int64_t(c) * h * w; }
  int64_t bytes() const { return elems() * 2; }
  bool operator==(const Shape& o) const { return c == o.c && h == o.h && w == o.w; }
  bool operator!=(const Shape& o) const { return !(*this == o); }
};
std::string to_string(const Shape& s);  // "32x50x50"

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

struct Op {
  OpKind kind = OpKind::kConv;
  Stage stage = Stage::kBody;
  int k = 1;       // conv: kernel size (square); max_pool: window
  int stride = 1;  // conv, max_pool
  int pad = 0;     // conv: symmetric padding, (k-1)/2 style, PyTorch semantics
  int out = 0;     // conv: output channels; linear: outputs (the graph file's `out`)
  Loc loc;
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
  int64_t count = 0;  // int16 elements; weights: [out][in][kh][kw], bias: [out]
  int frac = 0;       // fractional bits
  ParamSource src;
};

struct Node {
  std::string name;
  Loc loc;
  std::vector<std::string> inputs;  // tensor names; add takes two, the others one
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
  int frac = 0;  // fractional bits of the int16 values, 0..15
  Loc loc;       // where it is declared (the input, or the node producing it)
};

// The network input. A camera frame (8-bit grey) of frame_w x frame_h is cropped at
// (crop_x, crop_y) to the tensor's H x W; each pixel becomes an int16 equal to the pixel
// value, read with the tensor's fractional bits (8 for DroNet: pixel / 256).
struct Input {
  std::string tensor;
  int frame_w = 0;  // 0: no camera frame, the input is the tensor itself
  int frame_h = 0;
  int crop_x = 0;
  int crop_y = 0;
};

struct Graph {
  std::string name;
  std::string file;  // the graph file it was read from (as given, for diagnostics)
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
