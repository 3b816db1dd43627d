// A picture of an L2 plan, like the paper's allocation figure: one column per step, L2
// addresses upwards, one rectangle per live buffer (feature maps, weights, the input in
// different colours), the space a stack still holds for freed buffers shaded grey, the
// boundary between the two stacks dashed, and each step's occupancy written under it.
// Deterministic text (fixed number formatting, no timestamps); `autotiler plan --svg FILE`.
#pragma once

#include <string>

#include "ir/graph.h"
#include "memory/memory_plan.h"

namespace at::mem {

std::string plan_svg(const Graph& g, const MemoryPlan& p);

}  // namespace at::mem
