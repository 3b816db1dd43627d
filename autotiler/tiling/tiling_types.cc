// The value types of tiling.h that know no op (the op-dependent parts are in tiling.cc).
#include <algorithm>

#include "tiling/tiling.h"

namespace at {

const char* to_string(Scheme s) {
  return s == Scheme::kFeature ? "feature" : "spatial";
}

const char* to_string(WeightsMode w) {
  static const char* const kNames[] = {"none", "resident", "per_kout", "per_step"};
  return kNames[int(w)];
}

const L1Buffer* Tiling::buffer(const std::string& n) const {
  for (const L1Buffer& b : buffers)
    if (b.name == n) return &b;
  return nullptr;
}

int64_t TilingPlan::l1_peak() const {
  int64_t m = 0;
  for (const NodeTiling& n : nodes) m = std::max(m, n.best.l1_bytes);
  return m;
}

double TilingPlan::predicted_cycles() const {
  double s = 0;
  for (const NodeTiling& n : nodes) s += n.best.cost.total();
  return s;
}

}  // namespace at

namespace at {

bool TilingPlan::int8() const {
  for (const NodeTiling& n : nodes)
    if (!n.nk.int8) return false;
  return !nodes.empty();
}

}  // namespace at
