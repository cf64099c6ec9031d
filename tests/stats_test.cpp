// Aggregation statistics against hand-computed values.
#include "tarmac/eval/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace tarmac {
namespace {

TEST(Stats, MeanAndStandardError) {
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 4}), 2.5);
  // Sample sd of 1..4 is sqrt(5/3); divided by sqrt(4).
  EXPECT_NEAR(standard_error({1, 2, 3, 4}), std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  EXPECT_EQ(standard_error({7}), 0.0);
  EXPECT_EQ(mean({}), 0.0);
}

TEST(Stats, InterquartileMeanDropsQuartersOfTheSortedSample) {
  EXPECT_DOUBLE_EQ(interquartile_mean({1, 2, 3, 4, 100, 5, 6, 7}),
                   4.5);                                 // mean of 3,4,5,6
  EXPECT_DOUBLE_EQ(interquartile_mean({5, 1, 9}), 5.0);  // floor(3/4) = 0 cut
  EXPECT_DOUBLE_EQ(interquartile_mean({0, 10, 20, 30, 1000}),
                   20.0);  // cut 1 each side
}

TEST(Stats, QuantileInterpolatesLinearly) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.25), 1.75);
}

TEST(Stats, BootstrapIntervalIsReproducibleAndBracketsTheStatistic) {
  const std::vector<double> x = {0.91, 0.95, 0.97, 0.99, 0.99, 1.0, 0.93};
  const Interval a = bootstrap_interval(x, interquartile_mean, 0.95, 2000, 7);
  const Interval b = bootstrap_interval(x, interquartile_mean, 0.95, 2000, 7);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, interquartile_mean(x));
  EXPECT_GE(a.high, interquartile_mean(x));
  EXPECT_GE(a.low, 0.91);
  EXPECT_LE(a.high, 1.0);
  const Interval same = bootstrap_interval({0.5, 0.5, 0.5}, mean);
  EXPECT_DOUBLE_EQ(same.low, 0.5);
  EXPECT_DOUBLE_EQ(same.high, 0.5);
}

TEST(Stats, AverageRanksShareTies) {
  EXPECT_EQ(average_ranks({3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
  EXPECT_EQ(average_ranks({5, 5, 5}), (std::vector<double>{2, 2, 2}));
  EXPECT_EQ(average_ranks({}), std::vector<double>{});
}

TEST(Stats, SpearmanWithoutTiesMatchesTheTextbookFormula) {
  // Ranks of y: 2 1 4 3 5, d = -1 1 -1 1 0: rho = 1 - 6 * 4 / (5 * 24) = 0.8.
  EXPECT_NEAR(spearman({10, 20, 30, 40, 50}, {2, 1, 4, 3, 5}), 0.8, 1e-12);
  // Any increasing transform gives rank correlation 1, a decreasing one -1.
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {1, 4, 9, 16}), 1.0, 1e-12);
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {0.5, 0.25, 0.125, 0.0625}), -1.0, 1e-12);
}

TEST(Stats, SpearmanAveragesTiedRanks) {
  // y ranks 1 2 3.5 5 3.5 against 1..5: sum dx dy = 8, sum dx^2 = 10,
  // sum dy^2 = 9.5, rho = 8 / sqrt(95) (scipy: 0.8207826816681233).
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 8 / std::sqrt(95.0),
              1e-12);
  // Ties on both sides: ranks (1.5 1.5 3.5 3.5) and (1.5 3.5 1.5 3.5) are
  // uncorrelated.
  EXPECT_NEAR(spearman({1, 1, 2, 2}, {1, 2, 1, 2}), 0.0, 1e-12);
  // x ranks 1.5 1.5 3 4, y ranks 1 2 3 4: dx = -1 -1 .5 1.5, dy = -1.5 -.5 .5
  // 1.5, sum dx dy = 1.5 + .5 + .25 + 2.25 = 4.5, sum dx^2 = 4.5, sum dy^2 =
  // 5: rho = 4.5 / sqrt(22.5).
  EXPECT_NEAR(spearman({0, 0, 1, 2}, {1, 2, 3, 4}), 4.5 / std::sqrt(22.5),
              1e-12);
}

TEST(Stats, SpearmanIsUndefinedForConstantOrTooShortSamples) {
  EXPECT_TRUE(std::isnan(spearman({1, 1, 1}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(spearman({1}, {2})));
  EXPECT_TRUE(std::isnan(spearman({1, 2}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(pearson({}, {})));
}

}  // namespace
}  // namespace tarmac
