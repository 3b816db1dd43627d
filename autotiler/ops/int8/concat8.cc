// The int8 concat row: inputs placed by their producers or copied into their slices, those of
// another scale or type requantised on the way (ops/concat_copy.h).
#include "ops/concat_copy.h"
#include "ops/int8/common8.h"

namespace at::int8 {
namespace {

// The requantising copies cost as bk8_act's forks until calibration fits the row.
const std::vector<double> kDefaults = {300, 1.5};
const char* const kRow = "int8 concat";

class Concat8 final : public OpDef {
 public:
  Concat8() : OpDef(OpKind::kConcat) {
    int8_row = true;
    inputs = 0;
    places_inputs = true;
  }
  bool check_kernel(const Graph& g, const Node&, NodeKernel* nk, std::string*) const override {
    concat_copies(g, nk->node, nk);
    return true;
  }
  std::vector<Tiling> candidates(const NodeKernel& nk) const override { return concat_tilings(nk); }
  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    const std::vector<double> c = cost_row8(tab, kRow, kDefaults);
    return complete_concat(nk, tab, c[0], c[1], t);
  }
  std::string label(const Tiling& t) const override { return concat_label(t); }
  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return cost_row8_ptrs(tab, kRow, kDefaults);
  }
  void emit(CWriter& w, const NodeEmit& e) const override { emit_concat(w, e); }
};

}  // namespace

const OpDef& concat8() {
  static const Concat8 r;
  return r;
}

}  // namespace at::int8
