// The plan options a memory-plan property test runs a graph through: every planner with
// every combination of the passes (reorder, in-place element-wise, weight prefetch, and
// with `chunks` weight chunks of 512 bytes).
#pragma once

#include <string>
#include <vector>

#include "memory/memory_plan.h"

namespace at::mem::testing {

struct PlanVariant {
  std::string label;  // "<planner> flags <bits>"
  PlanOptions opt;
};

inline std::vector<PlanVariant> plan_variants(bool chunks) {
  std::vector<PlanVariant> v;
  for (const std::string& planner : planner_names())
    for (int flags = 0; flags < (chunks ? 16 : 8); ++flags) {
      PlanVariant p;
      p.label = planner + " flags " + std::to_string(flags);
      p.opt.planner = planner;
      p.opt.reorder = flags & 1;
      p.opt.inplace_eltwise = flags & 2;
      p.opt.prefetch_weights = flags & 4;
      p.opt.weight_chunk_bytes = (flags & 8) ? 512 : 0;
      v.push_back(p);
    }
  return v;
}

}  // namespace at::mem::testing
