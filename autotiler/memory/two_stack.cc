#include "memory/two_stack.h"

#include <algorithm>

#include "memory/stack_sim.h"

namespace at::mem {

namespace {

int64_t peak_sum(const std::vector<Buffer>& b, const std::vector<int>& stack_of,
                 const std::vector<int>& order) {
  StackSim s = simulate_stacks(b, stack_of, order);
  return s.peak[0] + s.peak[1];
}

// Each buffer on the stack that raises the sum of peaks least (ties: the lower top, then
// stack 0).
std::vector<int> greedy(const std::vector<Buffer>& b, const std::vector<int>& order) {
  std::vector<int> stack_of(b.size(), 0);
  std::vector<int> st[2];
  std::vector<int64_t> off(b.size(), 0);
  int64_t top[2] = {0, 0}, peak[2] = {0, 0};
  for (int i : order) {
    for (int k = 0; k < 2; ++k)
      while (!st[k].empty() && b[st[k].back()].last < b[i].first) {
        top[k] = off[st[k].back()];
        st[k].pop_back();
      }
    int best = 0;
    int64_t best_sum = 0, best_top = 0;
    for (int k = 0; k < 2; ++k) {
      const int64_t nt = top[k] + b[i].size;
      const int64_t sum = std::max(peak[k], nt) + peak[1 - k];
      if (k == 0 || sum < best_sum || (sum == best_sum && nt < best_top)) {
        best = k;
        best_sum = sum;
        best_top = nt;
      }
    }
    stack_of[i] = best;
    off[i] = top[best];
    top[best] += b[i].size;
    st[best].push_back(i);
    peak[best] = std::max(peak[best], top[best]);
  }
  return stack_of;
}

// Single flips while they lower the sum, within a budget of simulated buffers.
int64_t improve(const std::vector<Buffer>& b, const std::vector<int>& order,
                std::vector<int>* stack_of, int64_t lb) {
  int64_t cur = peak_sum(b, *stack_of, order);
  int64_t work = 0;
  const int64_t kWork = 20000000;  // about a second at worst
  bool improved = true;
  while (improved && cur > lb && work < kWork) {
    improved = false;
    for (int i : order) {
      (*stack_of)[i] ^= 1;
      const int64_t s = peak_sum(b, *stack_of, order);
      work += int64_t(b.size());
      if (s < cur) {
        cur = s;
        improved = true;
      } else {
        (*stack_of)[i] ^= 1;
      }
      if (work >= kWork || cur <= lb) break;
    }
  }
  return cur;
}

class Search {
 public:
  Search(const std::vector<Buffer>& b, const std::vector<int>& order, int64_t lb, int64_t budget,
         std::vector<int> incumbent, int64_t best)
      : b_(b),
        order_(order),
        lb_(lb),
        budget_(budget),
        assign_(b.size(), 0),
        off_(b.size(), 0),
        best_assign_(std::move(incumbent)),
        best_(best) {
    // unplaced_[k][t]: bytes of order[k..] live at step t (the buffers still to place).
    for (const Buffer& x : b) steps_ = std::max(steps_, x.last + 1);
    unplaced_.assign(order.size() + 1, std::vector<int64_t>(size_t(steps_), 0));
    for (size_t k = order.size(); k-- > 0;) {
      unplaced_[k] = unplaced_[k + 1];
      const Buffer& x = b[size_t(order[k])];
      for (int t = x.first; t <= x.last; ++t) unplaced_[k][size_t(t)] += x.size;
    }
  }

  void run() {
    if (best_ > lb_) dfs(0);
  }
  bool complete() const { return !aborted_; }
  int64_t nodes() const { return nodes_; }
  int64_t best() const { return best_; }
  const std::vector<int>& best_assign() const { return best_assign_; }

