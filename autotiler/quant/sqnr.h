// Signal-to-quantisation-noise ratio of a quantised tensor against its float value, summed
// over a calibration set: 10 log10(sum x^2 / sum (q - x)^2) dB.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace at::quant {

class Sqnr {
 public:
  void add(const float* ref, const float* quantised, size_t n);
  double signal() const { return signal_; }
  double noise() const { return noise_; }
  int64_t count() const { return count_; }
  // +infinity when the noise is 0 (and the signal is not), 0 dB with no signal.
  double db() const;

 private:
  double signal_ = 0, noise_ = 0;
  int64_t count_ = 0;
};

// "42.1", "inf": one decimal.
std::string format_db(double db);

}  // namespace at::quant
