// The LIFO allocation stacks of the paper, simulated for a given buffer-to-stack assignment
// under the event order of planner.h. Shared by the stack planners and verify_plan().
#pragma once

#include <cstdint>
#include <vector>

#include "memory/planner.h"

namespace at::mem {

struct StackSim {
  std::vector<int64_t> offset;  // per buffer, from the base of its own stack
  int64_t peak[2] = {0, 0};
};

// Buffers in allocation order: by first step, then by last step decreasing, then index.
std::vector<int> alloc_order(const std::vector<Buffer>& buffers);

// stack_of[i] is 0 or 1. Runs in O(n log n).
StackSim simulate_stacks(const std::vector<Buffer>& buffers, const std::vector<int>& stack_of);
// The same with alloc_order(buffers) computed once by the caller.
StackSim simulate_stacks(const std::vector<Buffer>& buffers, const std::vector<int>& stack_of,
                         const std::vector<int>& order);

// Fills out->place, stack_peak, peak (stack 1 laid out after stack 0) from an assignment.
void stack_plan_from_assignment(const std::vector<Buffer>& buffers,
                                const std::vector<int>& stack_of, Plan* out);

// True when the buffers are well formed (size >= 0, 0 <= first <= last); else *err (when not
// null) says which is not.
bool check_buffers(const std::vector<Buffer>& buffers, std::string* err);

// "planner: needs N bytes of L2 (X KB), capacity C bytes" when capacity > 0 is exceeded.
bool check_capacity(const Plan& plan, int64_t capacity, std::string* err);

}  // namespace at::mem
