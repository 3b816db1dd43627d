// Collision metrics on hand-made cases.
#include "app/metrics.h"

#include <gtest/gtest.h>

namespace at::app {
namespace {

TEST(Metrics, Probability) {
  EXPECT_DOUBLE_EQ(collision_probability(0, 11), 0.5);
  EXPECT_FALSE(predicts_collision(0, 11));  // exactly 0.5 is not > 0.5
  EXPECT_TRUE(predicts_collision(1, 11));
  EXPECT_FALSE(predicts_collision(-1, 11));
  EXPECT_NEAR(collision_probability(2048, 11), 0.7310585786300049, 1e-15);  // sigmoid(1)
  EXPECT_NEAR(collision_probability(-2048, 11), 0.2689414213699951, 1e-15);
  // The extremes neither overflow nor reach the wrong side.
  EXPECT_GE(collision_probability(-32768, 0), 0.0);   // exp(-32768) underflows to 0
  EXPECT_GT(collision_probability(-32768, 11), 0.0);  // sigmoid(-16)
  EXPECT_LT(collision_probability(32767, 0), 1.0 + 1e-12);
  EXPECT_EQ(collision_probability(32767, 0), 1.0);
  EXPECT_NEAR(sigmoid(-800), 0.0, 1e-300);
}

TEST(Metrics, Confusion) {
  // predicted/actual: 2 tp, 1 fp, 3 tn, 1 fn.
  Confusion c;
  const bool cases[][2] = {{1, 1}, {1, 1}, {1, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 1}};
  for (const auto& k : cases) c.add(k[0], k[1]);
  EXPECT_EQ(c.tp, 2);
  EXPECT_EQ(c.fp, 1);
  EXPECT_EQ(c.tn, 3);
  EXPECT_EQ(c.fn, 1);
  EXPECT_EQ(c.total(), 7);
  EXPECT_DOUBLE_EQ(c.accuracy(), 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(c.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.recall(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.f1(), 2.0 / 3.0);
}

TEST(Metrics, F1IsTheHarmonicMean) {
  Confusion c;  // 4 tp, 1 fp, 22 tn, 7 fn: precision 0.8, recall 4/11
  for (int i = 0; i < 4; ++i) c.add(true, true);
  c.add(true, false);
  for (int i = 0; i < 22; ++i) c.add(false, false);
  for (int i = 0; i < 7; ++i) c.add(false, true);
  const double p = 0.8, r = 4.0 / 11.0;
  EXPECT_DOUBLE_EQ(c.precision(), p);
  EXPECT_DOUBLE_EQ(c.recall(), r);
  EXPECT_NEAR(c.f1(), 2 * p * r / (p + r), 1e-15);
  EXPECT_DOUBLE_EQ(c.accuracy(), 26.0 / 34.0);
}

TEST(Metrics, DegenerateCases) {
  Confusion empty;
  EXPECT_EQ(empty.accuracy(), 0.0);
  EXPECT_EQ(empty.f1(), 0.0);
  Confusion negatives;  // all correct negatives: accuracy 1, no positive: F1 0
  for (int i = 0; i < 5; ++i) negatives.add(false, false);
  EXPECT_EQ(negatives.accuracy(), 1.0);
  EXPECT_EQ(negatives.precision(), 0.0);
  EXPECT_EQ(negatives.recall(), 0.0);
  EXPECT_EQ(negatives.f1(), 0.0);
  Confusion perfect;
  perfect.add(true, true);
  perfect.add(false, false);
  EXPECT_EQ(perfect.f1(), 1.0);
  EXPECT_EQ(perfect.accuracy(), 1.0);
}

}  // namespace
}  // namespace at::app
