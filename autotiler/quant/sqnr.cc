#include "quant/sqnr.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace at::quant {

void Sqnr::add(const float* ref, const float* q, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const double x = ref[i], d = double(q[i]) - x;
    signal_ += x * x;
    noise_ += d * d;
  }
  count_ += int64_t(n);
}

double Sqnr::db() const {
  if (signal_ == 0) return 0;
  if (noise_ == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(signal_ / noise_);
}

std::string format_db(double db) {
  if (std::isinf(db)) return db > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", db);
  return buf;
}

}  // namespace at::quant
