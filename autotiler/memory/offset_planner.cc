#include "memory/offset_planner.h"

#include <algorithm>
#include <functional>
#include <utility>

#include "memory/stack_sim.h"
#include "memory/two_stack.h"

namespace at::mem {

namespace {

bool live_together(const Buffer& a, const Buffer& b) {
  return a.first <= b.last && b.first <= a.last;
}

struct Packing {
  std::vector<int64_t> offset;
  int64_t peak = 0;
};

// Places the buffers in the given order, each in a gap between the already placed buffers
// it is live with: the smallest gap that fits (best fit) or the lowest (first fit).
Packing pack(const std::vector<Buffer>& b, const std::vector<int>& order, bool best_fit) {
  Packing p;
  p.offset.assign(b.size(), 0);
  std::vector<int> placed;
  std::vector<std::pair<int64_t, int64_t>> busy;
  for (int i : order) {
    busy.clear();
    for (int j : placed)
      if (b[j].size > 0 && live_together(b[i], b[j]))
        busy.emplace_back(p.offset[j], p.offset[j] + b[j].size);
    std::sort(busy.begin(), busy.end());
    int64_t cur = 0, at = -1, at_gap = 0;
    for (const auto& [lo, hi] : busy) {
      if (lo - cur >= b[i].size) {
        const int64_t gap = lo - cur;
        if (at < 0 || (best_fit && gap < at_gap)) {
          at = cur;
          at_gap = gap;
        }
        if (!best_fit) break;
      }
      cur = std::max(cur, hi);
    }
    if (at < 0) at = cur;
    p.offset[i] = at;
    p.peak = std::max(p.peak, at + b[i].size);
    placed.push_back(i);
  }
  return p;
}

std::vector<int> sorted_order(const std::vector<Buffer>& b,
                              const std::function<bool(const Buffer&, const Buffer&)>& less) {
  std::vector<int> v(b.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = int(i);
  std::stable_sort(v.begin(), v.end(), [&](int x, int y) { return less(b[x], b[y]); });
  return v;
}

int len(const Buffer& x) {
  return x.last - x.first + 1;
}

class Exact {
 public:
  Exact(const std::vector<Buffer>& b, int64_t lb, int64_t budget, Packing incumbent)
      : b_(b), lb_(lb), budget_(budget), best_(std::move(incumbent)) {
    n_ = int(b.size());
    for (const Buffer& x : b) steps_ = std::max(steps_, x.last + 1);
    placed_.assign(n_, false);
    off_.assign(n_, 0);
  }
  void run() {
    if (best_.peak > lb_) dfs(0, 0, -1, 0);
  }
  bool complete() const { return !aborted_; }
  int64_t nodes() const { return nodes_; }
  const Packing& best() const { return best_; }

 private:
  // Peak bound if the next buffers all go at offsets >= base.
  int64_t bound(int64_t base) const {
    int64_t worst = 0;
    for (int t = 0; t < steps_; ++t) {
      int64_t need = 0;
      for (int j = 0; j < n_; ++j) {
        if (b_[j].first > t || b_[j].last < t) continue;
        if (!placed_[j])
          need += b_[j].size;
        else
          need += std::max<int64_t>(0, off_[j] + b_[j].size - std::max(off_[j], base));
      }
      if (need > 0) worst = std::max(worst, base + need);
    }
    return worst;
  }

  void dfs(int count, int64_t last_off, int last_idx, int64_t peak) {
    if (aborted_) return;
    if (++nodes_ > budget_) {
      aborted_ = true;
      return;
    }
    if (count == n_) {
      if (peak < best_.peak) {
        best_.peak = peak;
        best_.offset = off_;
      }
      return;
    }
    // Candidates (offset, buffer) in increasing order, so the search stays canonical.
    std::vector<std::pair<int64_t, int>> cand;
    for (int i = 0; i < n_; ++i) {
      if (placed_[i]) continue;
      std::vector<int64_t> offs = {0};
      for (int j = 0; j < n_; ++j)
        if (placed_[j] && live_together(b_[i], b_[j])) offs.push_back(off_[j] + b_[j].size);
      for (int64_t o : offs) {
        if (o < last_off || (o == last_off && i < last_idx)) continue;
        bool ok = true;
        for (int j = 0; j < n_ && ok; ++j)
          if (placed_[j] && b_[j].size > 0 && b_[i].size > 0 && live_together(b_[i], b_[j]))
            ok = o + b_[i].size <= off_[j] || off_[j] + b_[j].size <= o;
        if (ok) cand.emplace_back(o, i);
      }
    }
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    for (const auto& [o, i] : cand) {
      const int64_t np = std::max(peak, o + b_[i].size);
      if (std::max(np, lb_) >= best_.peak) continue;
      placed_[i] = true;
      off_[i] = o;
      if (std::max(np, bound(o)) < best_.peak) dfs(count + 1, o, i, np);
      placed_[i] = false;
      if (aborted_ || best_.peak <= lb_) return;
    }
  }

  const std::vector<Buffer>& b_;
  const int64_t lb_, budget_;
  Packing best_;
  int n_ = 0, steps_ = 0;
  std::vector<bool> placed_;
  std::vector<int64_t> off_;
  int64_t nodes_ = 0;
  bool aborted_ = false;
};

}  // namespace

bool OffsetPlanner::plan(const std::vector<Buffer>& buffers, int64_t capacity, Plan* out,
                         std::string* err) const {
  if (!check_buffers(buffers, err)) return false;
  const std::vector<Buffer>& b = buffers;
  const int64_t lb = live_lower_bound(b);
  const std::vector<std::vector<int>> orders = {
      sorted_order(b,
                   [](const Buffer& x, const Buffer& y) {
                     return x.size != y.size ? x.size > y.size : len(x) > len(y);
                   }),
      sorted_order(b,
                   [](const Buffer& x, const Buffer& y) {
                     return len(x) != len(y) ? len(x) > len(y) : x.size > y.size;
                   }),
      sorted_order(
          b, [](const Buffer& x, const Buffer& y) { return x.size * len(x) > y.size * len(y); }),
      sorted_order(b,
                   [](const Buffer& x, const Buffer& y) {
                     return x.first != y.first ? x.first < y.first : x.size > y.size;
                   }),
  };
  Packing best;
  std::vector<int> best_order;
  bool best_mode = true;
  for (const std::vector<int>& o : orders)
    for (bool bf : {true, false}) {
      Packing p = pack(b, o, bf);
      if (best_order.empty() || p.peak < best.peak) {
        best = p;
        best_order = o;
        best_mode = bf;
      }
    }
  // Pairwise swaps of the best order while they lower the peak.
  // Any stack plan is an offset plan: start from the two-stack one when it is better, and
  // from its compaction (first fit in its offset order), so offset <= two-stack always.
  if (best.peak > lb) {
    Plan stacks;
    if (TwoStackPlanner().plan(b, 0, &stacks, nullptr)) {
      std::vector<int> o(b.size());
      for (size_t i = 0; i < o.size(); ++i) o[i] = int(i);
      std::stable_sort(o.begin(), o.end(), [&](int x, int y) {
        return stacks.place[x].offset < stacks.place[y].offset;
      });
      Packing compact = pack(b, o, false);
      if (compact.peak < best.peak) {
        best = compact;
        best_order = o;
        best_mode = false;
      }
      if (stacks.peak < best.peak) {
        best.peak = stacks.peak;
        for (size_t i = 0; i < b.size(); ++i) best.offset[i] = stacks.place[i].offset;
      }
    }
  }
  // Each re-packing costs about n^2: cap the total work as well as the count.
  const int64_t n2 = std::max<int64_t>(1, int64_t(b.size()) * int64_t(b.size()));
  const int64_t max_evals = std::min<int64_t>(opt_.improve_evals, 30000000 / n2);
  int64_t evals = 0;
  bool improved = best.peak > lb;
  while (improved && evals < max_evals) {
    improved = false;
    for (size_t x = 0; x < best_order.size() && !improved && evals < max_evals; ++x)
      for (size_t y = x + 1; y < best_order.size() && evals < max_evals; ++y) {
        std::swap(best_order[x], best_order[y]);
        Packing p = pack(b, best_order, best_mode);
        ++evals;
        if (p.peak < best.peak) {
          best = p;
          improved = best.peak > lb;
          break;
        }
        std::swap(best_order[x], best_order[y]);
      }
  }
  Plan plan;
  plan.planner = name();
  plan.lower_bound = lb;
  if (best.peak <= lb) {
    plan.optimal = true;
    plan.note = "heuristic packing reaches the live lower bound";
  } else if (int(b.size()) <= opt_.exact_max_buffers) {
    Exact ex(b, lb, opt_.node_budget, best);
    ex.run();
    best = ex.best();
    plan.optimal = ex.complete();
    plan.note = std::string(ex.complete() ? "exact search, complete"
                                          : "exact search, node budget reached") +
                " after " + std::to_string(ex.nodes()) + " nodes";
  } else {
    plan.note = "best fit over 4 orders + " + std::to_string(evals) + " swaps tried";
  }
  plan.place.assign(b.size(), Placement{});
  for (size_t i = 0; i < b.size(); ++i) plan.place[i].offset = best.offset[i];
  plan.peak = best.peak;
  plan.stack_peak[0] = best.peak;
  if (plan.peak <= lb) plan.optimal = true;
  *out = plan;
  return check_capacity(*out, capacity, err);
}

}  // namespace at::mem
