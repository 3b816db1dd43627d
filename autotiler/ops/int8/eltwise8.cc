// The element-wise int8 kernel rows: clip, relu, leaky_relu (bk8_act), add (bk8_add, two
// scales), sigmoid (bk8_sigmoid, its 256-entry table in L1) and the copies flatten and slice
// (the bytes through L1, no kernel). Tiles of contiguous bytes over the cores, in place in
// the input tile (ops/int8/common8.h).
#include <cmath>

#include "bk/bk8.h"
#include "ops/int8/common8.h"
#include "quant/tables.h"
#include "ref/int8_ops.h"

namespace at::int8 {
namespace {

class Eltwise8 : public OpDef {
 public:
  Eltwise8(OpKind k, int n_inputs, const char* row, std::vector<double> defaults)
      : OpDef(k), row_(row), defaults_(std::move(defaults)) {
    int8_row = true;
    inputs = n_inputs;
    epilogues = op_def(k).epilogues;
    stages = op_def(k).stages;
  }
  void fuse(const Op& op, NodeKernel* nk) const override {
    if (op.stage == Stage::kEpilogue) fuse_clamp(op, nk);
  }
  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    return eltwise_tilings(nk, 1);
  }
  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const std::vector<double> c = cost_row8(tab, row_, defaults_);
    if (!complete_eltwise(nk, tab, inputs, c[0], c[1], t, 1)) return false;
    add_tables(t);
    return true;
  }
  std::string label(const Tiling& t) const override { return eltwise_label(t); }
  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return cost_row8_ptrs(tab, row_, defaults_);
  }
  virtual void add_tables(Tiling*) const {}

 private:
  const char* row_;
  std::vector<double> defaults_;
};

// clip, relu, leaky_relu: out = clamp(requant(q)), a change of scale or type with it.
class Act8 final : public Eltwise8 {
 public:
  explicit Act8(OpKind k) : Eltwise8(k, 1, "int8 act", {300, 1.5}) {}
  void fuse(const Op& op, NodeKernel* nk) const override {
    // The body's own clamp (relu: lo 0; clip: its bounds) is what the epilogue's would be.
    if (op.kind != OpKind::kLeakyRelu) fuse_clamp(op, nk);
  }
  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const Op& op = *body_op(e.nd);
    const double r = nk.in_scale / nk.out_scale;
    const quant::Multiplier m = quant::multiplier_shift(r);
    const bool leaky = op.kind == OpKind::kLeakyRelu;
    const quant::Multiplier mn =
        leaky ? quant::multiplier_shift(std::fabs(double(op.alpha)) * r) : quant::Multiplier{};
    std::vector<BkArg> args = {
        {"in", "x"},
        {"out", "x"},
        {"n", "(uint32_t)en"},
        {"kind", leaky ? "BK8_ACT_LEAKY" : "BK8_ACT_REQUANT"},
        {"in_unsigned", nk.in_unsigned ? "1" : "0"},
        {"m", strf("%d /* r = s_in / s_out = %.9g */", m.m, r)},
        {"sh", strf("%d", m.n)},
    };
    if (leaky) {
      args.push_back({"mn", strf("%d /* |alpha| * r */", mn.m)});
      args.push_back({"shn", strf("%d", mn.n)});
      args.push_back({"neg_negate", op.alpha < 0 ? "1" : "0"});
    }
    args.push_back({"lo", strf("%d", nk.lo)});
    args.push_back({"hi", strf("%d", nk.hi)});
    emit_eltwise8(w, e, 1, "bk8_act", "bk8_act_args_t", args, 0);
  }
};

