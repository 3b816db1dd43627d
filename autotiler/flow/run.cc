#include "flow/run.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "ref/executor.h"
#include "ref/input.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"
#include "tiling/fuse8.h"

namespace at {

namespace {

bool expect_word(std::istringstream& is, const char* w) {
  std::string s;
  return (is >> s) && s == w;
}

// One space, then exactly name, then a space.
bool expect_name(std::istringstream& is, const std::string& name) {
  if (is.get() != ' ') return false;
  for (char c : name)
    if (is.get() != static_cast<unsigned char>(c)) return false;
  return is.peek() == ' ';
}

}  // namespace

bool parse_console(const Graph& g, const std::string& console, RunResult* r, std::string* err) {
  r->layers.resize(g.nodes.size());
  std::vector<bool> seen(g.nodes.size(), false);
  r->outputs.clear();
  bool done = false;
  std::istringstream lines(console);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream is(line);
    std::string head;
    if (!(is >> head)) continue;
    if (head == "layer") {
      int i = -1;
      std::string hash;
      LayerResult lr;
      // Names may hold spaces: the program prints the graph's own name, so it is matched
      // whole rather than read as a word.
      if (!(is >> i) || i < 0 || size_t(i) >= g.nodes.size() ||
          !expect_name(is, g.nodes[size_t(i)].name) || !expect_word(is, "cycles") ||
          !(is >> lr.cycles) || !expect_word(is, "l3") || !(is >> lr.l3_cycles) ||
          !expect_word(is, "dma_stall") || !(is >> lr.dma_stall) || !expect_word(is, "compute") ||
          !(is >> lr.compute) || !expect_word(is, "checksum") || !(is >> lr.checksum) ||
          !expect_word(is, "hash") || !(is >> hash)) {
        *err = "cannot parse the program's line: " + line;
        return false;
      }
      lr.hash = uint32_t(std::strtoul(hash.c_str(), nullptr, 16));
      LayerResult& dst = r->layers[size_t(i)];
      dst.cycles = lr.cycles;
      dst.l3_cycles = lr.l3_cycles;
      dst.dma_stall = lr.dma_stall;
      dst.compute = lr.compute;
      dst.checksum = lr.checksum;
      dst.hash = lr.hash;
      dst.name = g.nodes[size_t(i)].name;
      seen[size_t(i)] = true;
    } else if (head == "output") {
      OutputValues o;
      std::string count;
      const size_t k = r->outputs.size();
      if (k >= g.outputs.size() || !expect_name(is, g.outputs[k]) || !(is >> count) ||
          count.empty() || count.back() != ':') {
        *err = "cannot parse the program's line: " + line;
        return false;
      }
      o.name = g.outputs[k];
      const long n = std::strtol(count.c_str(), nullptr, 10);
      int v;
      while (is >> v) o.values.push_back(int16_t(v));
      if (long(o.values.size()) != n) {
        *err = "output " + o.name + ": expected " + std::to_string(n) + " values, got " +
               std::to_string(o.values.size());
        return false;
      }
      r->outputs.push_back(std::move(o));
    } else if (head == "done") {
      done = true;
    }
  }
  for (size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) {
      *err = "the program printed no result for layer " + std::to_string(i) + " (" +
             g.nodes[i].name + ")";
      return false;
    }
  if (!done) {
    *err = "the program did not finish (no 'done' line)";
    return false;
  }
  return true;
}

