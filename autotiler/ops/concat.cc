// concat: two or more inputs of the same H x W stacked along the channels, in input order
// (ONNX Concat on axis 1); channel-major, that is the inputs' values one after the other.
// Fixed16: the inputs must share the output's frac; int8/uint8: each input is requantised
// to the output's scale (the quantiser gives the inputs it can that scale, so that their
// producers write them into their slices: ops/placement.h). The GAP8 kernel copies only what
// is not placed (ops/concat_copy.h); the int8 row is ops/int8/concat8.cc.
#include "codegen/c_writer.h"
#include "ops/common.h"
#include "ops/concat_copy.h"
#include "ops/op.h"
#include "ref/int8_ctx.h"

namespace at {
namespace {

class ConcatOp final : public OpDef {
 public:
  ConcatOp() : OpDef(OpKind::kConcat) {
    inputs = 0;
    int8_inputs_share = true;
    fixed16_inputs_share = true;
    places_inputs = true;
    codegen = true;
  }

  static std::string q(const std::string& s) { return "'" + s + "'"; }

  bool infer(const Op&, ShapeCtx& c, Shape* s) const override {
    const Tensor& a = *c.ins[0];
    int64_t ch = a.shape.c;
    for (size_t k = 1; k < c.ins.size(); ++k) {
      const Tensor& b = *c.ins[k];
      const Loc& at = c.ns.input_locs[k];
      if (b.shape.h != a.shape.h || b.shape.w != a.shape.w)
        return c.d->error(at, "shape mismatch: concat of " + q(a.name) + " (" + to_string(a.shape) +
                                  ") and " + q(b.name) + " (" + to_string(b.shape) +
                                  "): the maps must have the same H x W");
      if (b.dtype == DType::kFixed16 && a.dtype == DType::kFixed16 && b.frac != a.frac)
        return c.d->error(at, "frac mismatch: concat of " + q(a.name) + " (frac " + num(a.frac) +
                                  ") and " + q(b.name) + " (frac " + num(b.frac) + ")");
      ch += b.shape.c;
    }
    if (ch > INT32_MAX)
      return c.d->error(c.ns.input_locs.back(),
                        "concat of " + num(ch) + " channels: more than 32-bit sizes allow");
    *s = Shape{int(ch), a.shape.h, a.shape.w};
    return true;
  }

  void reference(const Op&, const RefCtx& c, std::vector<int16_t>* cur, Shape* s) const override {
    for (size_t k = 1; c.tensor(k); ++k) {
      const std::vector<int16_t>& b = *c.input(k);
      cur->insert(cur->end(), b.begin(), b.end());
      s->c += c.tensor(k)->shape.c;
    }
  }

  void reference_float(const Op&, const FloatCtx& c, std::vector<float>* cur,
                       Shape* s) const override {
    for (size_t k = 1; c.tensor(k); ++k) {
      const std::vector<float> b = c.input(k);
      cur->insert(cur->end(), b.begin(), b.end());
      s->c += c.tensor(k)->shape.c;
    }
  }

  bool nonnegative(const Op&, bool in) const override { return in; }

  bool check_kernel(const Graph& g, const Node&, NodeKernel* nk, std::string*) const override {
    concat_copies(g, nk->node, nk);
    return true;
  }
  std::vector<Tiling> candidates(const NodeKernel& nk) const override { return concat_tilings(nk); }
  // The copies move values unchanged: no compute to fit, the row is the node's DMA alone.
  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    return complete_concat(nk, tab, 0, 0, t);
  }
  std::string label(const Tiling& t) const override { return concat_label(t); }
  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    std::vector<double>& r = tab->rows["concat"];
    if (r.size() != 2) r = {0, 0};
    return {&r[0], &r[1]};
  }
  void emit(CWriter& w, const NodeEmit& e) const override { emit_concat(w, e); }

  bool reference_int8(const Op&, const Int8Ctx& c, std::vector<int32_t>* cur, Shape* s,
                      std::string*) const override {
    std::vector<const std::vector<int32_t>*> ins;
    std::vector<Shape> shapes;
    std::vector<quant::Multiplier> m;
    for (size_t k = 0; k < c.n.inputs.size(); ++k) {
      ins.push_back(c.input(k));
      shapes.push_back(c.tensor(k)->shape);
      m.push_back(quant::multiplier_shift(double(c.tensor(k)->scale) / ref::int8::out_scale(c)));
    }
    *cur = ref::int8::concat(ins, shapes, m, ref::int8::out_clamp(c), s);
    return true;
  }
};

}  // namespace

AT_OP_ROW(Concat, ConcatOp)

}  // namespace at