class Add8 final : public Eltwise8 {
 public:
  Add8() : Eltwise8(OpKind::kAdd, 2, "int8 add", {300, 3}) {
    epilogues = {OpKind::kRelu, OpKind::kClip};  // the clamp (tiling/fuse8.h)
  }
  bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) const override {
    if (nk->in2_scale <= 0 || nk->in_scale <= 0) return fail(why, "an int8 add needs input scales");
    return true;
  }
  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const quant::Multiplier2 m =
        quant::multiplier_shift2(nk.in_scale / nk.out_scale, nk.in2_scale / nk.out_scale);
    emit_eltwise8(
        w, e, 2, "bk8_add", "bk8_add_args_t",
        {
            {"in", "x"},
            {"in2", l1(e.t, "in2", "t & 1")},
            {"out", "x"},
            {"n", "(uint32_t)en"},
            {"in_unsigned", nk.in_unsigned ? "1" : "0"},
            {"in2_unsigned", nk.in2_unsigned ? "1" : "0"},
            {"ma", strf("%d /* s_a / s_out = %.9g */", m.ma, nk.in_scale / nk.out_scale)},
            {"mb", strf("%d /* s_b / s_out = %.9g */", m.mb, nk.in2_scale / nk.out_scale)},
            {"sh", strf("%d", m.n)},
            {"lo", strf("%d", nk.lo)},
            {"hi", strf("%d", nk.hi)},
        },
        0);
  }
};

class Sigmoid8 final : public Eltwise8 {
 public:
  Sigmoid8() : Eltwise8(OpKind::kSigmoid, 1, "int8 sigmoid", {300, 2}) {}
  bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) const override {
    if (!nk->out_unsigned || nk->out_scale != double(1.0f / 256))
      return fail(why, "an int8 sigmoid's output is uint8 with scale 1/256");
    return true;
  }
  void add_tables(Tiling* t) const override {
    add_buffer(t, "table", "the sigmoid table T[256] (uint8)", 256, 1);
    t->buffers.back().ctype = "uint8_t";
  }
  void emit(CWriter& w, const NodeEmit& e) const override {
    const NodeKernel& nk = e.nk;
    const std::array<uint8_t, 256> tab = quant::sigmoid_table(nk.in_scale, nk.in_unsigned);
    CWriter pre;
    emit_array(pre, "uint8_t", e.p + "_table", std::vector<int64_t>(tab.begin(), tab.end()),
               strf("sigmoid(q * %.9g) * 256, q = %s", nk.in_scale,
                    nk.in_unsigned ? "0..255" : "-128..127 at [q + 128]"));
    std::vector<std::string> lines;
    std::string s = pre.str();
    for (size_t p = 0; p < s.size();) {
      const size_t q = s.find('\n', p);
      lines.push_back(s.substr(p, q - p));
      p = q == std::string::npos ? s.size() : q + 1;
    }
    emit_eltwise8(w, e, 1, "bk8_sigmoid", "bk8_sigmoid_args_t",
                  {
                      {"in", "x"},
                      {"out", "x"},
                      {"table", "l1_table"},
                      {"n", "(uint32_t)en"},
                      {"in_unsigned", nk.in_unsigned ? "1" : "0"},
                  },
                  0, lines, e.p + "_table");
  }
};

// flatten and slice: the values stay as they are; the node moves them (its output is a
// buffer of its own in the memory plan).
class Copy8 final : public Eltwise8 {
 public:
  explicit Copy8(OpKind k) : Eltwise8(k, 1, "int8 copy", {0, 0}) {}
  bool check_kernel(const Graph&, const Node&, NodeKernel* nk, std::string* why) const override {
    if (nk->in_scale != nk->out_scale || nk->in_unsigned != nk->out_unsigned)
      return fail(
          why, "an int8 " + std::string(to_string(nk->kind)) + " keeps its input's type and scale");
    return true;
  }
  void emit(CWriter& w, const NodeEmit& e) const override {
    const Op& op = *body_op(e.nd);
    const int64_t off = op.kind == OpKind::kSlice ? int64_t(op.begin) * e.nk.in.h * e.nk.in.w : 0;
    emit_eltwise8(w, e, 1, nullptr, "", {}, off);
  }
};

}  // namespace

const OpDef& clip8() {
  static const Act8 r(OpKind::kClip);
  return r;
}
const OpDef& relu8() {
  static const Act8 r(OpKind::kRelu);
  return r;
}
const OpDef& leaky_relu8() {
  static const Act8 r(OpKind::kLeakyRelu);
  return r;
}
const OpDef& add8() {
  static const Add8 r;
  return r;
}
const OpDef& sigmoid8() {
  static const Sigmoid8 r;
  return r;
}
const OpDef& flatten8() {
  static const Copy8 r(OpKind::kFlatten);
  return r;
}
const OpDef& slice8() {
  static const Copy8 r(OpKind::kSlice);
  return r;
}

}  // namespace at::int8
