// The paper's linear allocation stacks in L2.
//
// TwoStackPlanner assigns every buffer to stack 0 or 1 so that the sum of the two stack
// peaks is minimal under LIFO (a stack pops only while its top is freed). Small instances
// are searched exactly by branch and bound in allocation order (first buffer fixed on stack
// 0 by symmetry; bound: the peaks so far and the most bytes live at once), seeded with a
// greedy assignment improved by single flips; past exact_max_buffers, or when the node
// budget runs out, the best assignment found is kept and Plan::optimal stays false.
// Example: DroNet's 36 buffers: the search proves 378,496 bytes (the live lower bound).
//
// OneStackPlanner puts everything on one stack: the paper's single-stack comparison.
#pragma once

#include "memory/planner.h"

namespace at::mem {

struct TwoStackOptions {
  int exact_max_buffers = 64;
  int64_t node_budget = 300000;  // branch-and-bound nodes; deterministic cut-off
};

class TwoStackPlanner : public Planner {
 public:
  explicit TwoStackPlanner(TwoStackOptions o = {}) : opt_(o) {}
  const char* name() const override { return "two-stack"; }
  bool plan(const std::vector<Buffer>& buffers, int64_t capacity, Plan* out,
            std::string* err) const override;

 private:
  TwoStackOptions opt_;
};

class OneStackPlanner : public Planner {
 public:
  const char* name() const override { return "one-stack"; }
  bool plan(const std::vector<Buffer>& buffers, int64_t capacity, Plan* out,
            std::string* err) const override;
};

}  // namespace at::mem
