// Offset planning: interval packing of buffer lifetimes into one L2 area (no stacks), the
// dynamic-storage-allocation problem. Buffers whose lifetimes do not intersect may share
// addresses freely.
//
// Heuristic: place buffers one by one, each at the best-fitting (or first) gap among the
// already placed buffers it is live with, for several orders (size, lifetime, area, start);
// then improve the best order by pairwise swaps. Exact: for at most exact_max_buffers, a
// branch and bound over packings in which every buffer rests at 0 or on top of a buffer it
// is live with (every packing compacts to one), in offset order; bound: for each step, the
// bytes that still have to fit above the current offset. Example: four buffers a[0,1] 4 B,
// b[1,2] 4 B, c[2,3] 4 B, d[0,0] 4 B: lower bound 8, packing a@0 d@4 b@4 c@0 (peak 8).
#pragma once

#include "memory/planner.h"

namespace at::mem {

struct OffsetOptions {
  int exact_max_buffers = 14;
  int64_t node_budget = 2000000;  // branch-and-bound nodes
  int64_t improve_evals = 20000;  // greedy re-packings tried by the swap search
};

class OffsetPlanner : public Planner {
 public:
  explicit OffsetPlanner(OffsetOptions o = {}) : opt_(o) {}
  const char* name() const override { return "offset"; }
  bool plan(const std::vector<Buffer>& buffers, int64_t capacity, Plan* out,
            std::string* err) const override;

 private:
  OffsetOptions opt_;
};

}  // namespace at::mem
