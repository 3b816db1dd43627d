// slice: the channels [begin, end) of the input, in order (ONNX Slice, Split and Gather of
// constant indices on the channel axis; a 2-D [1, N] tensor's features are its channels).
// A node's body.
#include "ops/common.h"
#include "ops/op.h"
#include "ref/int8_ctx.h"

namespace at {
namespace {

class SliceOp final : public OpDef {
 public:
  SliceOp() : OpDef(OpKind::kSlice) {
    quant_scale = QuantScale::kInput;
    attrs = {attr_int("begin", &Op::begin, true, 0), attr_int("end", &Op::end, true, 1)};
    attrs_hint = "begin, end";
  }

  std::string check_attrs(const Op& op, const char** key) const override {
    *key = "end";
    if (op.end != 0 && op.end <= op.begin)
      return "end " + num(op.end) + " must be larger than begin " + num(op.begin);
    return "";
  }

  bool infer(const Op& op, ShapeCtx& c, Shape* s) const override {
    if (op.end > s->c)
      return c.d->error(op.loc, "slice [" + num(op.begin) + ", " + num(op.end) +
                                    ") beyond the input's " + num(s->c) + " channels (" +
                                    to_string(*s) + ")");
    s->c = op.end - op.begin;
    return true;
  }

  std::string word(const Op& op) const override {
    return "slice" + num(op.begin) + ".." + num(op.end);
  }
  std::string note(const Op& op) const override {
    return " channels [" + num(op.begin) + ", " + num(op.end) + ")";
  }

  template <typename T>
  static void cut(const Op& op, std::vector<T>* cur, Shape* s) {
    const int64_t hw = int64_t(s->h) * s->w;
    *cur = std::vector<T>(cur->begin() + op.begin * hw, cur->begin() + op.end * hw);
    s->c = op.end - op.begin;
  }
  void reference(const Op& op, const RefCtx&, std::vector<int16_t>* cur, Shape* s) const override {
    cut(op, cur, s);
  }
  void reference_float(const Op& op, const FloatCtx&, std::vector<float>* cur,
                       Shape* s) const override {
    cut(op, cur, s);
  }

  bool nonnegative(const Op&, bool in) const override { return in; }

  bool reference_int8(const Op& op, const Int8Ctx&, std::vector<int32_t>* cur, Shape* s,
                      std::string*) const override {
    *cur = ref::int8::slice(*cur, *s, op.begin, op.end, s);
    return true;
  }
};

}  // namespace

AT_OP_ROW(Slice, SliceOp)

}  // namespace at
