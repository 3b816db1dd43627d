#include "flow/run.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "flow/flow_config.h"
#include "flow/process.h"
#include "flow/toolchain.h"
#include "ref/executor.h"
#include "ref/input.h"
#include "ref/weights.h"

namespace at {

const char* to_string(Target t) {
  return t == Target::kEmu ? "emu" : "host";
}

std::vector<uint8_t> l3_image(const Graph& g, const mem::MemoryPlan& mp,
                              const std::vector<std::vector<int16_t>>& weights,
                              const std::vector<std::vector<int16_t>>& biases,
                              const std::vector<int16_t>& input) {
  std::vector<uint8_t> img(size_t(mp.l3_size), 0);
  auto put = [&](int64_t off, const std::vector<int16_t>& v) {
    if (off < 0) return;
    for (size_t i = 0; i < v.size() && size_t(off) + 2 * i + 1 < img.size(); ++i) {
      const uint16_t u = uint16_t(v[i]);
      img[size_t(off) + 2 * i] = uint8_t(u & 0xff);
      img[size_t(off) + 2 * i + 1] = uint8_t(u >> 8);
    }
  };
  for (size_t n = 0; n < g.nodes.size() && n < mp.l3.size(); ++n) {
    if (n < weights.size()) put(mp.l3[n].weights_offset, weights[n]);
    if (n < biases.size()) put(mp.l3[n].bias_offset, biases[n]);
  }
  put(mp.l3_input_offset, input);
  return img;
}

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool expect_word(std::istringstream& is, const char* w) {
  std::string s;
  return (is >> s) && s == w;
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
      std::string name, hash;
      LayerResult lr;
      if (!(is >> i >> name) || i < 0 || size_t(i) >= g.nodes.size() ||
          !expect_word(is, "cycles") || !(is >> lr.cycles) || !expect_word(is, "l3") ||
          !(is >> lr.l3_cycles) || !expect_word(is, "dma_stall") || !(is >> lr.dma_stall) ||
          !expect_word(is, "compute") || !(is >> lr.compute) || !expect_word(is, "checksum") ||
          !(is >> lr.checksum) || !expect_word(is, "hash") || !(is >> hash)) {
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
      dst.name = name;
      seen[size_t(i)] = true;
    } else if (head == "output") {
      OutputValues o;
      std::string count;
      if (!(is >> o.name >> count) || count.empty() || count.back() != ':') {
        *err = "cannot parse the program's line: " + line;
        return false;
      }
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

bool run_graph(const Graph& g, const RunOptions& opt, RunResult* out, std::string* err) {
  *out = RunResult{};
  out->target = opt.target;
  auto t0 = std::chrono::steady_clock::now();
  if (opt.tiling ? !compile_tiled(g, *opt.tiling, opt.compile, &out->compiled, err)
                 : !compile_graph(g, opt.compile, &out->compiled, err))
    return false;
  out->compile_ms = ms_since(t0);
  const Compiled& c = out->compiled;
  out->l2_peak = c.memory.plan.peak;
  out->l1_peak = c.tiling.l1_peak();

  // Parameters and input.
  ref::WeightSet ws;
  if (!ref::load_weights(g, opt.weights_dir, &ws, err)) return false;
  std::vector<int16_t> input;
  if (!opt.input_path.empty()) {
    if (!ref::load_input(g, opt.input_path, &input, err)) return false;
  } else {
    input = ref::synthetic_input(g, opt.input_seed);
  }
  std::vector<std::vector<int16_t>> wv, bv;
  for (const ref::NodeParams& p : ws.nodes) {
    wv.push_back(p.weights);
    bv.push_back(p.bias);
  }
  const std::vector<uint8_t> image = l3_image(g, c.memory, wv, bv, input);

  // Work folder.
  WorkDir work;
  if (!work.open(opt.work_dir, "autotiler-run", opt.keep_work_dir, err)) return false;
  const std::string& dir = work.path();
  if (!opt.work_dir.empty() && !write_files(dir, {}, err)) return false;
  if (!write_files(dir + "/src", c.files, err)) return false;
  const std::string l3_path = dir + "/l3.bin";
  if (!write_file(l3_path, std::string(image.begin(), image.end()))) {
    *err = "cannot write " + l3_path;
    return false;
  }

  // Build.
  t0 = std::chrono::steady_clock::now();
  std::string program;
  if (!build_program(opt.target, dir + "/src", c.files, dir, &program, err)) return false;
  out->build_ms = ms_since(t0);

  // Run.
  t0 = std::chrono::steady_clock::now();
  if (opt.target == Target::kHost) {
    ProcessResult pr;
    if (!run_process({program}, {"RT_L3_IMAGE=" + l3_path}, dir, &pr, err)) return false;
    out->console = pr.out;
    if (pr.status != 0) {
      *err =
          "the host program failed (exit " + std::to_string(pr.status) + "):\n" + pr.out + pr.err;
      return false;
    }
  } else {
    std::string why;
    if (!target_available(Target::kEmu, &why)) {
      *err = why;
      return false;
    }
    char mhz[32], mbps[32];
    std::snprintf(mhz, sizeof mhz, "%g", opt.emu_mhz);
    std::snprintf(mbps, sizeof mbps, "%g", opt.emu_hyper_mbps);
    const std::vector<std::string> argv = {emulator_path(),
                                           "--fc-mhz",
                                           mhz,
                                           "--cl-mhz",
                                           mhz,
                                           "--hyper-mbps",
                                           mbps,
                                           "--max-cycles",
                                           std::to_string(opt.emu_max_cycles),
                                           "--l3",
                                           l3_path,
                                           "-q",
                                           program};
    ProcessResult pr;
    if (!run_process(argv, {}, dir, &pr, err)) return false;
    out->console = pr.out;
    if (pr.status != 0) {
      *err = "the program failed on gap8-emu (exit " + std::to_string(pr.status) + "):\n" + pr.out +
             pr.err;
      return false;
    }
  }
  out->run_ms = ms_since(t0);
  if (!parse_console(g, out->console, out, err)) return false;

  for (size_t i = 0; i < g.nodes.size(); ++i) {
    LayerResult& l = out->layers[i];
    const NodeTiling& nt = c.tiling.nodes[i];
    l.kind = to_string(nt.nk.kind);
    l.tiling = nt.best.label();
    l.macs = nt.nk.macs;
    l.predicted = nt.best.cost.total();
    out->total_cycles += l.cycles;
    out->l3_cycles += l.l3_cycles;
    out->dma_stall_cycles += l.dma_stall;
  }
  out->compute_cycles = out->total_cycles - out->l3_cycles - out->dma_stall_cycles;

  if (opt.check_reference) {
    ref::RefResult rr;
    if (!ref::run_reference(g, ws, input, &rr, err)) return false;
    out->reference_checked = true;
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      LayerResult& l = out->layers[i];
      l.ref_checksum = rr.checksums[i];
      l.ref_hash = output_hash(rr.outputs[i]);
      l.match = l.checksum == l.ref_checksum && l.hash == l.ref_hash;
      if (!l.match) ++out->mismatches;
    }
    for (OutputValues& o : out->outputs) {
      const int p = g.producer(o.name);
      if (p >= 0) o.ref = rr.outputs[size_t(p)];
      if (o.ref != o.values) ++out->mismatches;
    }
    out->bit_exact = out->mismatches == 0;
  }
  return true;
}

std::string layer_table(const RunResult& r) {
  std::string s;
  char line[320];
  std::snprintf(line, sizeof line, "%-3s %-10s %-8s %12s %8s %10s %10s %10s %11s %s\n", "id",
                "layer", "kernel", "cycles", "MAC/cyc", "L3->L2", "L2<->L1", "predicted",
                "checksum", r.reference_checked ? "reference" : "");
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
                "total: %llu cycles, %.2f MAC/cycle\n"
                "  uDMA L3/L2:                 %12llu (%5.1f%%)\n"
                "  DMA L2/L1 not overlapped:   %12llu (%5.1f%%)\n"
                "  computation:                %12llu (%5.1f%%)\n",
                static_cast<unsigned long long>(r.total_cycles), tot > 0 ? double(macs) / tot : 0.0,
                static_cast<unsigned long long>(r.l3_cycles), pct(r.l3_cycles),
                static_cast<unsigned long long>(r.dma_stall_cycles), pct(r.dma_stall_cycles),
                static_cast<unsigned long long>(r.compute_cycles), pct(r.compute_cycles));
  s += line;
  return s;
}

}  // namespace at