namespace {

// The parameters and the input of a run.
struct Inputs {
  ref::WeightSet weights;
  std::vector<int16_t> input;
};

bool load_inputs(const Graph& g, const RunOptions& opt, Inputs* in, std::string* err) {
  if (opt.weights)
    in->weights = *opt.weights;
  else if (!ref::load_weights(g, opt.weights_dir, &in->weights, err))
    return false;
  if (opt.input) {
    in->input = *opt.input;
    return true;
  }
  if (opt.input_path.empty()) {
    in->input = ref::synthetic_input(g, opt.input_seed);
    return true;
  }
  return ref::load_input(g, opt.input_path, &in->input, err);
}

// The given tiling, or the search's.
bool tile(const Graph& g, const RunOptions& opt, TilingPlan* tp, std::string* err) {
  if (!opt.tiling) return tile_graph(g, opt.compile.tiling, tp, err);
  *tp = *opt.tiling;
  return true;
}

EmuOptions emu_options(const RunOptions& opt) {
  EmuOptions e;
  e.mhz = opt.emu_mhz;
  e.hyper_mbps = opt.emu_hyper_mbps;
  e.max_cycles = opt.emu_max_cycles;
  e.in_process = opt.emu_in_process;
  return e;
}

// The program's console into r, with each layer's kernel, tiling and prediction, and the
// totals.
bool read_results(const Graph& g, const std::string& console, RunResult* r, std::string* err) {
  r->console = console;
  if (!parse_console(g, console, r, err)) return false;
  const Compiled& c = r->compiled;
  r->l2_peak = c.memory.plan.peak;
  r->l1_peak = c.tiling.l1_peak();
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    LayerResult& l = r->layers[i];
    const NodeTiling& nt = c.tiling.nodes[i];
    l.kind = to_string(nt.nk.kind);
    l.tiling = nt.best.label();
    l.macs = nt.nk.macs;
    l.predicted = nt.best.cost.total();
    r->total_cycles += l.cycles;
    r->l3_cycles += l.l3_cycles;
    r->dma_stall_cycles += l.dma_stall;
  }
  r->compute_cycles = r->total_cycles - r->l3_cycles - r->dma_stall_cycles;
  return true;
}

// An int8 graph's integer reference (ref/int8_executor.h), its values as the program
// prints and counts them: the 16-bit word of each 8-bit value.
bool reference_int8(const Graph& g, const Inputs& in, ref::RefResult* rr, std::string* err) {
  ref::Int8Result r8;
  if (!ref::run_int8(g, in.weights, std::vector<int32_t>(in.input.begin(), in.input.end()), &r8,
                     err))
    return false;
  rr->outputs.clear();
  rr->checksums.clear();
  for (const std::vector<int32_t>& o : r8.outputs) {
    std::vector<int16_t> v(o.begin(), o.end());
    uint32_t sum = 0;
    for (int16_t x : v) sum += uint16_t(x);
    rr->checksums.push_back(sum);
    rr->outputs.push_back(std::move(v));
  }
  return true;
}

// Every layer and output against the reference executor.
bool check(const Graph& g, const Inputs& in, RunResult* r, std::string* err) {
  ref::RefResult rr;
  if (r->compiled.tiling.int8()) {
    if (!reference_int8(g, in, &rr, err)) return false;
  } else if (!ref::run_reference(g, in.weights, in.input, &rr, err)) {
    return false;
  }
  r->reference_checked = true;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    LayerResult& l = r->layers[i];
    l.ref_checksum = rr.checksums[i];
    l.ref_hash = output_hash(rr.outputs[i]);
    l.match = l.checksum == l.ref_checksum && l.hash == l.ref_hash;
    if (!l.match) ++r->mismatches;
  }
  for (OutputValues& o : r->outputs) {
    const int p = g.producer(o.name);
    if (p >= 0) o.ref = rr.outputs[size_t(p)];
    if (o.ref != o.values) ++r->mismatches;
  }
  r->bit_exact = r->mismatches == 0;
  return true;
}

}  // namespace