 private:
  void dfs(size_t k) {
    if (aborted_) return;
    if (++nodes_ > budget_) {
      aborted_ = true;
      return;
    }
    if (k == order_.size()) {
      const int64_t sum = peak_[0] + peak_[1];
      if (sum < best_) {
        best_ = sum;
        best_assign_ = assign_;
      }
      return;
    }
    const int i = order_[k];
    const int s = b_[i].first;
    // The bound changes little within a step: evaluate it where a new step starts.
    if ((k == 0 || b_[order_[k - 1]].first != s) && std::max(bound(k, s), lb_) >= best_) return;
    const size_t mark[2] = {popped_[0].size(), popped_[1].size()};
    const int64_t saved_top[2] = {top_[0], top_[1]};
    for (int q = 0; q < 2; ++q)
      while (!st_[q].empty() && b_[st_[q].back()].last < s) {
        top_[q] = off_[st_[q].back()];
        popped_[q].push_back(st_[q].back());
        st_[q].pop_back();
      }
    // Try the stack that costs less first; skip the mirror image when both are alike.
    const int64_t sum0 = std::max(peak_[0], top_[0] + b_[i].size) + peak_[1];
    const int64_t sum1 = std::max(peak_[1], top_[1] + b_[i].size) + peak_[0];
    const bool mirror = st_[0].empty() && st_[1].empty() && peak_[0] == peak_[1];
    const int first = sum1 < sum0 ? 1 : 0;
    for (int t = 0; t < (mirror ? 1 : 2); ++t) {
      const int q = t == 0 ? first : 1 - first;
      const int64_t sum = q ? sum1 : sum0;
      if (std::max(sum, lb_) >= best_) continue;
      const int64_t saved_peak = peak_[q];
      assign_[i] = q;
      off_[i] = top_[q];
      top_[q] += b_[i].size;
      peak_[q] = std::max(peak_[q], top_[q]);
      st_[q].push_back(i);
      dfs(k + 1);
      st_[q].pop_back();
      top_[q] = off_[i];
      peak_[q] = saved_peak;
      if (aborted_ || best_ <= lb_) break;
    }
    for (int q = 0; q < 2; ++q)
      while (popped_[q].size() > mark[q]) {
        st_[q].push_back(popped_[q].back());
        popped_[q].pop_back();
      }
    top_[0] = saved_top[0];
    top_[1] = saved_top[1];
  }

  // A bound on the final sum of peaks: at each step t >= s, a buffer already on a stack and
  // live at t stays where it is, and every buffer still to place that is live at t goes
  // above the highest such buffer of its stack (it is allocated while that one lives).
  int64_t bound(size_t k, int s) {
    int64_t worst = peak_[0] + peak_[1];
    for (int t = s; t < steps_; ++t) {
      int64_t h = unplaced_[k][size_t(t)];
      for (int q = 0; q < 2; ++q)
        for (size_t x = st_[q].size(); x-- > 0;) {
          const int j = st_[q][x];
          if (b_[j].first <= t && t <= b_[j].last) {
            h += off_[j] + b_[j].size;
            break;
          }
        }
      worst = std::max(worst, h);
    }
    return worst;
  }

  const std::vector<Buffer>& b_;
  const std::vector<int>& order_;
  int steps_ = 0;
  std::vector<std::vector<int64_t>> unplaced_;
  const int64_t lb_, budget_;
  std::vector<int> assign_;
  std::vector<int64_t> off_;
  std::vector<int> st_[2], popped_[2];
  int64_t top_[2] = {0, 0}, peak_[2] = {0, 0};
  std::vector<int> best_assign_;
  int64_t best_;
  int64_t nodes_ = 0;
  bool aborted_ = false;
};

}  // namespace

bool TwoStackPlanner::plan(const std::vector<Buffer>& buffers, int64_t capacity, Plan* out,
                           std::string* err) const {
  if (!check_buffers(buffers, err)) return false;
  const std::vector<int> order = alloc_order(buffers);
  const int64_t lb = live_lower_bound(buffers);
  std::vector<int> stack_of = greedy(buffers, order);
  int64_t best = improve(buffers, order, &stack_of, lb);
  Plan p;
  p.planner = name();
  if (best <= lb) {
    p.optimal = true;
    p.note = "greedy + flips reach the live lower bound";
  } else if (int(buffers.size()) <= opt_.exact_max_buffers) {
    Search search(buffers, order, lb, opt_.node_budget, stack_of, best);
    search.run();
    stack_of = search.best_assign();
    p.optimal = search.complete();
    p.note = std::string(search.complete() ? "branch and bound, complete"
                                           : "branch and bound, node budget reached") +
             " after " + std::to_string(search.nodes()) + " nodes";
  } else {
    p.note = "greedy + flips (" + std::to_string(buffers.size()) + " buffers > exact limit " +
             std::to_string(opt_.exact_max_buffers) + ")";
  }
  stack_plan_from_assignment(buffers, stack_of, &p);
  if (p.peak <= p.lower_bound) p.optimal = true;
  *out = p;
  return check_capacity(*out, capacity, err);
}

bool OneStackPlanner::plan(const std::vector<Buffer>& buffers, int64_t capacity, Plan* out,
                           std::string* err) const {
  if (!check_buffers(buffers, err)) return false;
  Plan p;
  p.planner = name();
  stack_plan_from_assignment(buffers, std::vector<int>(buffers.size(), 0), &p);
  p.optimal = true;  // one assignment only
  p.note = "one LIFO stack, no choice";
  *out = p;
  return check_capacity(*out, capacity, err);
}

}  // namespace at::mem
