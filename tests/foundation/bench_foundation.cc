// Host-side cost of the front end and the reference executor on DroNet (synthetic weights,
// so it runs without the release data): how long one frame of `autotiler ref` or of
// `autotiler eval --target ref` takes. Google Benchmark; results in docs/bench-foundation.md.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "front/parse.h"
#include "ref/executor.h"
#include "ref/float_ref.h"
#include "ref/input.h"
#include "ref/weights.h"

namespace {

const std::string kGraph = std::string(AT_GRAPHS_DIR) + "/dronet_synthetic.yaml";

at::Graph load(at::Mode mode) {
  at::Graph g;
  std::string err;
  if (!at::parse_graph_file(kGraph, &g, &err)) {
    std::fputs(err.c_str(), stderr);
    std::exit(1);
  }
  return at::with_mode(g, mode);
}

void BM_ParseAndVerifyDronet(benchmark::State& st) {
  for (auto _ : st) {
    at::Graph g;
    std::string err;
    benchmark::DoNotOptimize(at::parse_graph_file(kGraph, &g, &err));
  }
}
BENCHMARK(BM_ParseAndVerifyDronet)->Unit(benchmark::kMillisecond);

void BM_ReferenceFrame(benchmark::State& st) {
  const at::Graph g = load(st.range(0) ? at::Mode::kInt32 : at::Mode::kPerInputChannel);
  at::ref::WeightSet w;
  std::string err;
  if (!at::ref::load_weights(g, "", &w, &err)) {
    st.SkipWithError(err.c_str());
    return;
  }
  const std::vector<int16_t> in = at::ref::synthetic_input(g, 1);
  for (auto _ : st) {
    at::ref::RefResult r;
    benchmark::DoNotOptimize(at::ref::run_reference(g, w, in, &r, &err));
  }
  st.SetLabel(st.range(0) ? "int32" : "per_input_channel");
}
BENCHMARK(BM_ReferenceFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FloatReferenceFrame(benchmark::State& st) {
  const at::Graph g = load(at::Mode::kPerInputChannel);
  at::ref::WeightSet w;
  std::string err;
  if (!at::ref::load_weights(g, "", &w, &err)) {
    st.SkipWithError(err.c_str());
    return;
  }
  const std::vector<int16_t> in = at::ref::synthetic_input(g, 1);
  for (auto _ : st) {
    std::vector<std::vector<float>> out;
    benchmark::DoNotOptimize(at::ref::run_float(g, w, in, &out, &err));
  }
}
BENCHMARK(BM_FloatReferenceFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
