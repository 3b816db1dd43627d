// Prints DroNet's L2 plan figures for every planner and pass combination (docs/bench-memory.md).
// Usage: memory_bench [GRAPH.yaml] [--describe PLANNER] [--svg-dir DIR]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "dronet_ir.h"
#include "memory/memory_plan.h"
#include "memory/plan_svg.h"
#ifdef AT_HAVE_FRONT
#include "front/parse.h"
#endif

using namespace at;
using namespace at::mem;

int main(int argc, char** argv) {
  Graph g = mem::testing::dronet_graph();
  std::string source = "hand-built IR (tests/memory/dronet_ir.h)";
  std::string show, svg_dir;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--describe") && i + 1 < argc) {
      show = argv[++i];
      continue;
    }
    if (!std::strcmp(argv[i], "--svg-dir") && i + 1 < argc) {
      svg_dir = argv[++i];
      continue;
    }
#ifdef AT_HAVE_FRONT
    std::string err;
    if (!parse_graph_file(argv[i], &g, &err)) {
      std::fprintf(stderr, "%s", err.c_str());
      return 1;
    }
    source = argv[i];
#else
    std::fprintf(stderr, "memory_bench: built without the front end; ignoring %s\n", argv[i]);
#endif
  }
  std::printf("DroNet L2 plan, graph: %s, align 8 B; 1 KB = 1024 B\n", source.c_str());
  std::printf("%-10s %-28s %9s %9s %9s %9s %7s %8s %s\n", "planner", "passes", "peak B", "KB",
              "stack0 B", "stack1 B", "eff %", "ms", "search");
  struct Variant {
    const char* name;
    const char* tag;
    bool reorder, prefetch;
    int64_t chunk;
  };
  const Variant variants[] = {
      {"none (paper's plan)", "paper", false, false, 0},
      {"reorder", "reorder", true, false, 0},
      {"reorder+chunk64K", "reorder_chunk", true, false, 65536},
      {"reorder+chunk64K+prefetch", "reorder_chunk_prefetch", true, true, 65536},
  };
  for (const Variant& v : variants)
    for (const std::string& pl : planner_names()) {
      PlanOptions opt;
      opt.planner = pl;
      opt.reorder = v.reorder;
      opt.prefetch_weights = v.prefetch;
      opt.weight_chunk_bytes = v.chunk;
      MemoryPlan mp;
      std::string err;
      const auto t0 = std::chrono::steady_clock::now();
      if (!plan_memory(g, opt, &mp, &err)) {
        std::fprintf(stderr, "%s: %s\n", pl.c_str(), err.c_str());
        return 1;
      }
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%-10s %-28s %9lld %9.1f %9lld %9lld %7.1f %8.2f %s\n", pl.c_str(), v.name,
                  (long long)mp.plan.peak, mp.plan.peak / 1024.0, (long long)mp.plan.stack_peak[0],
                  (long long)mp.plan.stack_peak[1], 100.0 * mp.plan.efficiency(), ms,
                  mp.plan.note.c_str());
      if (show == pl && !v.reorder && !v.chunk) std::printf("%s\n", describe(g, mp).c_str());
      if (!svg_dir.empty()) {
        std::string f = svg_dir + "/dronet_" + pl + "_" + v.tag + ".svg";
        if (FILE* out = std::fopen(f.c_str(), "w")) {
          std::fputs(plan_svg(g, mp).c_str(), out);
          std::fclose(out);
        }
      }
    }
  return 0;
}
