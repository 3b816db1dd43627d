#include "codegen/plan_report.h"

#include "codegen/c_writer.h"
#include "codegen/l3_layout.h"
#include "memory/memory_plan.h"

namespace at {

std::string plan_report(const Graph& g, const TilingPlan& tp, const mem::MemoryPlan& mp,
                        const EmitOptions& opt) {
  std::string s = banner(opt, "\n\n");
  s += "== tiling\n" + describe(g, tp, false);
  s += "\n== L2 plan\n" + mem::describe(g, mp);
  s += l3_layout_report(g, mp);
  return s;
}

}  // namespace at
