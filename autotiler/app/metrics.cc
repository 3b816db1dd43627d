#include "app/metrics.h"

#include <cmath>

namespace at::app {

double sigmoid(double x) {
  // The two branches keep exp() from overflowing for large |x|.
  if (x >= 0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

double collision_probability(int16_t raw_logit, int frac) {
  return sigmoid(std::ldexp(double(raw_logit), -frac));
}

bool predicts_collision(int16_t raw_logit, int frac) {
  return collision_probability(raw_logit, frac) > 0.5;
}

void Confusion::add(bool predicted, bool actual) {
  if (predicted)
    ++(actual ? tp : fp);
  else
    ++(actual ? fn : tn);
}

double Confusion::accuracy() const {
  return total() ? double(tp + tn) / double(total()) : 0.0;
}
double Confusion::precision() const {
  return tp + fp ? double(tp) / double(tp + fp) : 0.0;
}
double Confusion::recall() const {
  return tp + fn ? double(tp) / double(tp + fn) : 0.0;
}
double Confusion::f1() const {
  return tp ? 2.0 * double(tp) / double(2 * tp + fp + fn) : 0.0;
}

}  // namespace at::app
