// Time to tile, plan and emit: DroNet and synthetic chains of 25 to 200 node kernels (conv
// 3x3, ReLU, residual add in a repeating pattern). Prints milliseconds per compile (best of
// a few runs) so that growth with the node count can be read off: CPU time of the compiling
// thread (what the passes cost) and wall time (what a loaded machine adds).
//   build/tests/autotiler/bench_autotiler_compile [AT_SOURCE_DIR/graphs/dronet.yaml]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include "flow/compile.h"
#include "front/parse.h"

namespace {

std::string chain(int nodes) {
  std::string y = "name: chain" + std::to_string(nodes) +
                  "\nmode: per_input_channel\ninput: {name: x, shape: [16, 32, 32], frac: 10}\n"
                  "nodes:\n";
  std::string last = "x", block_in = "x";
  int seed = 0;
  for (int i = 0; i < nodes; ++i) {
    const std::string n = "n" + std::to_string(i);
    y += "  - name: " + n + "\n";
    if (i % 3 == 2) {  // residual add of the block's input and its last conv
      y += "    inputs: [" + last + ", " + block_in + "]\n    output: " + n + "\n    body: [add]\n";
      block_in = n;
    } else {
      y += "    inputs: [" + last + "]\n    output: {name: " + n +
           ", frac: 10}\n    prologue: [set_bias]\n    body: [conv: {k: 3, stride: 1, pad: 1, "
           "out: 16}]\n    epilogue: [relu]\n";
      y += "    weights: {synthetic: {seed: " + std::to_string(++seed) +
           ", range: [-64, 63]}, frac: 10}\n";
      y += "    bias: {synthetic: {seed: " + std::to_string(++seed) +
           ", range: [-64, 63]}, frac: 10}\n";
    }
    last = n;
  }
  y += "outputs: [" + last + "]\n";
  return y;
}

double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// Best of reps: CPU ms (returned) and wall ms (*wall).
double best_ms(const at::Graph& g, int reps, double* wall) {
  double best = 1e30;
  *wall = 1e30;
  for (int r = 0; r < reps; ++r) {
    at::CompileOptions o;
    o.source_name = "bench";
    at::Compiled c;
    std::string err;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_ms();
    if (!at::compile_graph(g, o, &c, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return -1;
    }
    const double c1 = cpu_ms();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, c1 - c0);
    *wall = std::min(*wall, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dronet = argc > 1 ? argv[1] : AT_SOURCE_DIR "/graphs/dronet.yaml";
  at::Graph g;
  std::string err;
  if (!at::parse_graph_file(dronet, &g, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  std::printf("graph        nodes  tile+plan+emit CPU ms  CPU ms/node  wall ms\n");
  double wall = 0;
  double ms = best_ms(g, 5, &wall);
  if (ms < 0) return 1;
  std::printf("%-12s %5zu %22.2f %12.3f %8.2f\n", "dronet", g.nodes.size(), ms,
              ms / double(g.nodes.size()), wall);
  for (int n : {25, 50, 100, 200}) {
    at::Graph c;
    if (!at::parse_graph_text(chain(n), "chain.yaml", &c, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    ms = best_ms(c, 3, &wall);
    if (ms < 0) return 1;
    std::printf("%-12s %5d %22.2f %12.3f %8.2f\n", ("chain" + std::to_string(n)).c_str(), n, ms,
                ms / n, wall);
  }
  return 0;
}
