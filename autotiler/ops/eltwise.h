// What the element-wise ops (relu, add) share: tiles of contiguous elements over the cores,
// computed in place (tiling/build.h), and a cost row of two coefficients, fixed + per
// element per core.
#pragma once

#include "ops/op.h"
#include "tiling/build.h"

namespace at {

class EltwiseOpDef : public OpDef {
 public:
  // fixed, per_elem: the op's coefficients in the cost table.
  EltwiseOpDef(OpKind k, int n_inputs, double CostTable::*fixed, double CostTable::*per_elem)
      : OpDef(k), fixed_(fixed), per_elem_(per_elem) {
    inputs = n_inputs;
    in_place = true;
    codegen = true;
  }
  std::vector<Tiling> candidates(const NodeKernel& nk) const override {
    return eltwise_tilings(nk);
  }
  bool complete(const NodeKernel& nk, const CostTable& tab, Tiling* t) const override {
    return complete_eltwise(nk, tab, inputs, tab.*fixed_, tab.*per_elem_, t);
  }
  std::string label(const Tiling& t) const override { return eltwise_label(t); }
  std::vector<double*> cost_row(CostTable* tab, const NodeKernel&) const override {
    return {&(tab->*fixed_), &(tab->*per_elem_)};
  }

 private:
  double CostTable::*fixed_;
  double CostTable::*per_elem_;
};

}  // namespace at
