// Statistics for aggregating runs over seeds (the experiment report): mean and
// standard error, the interquartile mean, and percentile-bootstrap confidence
// intervals; and rank correlation for the interpretation figures.
#ifndef TARMAC_EVAL_STATS_H_
#define TARMAC_EVAL_STATS_H_

#include <cstdint>
#include <functional>
#include <vector>

namespace tarmac {

// Arithmetic mean; 0 for an empty sample.
double mean(const std::vector<double>& x);

// Standard error of the mean: sample standard deviation (n - 1) / sqrt(n); 0
// when n < 2.
double standard_error(const std::vector<double>& x);

// Interquartile mean: the mean of the sorted sample without its lowest and
// highest floor(n / 4) values (scipy's trim_mean(x, 0.25), as used by rliable).
double interquartile_mean(std::vector<double> x);

// Two-sided percentile-bootstrap confidence interval.
struct Interval {
  double low = 0;
  double high = 0;
};

// Percentile bootstrap of `statistic` over `resamples` resamples with
// replacement, drawn from a generator seeded with `seed` (so the interval is
// reproducible); `level` is e.g. 0.95.
Interval bootstrap_interval(
    const std::vector<double>& x,
    const std::function<double(const std::vector<double>&)>& statistic,
    double level = 0.95, int resamples = 2000, uint64_t seed = 0);

// Linearly interpolated quantile q in [0, 1] of a sample (numpy's default
// method).
double quantile(std::vector<double> x, double q);

// Ranks 1..n of the values of `x` in ascending order, tied values sharing the
// mean of the ranks they span (the "average" method, scipy's rankdata).
std::vector<double> average_ranks(const std::vector<double>& x);

// Pearson correlation coefficient of two samples of equal length; NaN when
// the lengths differ, n < 2, or either sample is constant.
double pearson(const std::vector<double>& x, const std::vector<double>& y);

// Spearman's rank correlation: the Pearson correlation of the average ranks
// of x and of y, so ties are handled as scipy.stats.spearmanr does (paper
// section 5.2 reports it for Figure 4c). NaN as for pearson().
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace tarmac

#endif  // TARMAC_EVAL_STATS_H_
