#include "quant/qformat.h"

#include <cmath>

namespace at::quant {

int frac_for_range(double r) {
  for (int f = 15; f > 0; --f)
    if (std::llround(std::ldexp(r, f)) <= 32767) return f;
  return 0;
}

}  // namespace at::quant
