#include "quant/agreement.h"

#include <algorithm>
#include <cmath>

#include "quant/calibration.h"

namespace at::quant {

void Agreement::add(float f, float q, float threshold) {
  ++inputs;
  same += (f >= threshold) == (q >= threshold);
  const double d = std::fabs(double(q) - double(f));
  sum_abs += d;
  max_abs = std::max(max_abs, d);
}

bool compare_output(const Graph& g, const FloatRunner& run_float, const Quantized& q,
                    const std::vector<std::string>& files, const std::string& output,
                    float threshold, Agreement* a, std::string* err) {
  const int p = g.producer(output);
  if (p < 0 || !g.tensor(output)) {
    *err = g.file + ": error: no node produces the output '" + output + "'\n";
    return false;
  }
  for (const std::string& f : files) {
    CalibInput in;
    if (!load_calibration_input(g, f, &in, err)) return false;
    std::vector<std::vector<float>> fl, qv;
    if (!run_float(in.real, &fl, err) || !run_quantized(q, in, &qv, err)) return false;
    a->add(fl[size_t(p)].at(0), qv[size_t(p)].at(0), threshold);
  }
  return true;
}

}  // namespace at::quant
