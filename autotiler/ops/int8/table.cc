// The int8 kernel rows, one per op the GAP8 code generator runs on int8 tensors.
#include "ops/int8/common8.h"

namespace at::int8 {

const OpDef& conv8();
const OpDef& max_pool8();
const OpDef& avg_pool8();
const OpDef& linear8();
const OpDef& clip8();
const OpDef& relu8();
const OpDef& leaky_relu8();
const OpDef& add8();
const OpDef& sigmoid8();
const OpDef& flatten8();
const OpDef& slice8();
const OpDef& global_avg_pool8();
const OpDef& softmax8();
const OpDef& concat8();

const OpDef* kernel_row(OpKind k) {
  // One row a line, outside clang-format (it packs a long list).
  // clang-format off
  static const std::vector<const OpDef*> rows = {
      &conv8(),
      &max_pool8(),
      &avg_pool8(),
      &linear8(),
      &clip8(),
      &relu8(),
      &leaky_relu8(),
      &add8(),
      &sigmoid8(),
      &flatten8(),
      &slice8(),
      &global_avg_pool8(),
      &softmax8(),
      &concat8(),
  };
  // clang-format on
  for (const OpDef* r : rows)
    if (r->kind == k) return r;
  return nullptr;
}

}  // namespace at::int8
