// Prints DroNet's L2 plan figures for every planner and pass combination (docs/bench-memory.md).
// Usage: memory_bench [GRAPH.yaml] [--describe PLANNER[:TAG]] [--svg-dir DIR]
// (TAG: paper, reorder, reorder_inplace, chunk, prefetch, prefetch256)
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
  std::printf(
      "hidden: share of the L3->L2 weight bytes whose transfer can overlap computation "
      "(prefetched, or chunks after the first)\n");
  std::printf("%-10s %-32s %9s %7s %9s %9s %6s %7s %7s  %s\n", "planner", "passes", "peak B", "KB",
              "stack0 B", "stack1 B", "eff %", "hidden", "ms", "search");
  struct Variant {
    const char* name;
    const char* tag;
    bool reorder, inplace, prefetch;
    int64_t chunk, capacity;
  };
  const Variant variants[] = {
      {"none (paper's plan)", "paper", false, false, false, 0, 0},
      {"reorder", "reorder", true, false, false, 0, 0},
      {"reorder+inplace", "reorder_inplace", true, true, false, 0, 0},
      {"reorder+inplace+chunk64K", "chunk", true, true, false, 65536, 0},
      {"reorder+inplace+chunk64K+prefetch", "prefetch", true, true, true, 65536, 0},
      {"  same, prefetch room 256 KB", "prefetch256", true, true, true, 65536, 262144},
  };
  for (const Variant& v : variants)
    for (const std::string& pl : planner_names()) {
      PlanOptions opt;
      opt.planner = pl;
      opt.reorder = v.reorder;
      opt.inplace_eltwise = v.inplace;
      opt.prefetch_weights = v.prefetch;
      opt.weight_chunk_bytes = v.chunk;
      opt.l2_capacity = v.capacity;
      MemoryPlan mp;
      std::string err;
      const auto t0 = std::chrono::steady_clock::now();
      if (!plan_memory(g, opt, &mp, &err)) {
        std::printf("%-10s %-32s %s\n", pl.c_str(), v.name, err.c_str());
        continue;
      }
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      int64_t all = 0, hidden = 0;
      for (size_t i = 0; i < mp.l3.size(); ++i) {
        const int64_t bytes = mp.l3[i].weights_bytes + mp.l3[i].bias_bytes;
        all += bytes;
        const WeightStream& ws = mp.stream[i];
        if (ws.prefetched)
          hidden += bytes;
        else if (ws.chunks > 1)
          hidden += mp.l3[i].weights_bytes - ws.chunk_bytes;
      }
      std::printf("%-10s %-32s %9lld %7.1f %9lld %9lld %6.1f %6.1f%% %7.2f  %s\n", pl.c_str(),
                  v.name, (long long)mp.plan.peak, mp.plan.peak / 1024.0,
                  (long long)mp.plan.stack_peak[0], (long long)mp.plan.stack_peak[1],
                  100.0 * mp.plan.efficiency(), all ? 100.0 * double(hidden) / double(all) : 0.0,
                  ms, mp.plan.note.c_str());
      if (show == pl + ":" + v.tag || (show == pl && std::string(v.tag) == "paper"))
        std::printf("%s\n", describe(g, mp).c_str());
      if (!svg_dir.empty()) {
        std::string f = svg_dir + "/dronet_" + pl + "_" + v.tag + ".svg";
        if (FILE* out = std::fopen(f.c_str(), "w")) {
          std::fputs(plan_svg(g, mp).c_str(), out);
          std::fclose(out);
        }
      }
    }
  // The paper's 665 KB single-stack figure is close to one stack of feature maps alone
  // (weights kept elsewhere) with the adds written in place: print that variant too.
  {
    PlanOptions opt;
    opt.planner = "one-stack";
    opt.inplace_eltwise = true;
    MemoryPlan mp;
    std::string err;
    if (plan_memory(g, opt, &mp, &err)) {
      std::vector<Buffer> maps;
      for (const Buffer& b : mp.buffers)
        if (b.kind != BufferKind::kWeights) maps.push_back(b);
      Plan p;
      make_planner("one-stack")->plan(maps, 0, &p, &err);
      std::printf("one-stack, feature maps only (no weights), adds in place: %lld B (%.1f KB)\n",
                  (long long)p.peak, p.peak / 1024.0);
    }
  }
  return 0;
}
