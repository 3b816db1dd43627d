#include "memory/inplace.h"

#include "ops/op.h"

namespace at::mem {

bool is_elementwise(const Node& n) {
  if (n.ops.empty()) return false;
  for (const Op& op : n.ops)
    if (!op_def(op.kind).in_place) return false;
  return true;
}

int inplace_input(const Graph& g, const Node& n,
                  const std::function<bool(const std::string&)>& dies_here) {
  if (!is_elementwise(n)) return -1;
  const Tensor* out = g.tensor(n.output);
  if (!out) return -1;
  for (size_t k = 0; k < n.inputs.size(); ++k) {
    const Tensor* in = g.tensor(n.inputs[k]);
    if (in && in->bytes() == out->bytes() && dies_here(n.inputs[k])) return int(k);
  }
  return -1;
}

}  // namespace at::mem