bool run_graph(const Graph& given, const RunOptions& opt, RunResult* out, std::string* err) {
  *out = RunResult{};
  out->target = opt.target;
  Inputs in;
  if (!load_inputs(given, opt, &in, err)) return false;
  // int8: epilogue ops merged into their producers (tiling/fuse8.h), unless the tilings
  // are given for the graph as it is; the layers are the fused graph's.
  std::vector<int> origin;
  const Graph g = opt.tiling ? given : fuse_int8_epilogues(given, &origin);
  if (g.nodes.size() != given.nodes.size()) {
    ref::WeightSet w;
    for (int i : origin) w.nodes.push_back(in.weights.nodes[size_t(i)]);
    in.weights = std::move(w);
  }
  const auto t0 = std::chrono::steady_clock::now();
  TilingPlan tp;
  if (!tile(g, opt, &tp, err) || !compile_tiled(g, tp, opt.compile, &out->compiled, err))
    return false;  // tile, plan, emit
  out->compile_ms = ms_since(t0);
  Program program;  // main.c: the network's, which prints every layer
  if (!make_program(g, opt.target, out->compiled, ProgramMain{}, in.weights, in.input, &program,
                    err))
    return false;
  WorkDir work;
  Built built;
  if (!work.open(opt.work_dir, "autotiler-run", opt.keep_work_dir, err) ||
      !build(program, work.path(), &built, err))
    return false;
  out->build_ms = built.build_ms;
  Ran ran;
  if (!run(built, emu_options(opt), "the program", {}, &ran, err)) return false;
  out->run_ms = ran.run_ms;
  if (!read_results(g, ran.process.out, out, err)) return false;
  return !opt.check_reference || check(g, in, out, err);
}

std::string layer_table(const RunResult& r) {
  // gap8-emu counts FC cycles; the host program's rt_cycles() is nanoseconds of wall clock,
  // so its columns say so (and vary from run to run). "predicted" is GAP8 cycles either way.
  const bool emu = r.target == Target::kEmu;
  const char* unit = emu ? "cycles" : "ns";
  std::string s;
  char line[320];
  if (!emu)
    s += "host: times in nanoseconds of the host's clock (not GAP8 cycles, not deterministic); "
         "predicted in GAP8 cycles\n";
  std::snprintf(line, sizeof line, "%-3s %-10s %-8s %12s %8s %10s %10s %10s %11s %s\n", "id",
                "layer", "kernel", unit, emu ? "MAC/cyc" : "MAC/ns", "L3->L2", "L2<->L1",
                "predicted", "checksum", r.reference_checked ? "reference" : "");
  s += line;
  for (size_t i = 0; i < r.layers.size(); ++i) {
    const LayerResult& l = r.layers[i];
    std::snprintf(line, sizeof line, "%-3zu %-10s %-8s %12llu %8.2f %10llu %10llu %10.0f %11u %s\n",
                  i, l.name.c_str(), l.kind.c_str(), static_cast<unsigned long long>(l.cycles),
                  l.mac_per_cycle(), static_cast<unsigned long long>(l.l3_cycles),
                  static_cast<unsigned long long>(l.dma_stall), l.predicted, l.checksum,
                  !r.reference_checked ? ""
                  : l.match
                      ? "ok"
                      : ("MISMATCH (reference " + std::to_string(l.ref_checksum) + ")").c_str());
    s += line;
  }
  int64_t macs = 0;
  for (const LayerResult& l : r.layers) macs += l.macs;
  const double tot = double(r.total_cycles);
  auto pct = [&](uint64_t v) { return tot > 0 ? 100.0 * double(v) / tot : 0.0; };
  std::snprintf(line, sizeof line,
                "total: %llu %s, %.2f MAC/%s\n"
                "  uDMA L3/L2:                 %12llu (%5.1f%%)\n"
                "  DMA L2/L1 not overlapped:   %12llu (%5.1f%%)\n"
                "  computation:                %12llu (%5.1f%%)\n",
                static_cast<unsigned long long>(r.total_cycles), unit,
                tot > 0 ? double(macs) / tot : 0.0, emu ? "cycle" : "ns",
                static_cast<unsigned long long>(r.l3_cycles), pct(r.l3_cycles),
                static_cast<unsigned long long>(r.dma_stall_cycles), pct(r.dma_stall_cycles),
                static_cast<unsigned long long>(r.compute_cycles), pct(r.compute_cycles));
  s += line;
  return s;
}

}  // namespace at
