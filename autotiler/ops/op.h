// The op table: every op of the graph file is described once, by one OpDef in a file of its
// own (ops/<op>.cc), and found through op_def(kind). The rows are ir/ops.def.
//
// An OpDef serves every layer that needs to know what an op is:
//   front    its attributes and their checks, where it may stand in a node (prologue, body,
//            epilogue), its inputs and parameters, shape inference (verify), the word the
//            tables use and its MACs (stats);
//   ref      the fixed-point reference (both arithmetic modes) and the float reference;
//   tiling   for a body op: the node kernel it makes with its fused ops, the candidate
//            tilings, the L1 buffers and cost of one (complete), the cost-model row it fits;
//   memory   whether it may run in place, how its weights split into output channels;
//   codegen  the node function it emits, with the basic-kernel call (bk_*); the same
//            argument description sizes the kernel scratch in process (bk_*_buffer_size).
// Passes hold no list of ops: they ask the table.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "front/diag.h"
#include "front/source_map.h"
#include "ir/graph.h"
#include "tiling/cost_model.h"
#include "tiling/node_kernel.h"
#include "tiling/tiling.h"

namespace at {

class CWriter;
struct NodeEmit;
struct Int8Ctx;  // ref/int8_ctx.h

// One attribute of an op in the graph file: `conv: {k: [3, 1], stride: 2, pad: 1, out: 32}`.
// kInt: one integer (kBool: 0 or 1, written false/true); kPair: one integer for both or
// [h, w]; kPads: one integer for all four sides, [h, w] (top = bottom, left = right) or
// [top, left, bottom, right]; kFloat: a real number (also .inf, -.inf).
struct AttrSpec {
  enum class Type { kInt, kBool, kPair, kPads, kFloat };
  const char* key = nullptr;
  Type type = Type::kInt;
  int Op::*f[4] = {};       // the fields: kInt, kBool: f[0]; kPair: h, w; kPads: t, l, b, r
  float Op::*ff = nullptr;  // kFloat
  bool required = false;
  int lo = 1;                 // smallest value of each integer
  bool at_least_msg = false;  // out of range below: "<key> must be at least <lo>, got <v>"
  bool default_k = false;     // missing: the kernel's kh, kw (a pool's stride)
};
inline AttrSpec attr_int(const char* key, int Op::*f, bool required, int lo,
                         bool at_least_msg = false) {
  AttrSpec a;
  a.key = key;
  a.f[0] = f;
  a.required = required;
  a.lo = lo;
  a.at_least_msg = at_least_msg;
  return a;
}
inline AttrSpec attr_bool(const char* key, int Op::*f) {
  AttrSpec a = attr_int(key, f, false, 0);
  a.type = AttrSpec::Type::kBool;
  return a;
}
inline AttrSpec attr_pair(const char* key, int Op::*h, int Op::*w, bool required, int lo,
                          bool at_least_msg = false, bool default_k = false) {
  AttrSpec a = attr_int(key, h, required, lo, at_least_msg);
  a.type = AttrSpec::Type::kPair;
  a.f[1] = w;
  a.default_k = default_k;
  return a;
}
// `pad`: Op's four padding fields, each >= 0.
AttrSpec attr_pads();
inline AttrSpec attr_float(const char* key, float Op::*f, bool required) {
  AttrSpec a;
  a.key = key;
  a.type = AttrSpec::Type::kFloat;
  a.ff = f;
  a.required = required;
  return a;
}

// What an op's shape inference sees: the node (its parameter counts are filled here), where
// its keys are in the file, its input tensors, the diagnostics.
struct ShapeCtx {
  Node& n;
  const front::NodeSource& ns;
  const std::vector<const Tensor*>& ins;
  Diag* d;
};

// What an op's reference sees: its node, the node's parameters, and the node's inputs.
struct RefCtx {
  const Node& n;
  const std::vector<int16_t>& weights;
  const std::vector<int16_t>& bias;
  int cout = 0;  // channels of the node's output
  std::function<const std::vector<int16_t>*(size_t k)> input;
  std::function<const Tensor*(size_t k)> tensor;  // the node's k-th input tensor
  const Tensor* out = nullptr;                    // the node's output tensor
};
struct FloatCtx {
  const Node& n;
  const std::vector<float>& weights;  // real values
  const std::vector<float>& bias;
  int cout = 0;
  std::function<std::vector<float>(size_t k)> input;
  std::function<const Tensor*(size_t k)> tensor;  // the node's k-th input tensor
  const Tensor* out = nullptr;                    // the node's output tensor
};

// Whether an op may stand in a stage of a node.
enum StageMask : unsigned { kInPrologue = 1, kInBody = 2, kInEpilogue = 4 };

// A row of the table: an op's facts as data, its behaviour as virtual functions whose
// defaults fit an op that does not take part in a layer (no shape change, no kernel).
class OpDef {
 public:
  explicit OpDef(OpKind k) : kind(k) {}
  virtual ~OpDef() = default;

