// The int8 fusion rule (tiling/fuse8.h walks the graph): which node merges into its
// producer, and how.
#include "ops/int8/fusion.h"

#include <algorithm>

#include "ops/op.h"
#include "ref/int8_ops.h"

namespace at::int8 {

bool is8(const Tensor& t) {
  return t.dtype == DType::kInt8 || t.dtype == DType::kUint8;
}

namespace {

// The clamp of a node's output of type out_unsigned at scale s after its relu / clip
// epilogues (ref/int8_ops.h); the same as the integer reference applies.
ref::int8::Clamp node_clamp(const std::vector<Op>& ops, bool out_unsigned, double s) {
  ref::int8::Clamp c = ref::int8::type_clamp(out_unsigned);
  for (const Op& op : ops) {
    if (op.stage != Stage::kEpilogue) continue;
    if (op.kind == OpKind::kRelu) c = ref::int8::with_relu(c);
    if (op.kind == OpKind::kClip) c = ref::int8::with_clip(c, op.lo, op.hi, s);
  }
  return c;
}

}  // namespace

bool can_fuse(const Graph& g, const Node& p, const Node& c) {
  const Op* pb = body_op(p);
  const Op* cb = body_op(c);
  if (!pb || !cb || c.ops.size() != 1 || c.inputs.size() != 1 || c.weights || c.bias) return false;
  const std::vector<OpKind>& epi = kernel_def(pb->kind, true).epilogues;
  if (std::find(epi.begin(), epi.end(), cb->kind) == epi.end()) return false;
  for (const Op& op : p.ops)
    if (op.kind == cb->kind && op.kind == OpKind::kMaxPool) return false;  // one pool
  const Tensor* t = g.tensor(p.output);
  const Tensor* o = g.tensor(c.output);
  if (!t || !o || !is8(*t) || !is8(*o) || t->scale != o->scale) return false;
  if (cb->kind == OpKind::kMaxPool) {
    // A pool keeps its type; the epilogue pool of the kernels is a plain one.
    if (t->dtype != o->dtype || !cb->square() || cb->pad_top || cb->pad_left || cb->pad_bottom ||
        cb->pad_right || cb->ceil_mode)
      return false;
    // relu / clip epilogues come after the pool in a node; they commute with it.
  }
  std::vector<Op> ops = p.ops;
  Op e = *cb;
  e.stage = Stage::kEpilogue;
  ops.push_back(e);
  const ref::int8::Clamp fused = node_clamp(ops, o->dtype == DType::kUint8, double(o->scale));
  const ref::int8::Clamp type_t = ref::int8::type_clamp(t->dtype == DType::kUint8);
  return fused.lo <= fused.hi && fused.lo >= type_t.lo && fused.hi <= type_t.hi;
}

void fuse_into(Node* p, const Node& c) {
  Op e = *body_op(c);
  e.stage = Stage::kEpilogue;
  // The pool before the clamps (the node's stage order), as the kernels apply them.
  if (e.kind == OpKind::kMaxPool) {
    auto at = std::find_if(p->ops.begin(), p->ops.end(),
                           [](const Op& op) { return op.stage == Stage::kEpilogue; });
    p->ops.insert(at, e);
  } else {
    p->ops.push_back(e);
  }
  p->output = c.output;
  p->name += "+" + c.name;
}

}  // namespace at::int8
