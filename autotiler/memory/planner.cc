// The table of planners, and what every planner shares: the lower bound and the checker.
#include "memory/planner.h"

#include <algorithm>
#include <map>

#include "memory/offset_planner.h"
#include "memory/stack_sim.h"
#include "memory/two_stack.h"

namespace at::mem {

namespace {

std::unique_ptr<Planner> make_two() {
  return std::make_unique<TwoStackPlanner>();
}
std::unique_ptr<Planner> make_one() {
  return std::make_unique<OneStackPlanner>();
}
std::unique_ptr<Planner> make_off() {
  return std::make_unique<OffsetPlanner>();
}

// The one list of planners: name, factory, whether it places buffers on LIFO stacks.
struct PlannerEntry {
  const char* name;
  std::unique_ptr<Planner> (*make)();
  bool stacks;
};
constexpr PlannerEntry kPlanners[] = {
    {"two-stack", make_two, true},
    {"one-stack", make_one, true},
    {"offset", make_off, false},
};

const PlannerEntry* find_entry(const std::string& name) {
  for (const PlannerEntry& e : kPlanners)
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace

const char* to_string(BufferKind k) {
  switch (k) {
    case BufferKind::kInput:
      return "input";
    case BufferKind::kFeatureMap:
      return "feature_map";
    case BufferKind::kWeights:
      return "weights";
  }
  return "?";
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  const PlannerEntry* e = find_entry(name);
  return e ? e->make() : nullptr;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> v;
  for (const PlannerEntry& e : kPlanners) v.push_back(e.name);
  return v;
}

bool planner_uses_stacks(const std::string& name) {
  const PlannerEntry* e = find_entry(name);
  return e && e->stacks;
}

int64_t live_lower_bound(const std::vector<Buffer>& buffers) {
  std::map<int, int64_t> delta;  // step -> change of live bytes at its start
  for (const Buffer& b : buffers) {
    delta[b.first] += b.size;
    delta[b.last + 1] -= b.size;
  }
  int64_t live = 0, best = 0;
  for (const auto& [step, d] : delta) {
    live += d;
    best = std::max(best, live);
  }
  return best;
}

bool verify_plan(const std::vector<Buffer>& buffers, const Plan& plan, std::string* err) {
  auto fail = [&](const std::string& m) {
    if (err) *err = m;
    return false;
  };
  if (!check_buffers(buffers, err)) return false;
  if (plan.place.size() != buffers.size())
    return fail("plan has " + std::to_string(plan.place.size()) + " placements for " +
                std::to_string(buffers.size()) + " buffers");
  for (size_t i = 0; i < buffers.size(); ++i) {
    const Placement& p = plan.place[i];
    if (p.offset < 0 || p.offset + buffers[i].size > plan.peak)
      return fail("buffer '" + buffers[i].name + "' at [" + std::to_string(p.offset) + ", " +
                  std::to_string(p.offset + buffers[i].size) + ") lies outside the peak " +
                  std::to_string(plan.peak));
  }
  // Sweep in offset order so the overlap check stays near-linear for large plans.
  std::vector<int> by_off(buffers.size());
  for (size_t i = 0; i < by_off.size(); ++i) by_off[i] = int(i);
  std::stable_sort(by_off.begin(), by_off.end(),
                   [&](int a, int b) { return plan.place[a].offset < plan.place[b].offset; });
  for (size_t x = 0; x < by_off.size(); ++x) {
    const int a = by_off[x];
    if (buffers[a].size == 0) continue;
    const int64_t a_end = plan.place[a].offset + buffers[a].size;
    for (size_t y = x + 1; y < by_off.size() && plan.place[by_off[y]].offset < a_end; ++y) {
      const int b = by_off[y];
      if (buffers[b].size == 0) continue;
      if (buffers[a].first <= buffers[b].last && buffers[b].first <= buffers[a].last)
        return fail("buffers '" + buffers[a].name + "' and '" + buffers[b].name +
                    "' are live at once and overlap in L2");
    }
  }
  const PlannerEntry* e = find_entry(plan.planner);
  if (e && e->stacks) {
    std::vector<int> stack_of(buffers.size());
    for (size_t i = 0; i < buffers.size(); ++i) {
      if (plan.place[i].stack != 0 && plan.place[i].stack != 1)
        return fail("buffer '" + buffers[i].name + "' on a stack other than 0 or 1");
      stack_of[i] = plan.place[i].stack;
    }
    StackSim sim = simulate_stacks(buffers, stack_of);
    if (sim.peak[0] != plan.stack_peak[0] || sim.peak[1] != plan.stack_peak[1] ||
        plan.peak != plan.stack_peak[0] + plan.stack_peak[1])
      return fail("stack peaks do not match the LIFO simulation");
    for (size_t i = 0; i < buffers.size(); ++i) {
      const int64_t want = sim.offset[i] + (stack_of[i] ? sim.peak[0] : 0);
      if (plan.place[i].offset != want)
        return fail("buffer '" + buffers[i].name + "' is not at its stack's top (offset " +
                    std::to_string(plan.place[i].offset) + ", LIFO gives " + std::to_string(want) +
                    ")");
    }
  }
  return true;
}

}  // namespace at::mem
