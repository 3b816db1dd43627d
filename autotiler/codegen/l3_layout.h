// The L3 image's layout as text: where every node's weights and bias and the input are
// (the memory plan's mp.l3; memory/l3_image.h builds the bytes), as the #defines of <net>.c
// and as plan.txt's section.
#pragma once

#include <string>

#include "codegen/c_writer.h"
#include "codegen/net_ctx.h"

namespace at {

// "#define N<i>_L3_W <offset>u" (and _L3_B) for every node with weights.
void emit_l3_defines(CWriter& w, const NetCtx& c);
// "== L3 image (<bytes> bytes)" with one line per node with weights, and the input.
std::string l3_layout_report(const Graph& g, const mem::MemoryPlan& mp);

}  // namespace at
