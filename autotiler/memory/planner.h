// L2 planners: an ordered list of buffer lifetimes in, offsets and a peak out (the shape of
// Glow's allocator). Strategies live behind one interface so one graph can be planned
// several ways and compared (--planner).
//
// Event order, shared by every planner and by the generated code: for each step s in
// increasing order, the buffers with first == s are allocated (the one freed last first:
// by last decreasing, then by index), then the node of step s runs, then the buffers with
// last == s are freed (all at once). Generated code should use the planned offsets; a
// run-time stack allocator must push in this order to reproduce them. A stack
// planner places a buffer at its stack's top at allocation time; a stack pops only while its
// top buffer is freed, so a freed buffer below the top keeps its space until everything
// above it is freed (the paper's linear allocation stacks).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace at::mem {

enum class BufferKind { kInput, kFeatureMap, kWeights };
const char* to_string(BufferKind k);  // "input", "feature_map", "weights"

// One L2 buffer: live from the start of step first to the end of step last (inclusive);
// steps are node-kernel indices in execution order.
struct Buffer {
  std::string name;
  BufferKind kind = BufferKind::kFeatureMap;
  int64_t size = 0;  // bytes, already rounded up to the alignment
  int first = 0;
  int last = 0;
};

struct Placement {
  int64_t offset = 0;  // bytes from the start of the planned L2 area
  int stack = 0;       // two-stack planner: 0 or 1; others 0
};

struct Plan {
  std::string planner;
  std::vector<Placement> place;  // one per buffer, same order
  int64_t peak = 0;              // bytes of L2 the plan needs in all
  int64_t stack_peak[2] = {0, 0};
  int64_t lower_bound = 0;  // most bytes live at any one step
  double efficiency() const { return peak ? double(lower_bound) / double(peak) : 1.0; }
  // Whether the search proved the peak minimal for this planner's rules (stack planners: the sum of
  // the stack peaks under LIFO; offset: any non-overlapping layout), and a one-line account of how
  // the plan was found (deterministic text).
  bool optimal = false;
  std::string note;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual const char* name() const = 0;
  // Fails (with a message naming the peak and the capacity) when the plan needs more than
  // capacity bytes. capacity <= 0 means no limit.
  virtual bool plan(const std::vector<Buffer>& buffers, int64_t capacity, Plan* out,
                    std::string* err) const = 0;
};

// "two-stack" (the paper's), "one-stack", "offset"; nullptr for an unknown name.
std::unique_ptr<Planner> make_planner(const std::string& name);
std::vector<std::string> planner_names();
// Whether the named planner places buffers on LIFO stacks ("two-stack", "one-stack").
bool planner_uses_stacks(const std::string& name);

// Most bytes live at any one step (the lower bound of every planner).
int64_t live_lower_bound(const std::vector<Buffer>& buffers);

// Checks a plan against its buffers: one placement per buffer; no two buffers whose
// lifetimes intersect overlap in address; every buffer inside [0, peak); stack planners:
// each buffer sits at its stack's top at allocation time (LIFO simulation), stack 1 starts
// at stack_peak[0], and peak == stack_peak[0] + stack_peak[1]. Returns false with a reason.
bool verify_plan(const std::vector<Buffer>& buffers, const Plan& plan, std::string* err);

}  // namespace at::mem
