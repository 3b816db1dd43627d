// Range estimators for calibration: what magnitude R of a tensor's values the quantised
// tensor should cover. Values beyond R saturate; a smaller R gives a finer step R / levels.
//
//   minmax      R = the largest |x| seen (nothing saturates on the calibration set);
//   percentile  R = the p-th percentile of |x| (default 99.99%): rare outliers saturate;
//   mse         R minimising the expected squared error (saturation + rounding) of the
//               histogram of |x| for the given number of levels (127 for int8, 255 uint8).
//
// One pass over the calibration set: a histogram of |x| with kBins bins whose width is a
// power of two; when a value falls beyond the last bin, the width doubles and pairs of bins
// merge, so the counts stay exact at the coarser width.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace at::quant {

enum class Estimator { kMinMax, kPercentile, kMse };
const char* to_string(Estimator e);  // "minmax", "percentile", "mse"
std::optional<Estimator> estimator_from_string(const std::string& s);

class RangeObserver {
 public:
  static constexpr int kBins = 2048;

  void add(const float* v, size_t n);
  void add(const std::vector<float>& v) { add(v.data(), v.size()); }

  int64_t count() const { return count_; }
  float min() const { return min_; }  // of the values themselves (0 when none)
  float max() const { return max_; }
  double max_abs() const { return max_abs_; }

  // The estimated R; 0 when every value was 0 (or none was seen).
  double range(Estimator e, int levels, double percentile = 99.99) const;
  double percentile_range(double p) const;
  double mse_range(int levels) const;
  // The expected squared error of covering the histogram with R at `levels` steps.
  double expected_error(double r, int levels) const;

 private:
  void grow_to(double v);

  int64_t count_ = 0;
  float min_ = 0, max_ = 0;
  double max_abs_ = 0;
  int exp_ = 0;  // bin width 2^exp_ (meaningful once a non-zero value is seen)
  bool started_ = false;
  int64_t zeros_ = 0;  // exact zeros, kept apart: they quantise without error
  std::vector<int64_t> bins_ = std::vector<int64_t>(kBins, 0);
};

}  // namespace at::quant