  OpKind kind;  // the name is to_string(kind) (ir/ops.def)

  // ---- graph file (front/parse.cc)
  std::vector<AttrSpec> attrs;  // read in this order; empty: the op takes no parameters
  const char* attrs_hint = "";  // "op 'x' needs parameters (<hint>)"
  // A check across attributes, after each one is read: a message and the key to point at,
  // or an empty message.
  virtual std::string check_attrs(const Op&, const char** /*key*/) const { return ""; }

  // ---- composition and parameters (front/verify.cc)
  unsigned stages = kInBody;
  std::vector<OpKind> prologues, epilogues;  // body ops: the ops that may fuse around it
  int inputs = 1;                            // the node's inputs; 0: two or more (concat)
  bool has_weights = false;                  // the node has weights (and rescales: its shift)
  bool own_bias = false;                     // takes the node's bias (linear; set_bias for a conv)
  bool needs_bias = false;                   // and cannot do without it (set_bias)
  // fixed16: the output's frac may differ from the input's (sigmoid, softmax: the result is
  // a probability); the other ops without weights keep the input's.
  bool free_frac = false;
  // Shape of the op's output from s (the value so far in the node); fills parameter counts.
  virtual bool infer(const Op&, ShapeCtx&, Shape*) const { return true; }

  // ---- statistics (front/stats.cc)
  bool convolution = false;  // counted in the conv MACs
  virtual int64_t macs(const Op&, const Shape& /*in*/, const Shape& /*out*/) const { return 0; }
  virtual std::string word(const Op& op) const { return to_string(op.kind); }

  // ---- reference (ref/executor.cc, ref/float_ref.cc): cur and s, in and out
  virtual void reference(const Op&, const RefCtx&, std::vector<int16_t>* /*cur*/,
                         Shape* /*s*/) const {}
  virtual void reference_float(const Op&, const FloatCtx&, std::vector<float>* /*cur*/,
                               Shape* /*s*/) const {}

  // ---- the node kernel (tiling/): every op of a node adds itself; the body checks the rest.
  // codegen: the GAP8 code generator has a kernel for this body op; without it tiling
  // rejects the node ("op 'x' is not supported by the GAP8 code generator yet").
  bool codegen = false;
  // An int8 kernel row (ops/int8/): found by kernel_def for the nodes of int8 graphs, its
  // tiling and codegen members replace the op's own.
  bool int8_row = false;
  virtual void fuse(const Op&, NodeKernel*) const {}
  virtual bool check_kernel(const Graph&, const Node&, NodeKernel*, std::string* /*why*/) const {
    return true;
  }
  // Scheme and tile sizes of every tiling worth trying; complete_tiling fills the rest.
  virtual std::vector<Tiling> candidates(const NodeKernel&) const { return {}; }
  virtual bool complete(const NodeKernel&, const CostTable&, Tiling*) const { return false; }
  // A completed candidate the search keeps only when none of the node's others fits L1 (an
  // int8 conv's K_in split: its cost rows are not calibrated on splits yet).
  virtual bool fallback(const Tiling&) const { return false; }
  virtual std::string label(const Tiling&) const { return ""; }
  // The cost-table coefficients a node's compute features multiply, in feature order (what
  // calibration fits); a missing row (conv: per kernel size, stride, mode) is added.
  virtual std::vector<double*> cost_row(CostTable*, const NodeKernel&) const { return {}; }
  // The row that serves a node whose own row is missing or too thinly sampled to be fitted
  // alone (conv: per kernel path and mode); the node's own row where there is no such split.
  virtual std::vector<double*> general_cost_row(CostTable* t, const NodeKernel& nk) const {
    return cost_row(t, nk);
  }

