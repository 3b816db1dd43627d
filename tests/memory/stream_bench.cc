// DroNet on gap8-emu (or the host) with each memory configuration: L2 in all, frame cycles,
// L3->L2 cycles not hidden behind computation (from the generated code's per-layer L3 wait
// cycles), and the share hidden against the paper's plan (every transfer waited for).
// Usage: memory_stream_bench SHARED_DIR [--target emu|host] [--only NAME] [--keep DIR]
// (docs/bench-memory.md). Every run is checked bit for bit against the reference executor.
#include <cstdio>
#include <cstring>
#include <string>

#include "flow/run.h"
#include "front/parse.h"

using namespace at;

namespace {

struct Variant {
  const char* name;
  const char* planner;
  bool reorder, inplace, prefetch;
  int64_t chunk_bytes, capacity;
  const char* flags;  // the CLI flags giving the same plan
};

const Variant kVariants[] = {
    {"paper", "two-stack", false, false, false, 0, 0, "--planner two-stack"},
    {"offset", "offset", false, false, false, 0, 0, "--planner offset"},
    {"two-stack+prefetch", "two-stack", false, false, true, 0, 0, "--prefetch"},
    {"two-stack+stream", "two-stack", false, false, true, 16384, 0, "--stream"},
    {"offset+stream 256K", "offset", true, true, true, 16384, 262144,
     "--planner offset --reorder --inplace --stream --l2-capacity 262144"},
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: memory_stream_bench SHARED_DIR [--target emu|host] [--only N]\n");
    return 2;
  }
  setvbuf(stdout, nullptr, _IOLBF, 0);  // one line per finished run
  const std::string shared = argv[1];
  Target target = Target::kEmu;
  std::string only, keep;  // keep: build folder of the last variant run (sources, program)
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--target"))
      target = !std::strcmp(argv[i + 1], "host") ? Target::kHost : Target::kEmu;
    if (!std::strcmp(argv[i], "--only")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--keep")) keep = argv[i + 1];
  }
  Graph g;
  std::string err;
  if (!parse_graph_file(AT_SOURCE_DIR "/graphs/dronet.yaml", &g, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  std::printf("DroNet, frame_22.pgm, %s, 8 cores, FC and cluster at 50 MHz, HyperBus 333 MB/s\n",
              to_string(target));
  std::printf("%-20s %9s %7s %11s %10s %10s %8s %6s  %s\n", "variant", "L2 B", "L2 KB", "frame cyc",
              "L3 wait", "L3 total", "hidden", "exact", "flags");
  uint64_t base_l3 = 0;
  for (const Variant& v : kVariants) {
    if (!only.empty() && only != v.name && std::string(v.name) != "paper") continue;
    RunOptions o;
    o.target = target;
    o.weights_dir = shared + "/pulp-dronet-v1/weights";
    o.input_path = shared + "/pulp-dronet-v1/frame_22.pgm";
    o.compile.source_name = "graphs/dronet.yaml";
    mem::PlanOptions& po = o.compile.memory;
    po.planner = v.planner;
    if (v.capacity > 0) po.l2_capacity = v.capacity;
    po.reorder = v.reorder;
    po.inplace_eltwise = v.inplace;
    po.prefetch_weights = v.prefetch;
    po.weight_chunk_bytes = v.chunk_bytes;
    if (!keep.empty()) {
      o.work_dir = keep;
      o.keep_work_dir = true;
    }
    RunResult r;
    if (!run_graph(g, o, &r, &err)) {
      std::printf("%-20s error: %s\n", v.name, err.c_str());
      continue;
    }
    // The paper's plan waits for every transfer: its L3 cycles are the whole transfer time.
    if (base_l3 == 0) base_l3 = r.l3_cycles;
    const double hidden = base_l3 ? 100.0 * (1.0 - double(r.l3_cycles) / double(base_l3)) : 0.0;
    std::printf("%-20s %9lld %7.1f %11llu %10llu %10llu %7.1f%% %6s  %s\n", v.name,
                static_cast<long long>(r.compiled.memory.plan.peak),
                double(r.compiled.memory.plan.peak) / 1024.0,
                static_cast<unsigned long long>(r.total_cycles),
                static_cast<unsigned long long>(r.l3_cycles),
                static_cast<unsigned long long>(base_l3), hidden, r.bit_exact ? "yes" : "NO",
                v.flags);
  }
  return 0;
}
