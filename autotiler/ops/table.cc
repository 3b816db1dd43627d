#include "ops/op.h"

namespace at {

#define AT_OP(id, name, def) const OpDef& def##Def();
#include "ir/ops.def"
#undef AT_OP

const std::vector<const OpDef*>& op_table() {
  static const std::vector<const OpDef*> table = {
#define AT_OP(id, name, def) &def##Def(),
#include "ir/ops.def"
#undef AT_OP
  };
  return table;
}

AttrSpec attr_pads() {
  AttrSpec a = attr_int("pad", &Op::pad_top, false, 0);
  a.type = AttrSpec::Type::kPads;
  a.f[1] = &Op::pad_left;
  a.f[2] = &Op::pad_bottom;
  a.f[3] = &Op::pad_right;
  return a;
}

const OpDef& op_def(OpKind k) {
  return *op_table()[size_t(k)];
}

const Op* body_op(const Node& n) {
  for (const Op& op : n.ops)
    if (op.stage == Stage::kBody && (op_def(op.kind).stages & kInBody)) return &op;
  return nullptr;
}

const OpDef* body_def(const Node& n) {
  const Op* op = body_op(n);
  return op ? &op_def(op->kind) : nullptr;
}

}  // namespace at

#include "ops/int8/common8.h"

namespace at {

const OpDef& kernel_def(OpKind k, bool int8) {
  if (int8)
    if (const OpDef* r = int8::kernel_row(k)) return *r;
  return op_def(k);
}

}  // namespace at
