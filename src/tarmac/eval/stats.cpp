#include "tarmac/eval/stats.h"

#include <algorithm>
#include <cmath>

#include "tarmac/util/rng.h"

namespace tarmac {

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0;
  double sum = 0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double standard_error(const std::vector<double>& x) {
  const size_t n = x.size();
  if (n < 2) return 0;
  const double m = mean(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(n - 1)) /
         std::sqrt(static_cast<double>(n));
}

double interquartile_mean(std::vector<double> x) {
  if (x.empty()) return 0;
  std::sort(x.begin(), x.end());
  const size_t cut = x.size() / 4;
  return mean(std::vector<double>(x.begin() + cut, x.end() - cut));
}

double quantile(std::vector<double> x, double q) {
  if (x.empty()) return 0;
  std::sort(x.begin(), x.end());
  const double pos = q * static_cast<double>(x.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (pos - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

Interval bootstrap_interval(
    const std::vector<double>& x,
    const std::function<double(const std::vector<double>&)>& statistic,
    double level, int resamples, uint64_t seed) {
  if (x.empty()) return {};
  Rng rng(seed);
  std::vector<double> stats;
  stats.reserve(resamples);
  std::vector<double> sample(x.size());
  for (int b = 0; b < resamples; ++b) {
    for (auto& v : sample) v = x[rng.below(static_cast<uint32_t>(x.size()))];
    stats.push_back(statistic(sample));
  }
  const double tail = (1.0 - level) / 2.0;
  return {quantile(stats, tail), quantile(stats, 1.0 - tail)};
}

}  // namespace tarmac
