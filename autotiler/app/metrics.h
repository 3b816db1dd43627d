// Collision classification metrics. The network's collision output is a logit in fixed
// point; the probability is sigmoid(logit / 2^frac) (computed off chip, as in the release)
// and a frame is predicted "collision" when that probability is > 0.5.
#pragma once

#include <cstdint>

namespace at::app {

double sigmoid(double x);
// sigmoid(raw / 2^frac).
double collision_probability(int16_t raw_logit, int frac);
// probability > 0.5, i.e. raw_logit > 0 (a logit of exactly 0 is "no collision").
bool predicts_collision(int16_t raw_logit, int frac);

// Confusion counts with collision as the positive class.
struct Confusion {
  int64_t tp = 0, fp = 0, tn = 0, fn = 0;
  void add(bool predicted, bool actual);
  int64_t total() const { return tp + fp + tn + fn; }
  // (tp + tn) / total; 0 when empty.
  double accuracy() const;
  // tp / (tp + fp); 0 when nothing was predicted positive.
  double precision() const;
  // tp / (tp + fn); 0 when there is no positive frame.
  double recall() const;
  // 2 tp / (2 tp + fp + fn) = the harmonic mean of precision and recall; 0 when tp = 0.
  double f1() const;
};

}  // namespace at::app
