#include "quant/range.h"

#include <algorithm>
#include <cmath>

namespace at::quant {

const char* to_string(Estimator e) {
  switch (e) {
    case Estimator::kMinMax:
      return "minmax";
    case Estimator::kPercentile:
      return "percentile";
    case Estimator::kMse:
      return "mse";
  }
  return "?";
}

std::optional<Estimator> estimator_from_string(const std::string& s) {
  for (Estimator e : {Estimator::kMinMax, Estimator::kPercentile, Estimator::kMse})
    if (s == to_string(e)) return e;
  return std::nullopt;
}

void RangeObserver::grow_to(double v) {
  if (!started_) {
    // The smallest power-of-two width whose kBins bins hold v.
    int e = 0;
    std::frexp(v / kBins, &e);
    exp_ = e;
    started_ = true;
  }
  while (v >= std::ldexp(double(kBins), exp_)) {
    for (int i = 0; i < kBins / 2; ++i)
      bins_[size_t(i)] = bins_[size_t(2 * i)] + bins_[size_t(2 * i + 1)];
    std::fill(bins_.begin() + kBins / 2, bins_.end(), 0);
    ++exp_;
  }
}

void RangeObserver::add(const float* v, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const float x = v[i];
    if (!std::isfinite(x)) continue;
    if (count_ == 0) min_ = max_ = x;
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
    ++count_;
    const double a = std::fabs(double(x));
    if (a == 0) {
      ++zeros_;
      continue;
    }
    max_abs_ = std::max(max_abs_, a);
    grow_to(a);
    const int b = std::min(kBins - 1, int(std::ldexp(a, -exp_)));
    ++bins_[size_t(b)];
  }
}

double RangeObserver::percentile_range(double p) const {
  if (max_abs_ == 0) return 0;
  const double target = double(count_) * std::clamp(p, 0.0, 100.0) / 100.0;
  double cum = double(zeros_);
  if (cum >= target) return std::min(max_abs_, std::ldexp(1.0, exp_));
  for (int i = 0; i < kBins; ++i) {
    cum += double(bins_[size_t(i)]);
    if (cum >= target) return std::min(max_abs_, std::ldexp(double(i + 1), exp_));
  }
  return max_abs_;
}

double RangeObserver::expected_error(double r, int levels) const {
  const double step = r / levels;
  double err = 0;
  for (int i = 0; i < kBins; ++i) {
    const int64_t c = bins_[size_t(i)];
    if (!c) continue;
    const double x = std::ldexp(i + 0.5, exp_);
    if (x > r)
      err += double(c) * (x - r) * (x - r);
    else
      err += double(c) * std::min(x * x, step * step / 12);  // values below step/2 become 0
  }
  return err;
}

double RangeObserver::mse_range(int levels) const {
  if (max_abs_ == 0) return 0;
  double best_r = max_abs_, best = expected_error(max_abs_, levels);
  for (int i = 0; i < kBins; ++i) {
    const double r = std::ldexp(double(i + 1), exp_);
    if (r >= max_abs_) break;
    const double e = expected_error(r, levels);
    if (e < best) {
      best = e;
      best_r = r;
    }
  }
  return best_r;
}

double RangeObserver::range(Estimator e, int levels, double percentile) const {
  switch (e) {
    case Estimator::kMinMax:
      return max_abs_;
    case Estimator::kPercentile:
      return percentile_range(percentile);
    case Estimator::kMse:
      return mse_range(levels);
  }
  return max_abs_;
}

}  // namespace at::quant
