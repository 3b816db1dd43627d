// PULP-DroNet v2 quantised from calibration/*.jpg: for each scheme and estimator, the share of
// frames whose collision decision equals float's and the mean |probability difference|, on
// test_2, the 9 frames and the calibration set (docs/quantization.md, "Measured").
// Usage: bench_quant_dronet_v2 [SHARED_DIR] [--table]  (--table: also the per-tensor tables)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "dronet_v2.h"

using namespace at;
using namespace at::quant;

int main(int argc, char** argv) {
  std::string shared = AT_SHARED_DIR;
  bool tables = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--table") == 0)
      tables = true;
    else
      shared = argv[i];
  }
  testing::DronetV2 v;
  std::string err;
  if (!testing::load_dronet_v2(shared, &v, &err)) {
    std::cerr << err << "\n";
    return 1;
  }
  std::printf("%-8s %-10s %-12s %6s %8s %10s %10s\n", "scheme", "estimator", "set", "frames",
              "same %", "mean |d|", "max |d|");
  const char* only = std::getenv("AT_QUANT_ONLY");  // "int8" or "fixed16": one scheme
  for (Scheme s : {Scheme::kInt8, Scheme::kFixed16})
    for (Estimator e : {Estimator::kMinMax, Estimator::kPercentile, Estimator::kMse}) {
      if (only && std::string(only) != to_string(s)) continue;
      QuantizeOptions o;
      o.scheme = s;
      o.estimator = e;
      Quantized q;
      if (!quantize(v.g, testing::float_params(v.fp), v.run, v.calib, o, &q, &err)) {
        std::cerr << err;
        return 1;
      }
      if (tables) std::cout << "\n" << format_table(q.rows, s) << "\n";
      Agreement all;
      for (const auto& [name, files] : v.sets) {
        Agreement a;
        if (!compare_output(v.g, v.run, q, files, "89", 0.5f, &a, &err)) {
          std::cerr << err;
          return 1;
        }
        std::printf("%-8s %-10s %-12s %6d %8.1f %10.4f %10.4f\n", to_string(s), to_string(e),
                    name.c_str(), a.inputs, 100 * a.same_rate(), a.mean_abs(), a.max_abs);
        all.inputs += a.inputs;
        all.same += a.same;
        all.sum_abs += a.sum_abs;
        all.max_abs = std::max(all.max_abs, a.max_abs);
      }
      std::printf("%-8s %-10s %-12s %6d %8.1f %10.4f %10.4f\n", to_string(s), to_string(e), "all",
                  all.inputs, 100 * all.same_rate(), all.mean_abs(), all.max_abs);
    }
  return 0;
}