  // ---- memory (memory/)
  bool in_place = false;         // element-wise: the output may take an input's L2 buffer
  bool streams_weights = false;  // weights may come to L2 in chunks of output channels
  // The output is the inputs one after the other (concat): their producers may write them
  // into its slices, so that the node moves nothing (ops/placement.h).
  bool places_inputs = false;
  virtual int64_t weight_rows(const Shape& out) const { return out.c; }  // of the weights

  // ---- codegen (codegen/)
  virtual std::string note(const Op&) const { return ""; }  // in comments: " 3x3/2 pad 1"
  virtual void emit(CWriter&, const NodeEmit&) const {}

  // ---- int8 parameters (int8 kernel rows): the bytes of node weights and bias in L2 and L3,
  // and the L3 image's bytes of them, in the layout the kernel reads (packed at generate
  // time); -1: the graph's count in its own type.
  virtual int64_t param_bytes(const NodeKernel&, bool /*bias*/) const { return -1; }
  virtual bool pack_params(const NodeKernel&, const std::vector<int8_t>& /*w*/,
                           const std::vector<int32_t>& /*b*/, std::vector<uint8_t>* /*wb*/,
                           std::vector<uint8_t>* /*bb*/) const {
    return false;
  }
  // The same for the node's tiling, where the layout follows it (an int8 conv split over
  // input channels packs each step's weights as one piece); by default the untiled layout.
  virtual bool pack_tiled_params(const NodeKernel& nk, const Tiling& /*t*/,
                                 const std::vector<int8_t>& w, const std::vector<int32_t>& b,
                                 std::vector<uint8_t>* wb, std::vector<uint8_t>* bb) const {
    return pack_params(nk, w, b, wb, bb);
  }

  // ---- quantisation (quant/) and the int8 reference (ref/int8_executor.cc)
  // How a quantised graph scales the op's output (docs/quantization.md): its own calibrated
  // range; the input's scale or Q format (the values move or are clamped, never rescaled);
  // uint8 at 1/256 (a probability).
  enum class QuantScale { kOwn, kInput, kUnit };
  QuantScale quant_scale = QuantScale::kOwn;
  bool int8_inputs_share = false;     // every input takes the output's scale (concat)
  bool fixed16_inputs_share = false;  // inputs and output have one Q format (add, concat)
  float quant_input_cap = 0;          // > 0: the range of a tensor only this op reads is capped
  // The op only clamps (relu, clip): a tensor only such ops read needs no more range than
  // their outputs have, since what lies beyond is clamped away either way.
  bool quant_clamps = false;
  // Whether the output can be negative given whether the input can (uint8 if it cannot).
  virtual bool nonnegative(const Op&, bool /*input_nonnegative*/) const { return false; }
  // The int8 reference (docs/arithmetic.md, "int8 arithmetic"): cur and s, in and out.
  // False with a reason when the op has none or the graph breaks its scale rules.
  virtual bool reference_int8(const Op&, const Int8Ctx&, std::vector<int32_t>* /*cur*/,
                              Shape* /*s*/, std::string* why) const {
    *why = "op '" + std::string(to_string(kind)) + "' has no int8 reference";
    return false;
  }
};

// Defines the row function <def>Def() of ir/ops.def for the OpDef subclass Class.
#define AT_OP_ROW(def, Class) \
  const OpDef& def##Def() {   \
    static const Class op;    \
    return op;                \
  }

const OpDef& op_def(OpKind k);
// The row whose tiling and codegen run a node: for an int8 node the op's int8 kernel row
// (ops/int8/) when it has one, else (and for fixed16) the op's row.
const OpDef& kernel_def(OpKind k, bool int8);
// Every row, in the order of ir/ops.def.
const std::vector<const OpDef*>& op_table();

// The body op of a node (the first op in the body stage that can be a body), or nullptr; and
// its row.
const Op* body_op(const Node& n);
const OpDef* body_def(const Node& n);

}  // namespace at
