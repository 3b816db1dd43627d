#include "memory/stack_sim.h"

#include <algorithm>
#include <string>

namespace at::mem {

std::vector<int> alloc_order(const std::vector<Buffer>& buffers) {
  std::vector<int> order(buffers.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  // Buffers allocated at the same step: the one freed last goes first (lowest), so each
  // stack frees from its top; this order is pointwise best for any stack assignment.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (buffers[a].first != buffers[b].first) return buffers[a].first < buffers[b].first;
    return buffers[a].last > buffers[b].last;
  });
  return order;
}

StackSim simulate_stacks(const std::vector<Buffer>& buffers, const std::vector<int>& stack_of) {
  return simulate_stacks(buffers, stack_of, alloc_order(buffers));
}

StackSim simulate_stacks(const std::vector<Buffer>& buffers, const std::vector<int>& stack_of,
                         const std::vector<int>& order) {
  StackSim r;
  r.offset.assign(buffers.size(), 0);
  std::vector<int> st[2];
  int64_t top[2] = {0, 0};
  for (int b : order) {
    const int s = buffers[b].first;
    // Frees of earlier steps: pop while the top is dead (lazily, at the next allocation;
    // the resulting tops are the same as popping at the end of each step).
    for (int k = 0; k < 2; ++k) {
      while (!st[k].empty() && buffers[st[k].back()].last < s) {
        top[k] = r.offset[st[k].back()];
        st[k].pop_back();
      }
    }
    const int k = stack_of[b] ? 1 : 0;
    r.offset[b] = top[k];
    top[k] += buffers[b].size;
    st[k].push_back(b);
    r.peak[k] = std::max(r.peak[k], top[k]);
  }
  return r;
}

void stack_plan_from_assignment(const std::vector<Buffer>& buffers,
                                const std::vector<int>& stack_of, Plan* out) {
  StackSim sim = simulate_stacks(buffers, stack_of);
  out->place.assign(buffers.size(), Placement{});
  for (size_t i = 0; i < buffers.size(); ++i) {
    const int k = stack_of[i] ? 1 : 0;
    out->place[i].stack = k;
    out->place[i].offset = sim.offset[i] + (k ? sim.peak[0] : 0);
  }
  out->stack_peak[0] = sim.peak[0];
  out->stack_peak[1] = sim.peak[1];
  out->peak = sim.peak[0] + sim.peak[1];
  out->lower_bound = live_lower_bound(buffers);
}

bool check_buffers(const std::vector<Buffer>& buffers, std::string* err) {
  for (const Buffer& b : buffers) {
    std::string why;
    if (b.size < 0)
      why = "buffer '" + b.name + "' has a negative size";
    else if (b.first < 0 || b.last < b.first)
      why = "buffer '" + b.name + "' has an empty or negative lifetime [" +
            std::to_string(b.first) + ", " + std::to_string(b.last) + "]";
    if (why.empty()) continue;
    if (err) *err = why;
    return false;
  }
  return true;
}

bool check_capacity(const Plan& plan, int64_t capacity, std::string* err) {
  if (capacity <= 0 || plan.peak <= capacity) return true;
  if (err)
    *err = plan.planner + " plan needs " + std::to_string(plan.peak) + " bytes of L2 (" +
           std::to_string((plan.peak + 1023) / 1024) + " KB), more than the capacity of " +
           std::to_string(capacity) + " bytes";
  return false;
}

}  // namespace at::mem
