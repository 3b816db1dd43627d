// plan.txt: the tiling per node with its L1 buffers and cost, the L2 plan and the L3 image.
#pragma once

#include <string>

#include "codegen/net_ctx.h"

namespace at {

std::string plan_report(const Graph& g, const TilingPlan& tp, const mem::MemoryPlan& mp,
                        const EmitOptions& opt);

}  // namespace at
