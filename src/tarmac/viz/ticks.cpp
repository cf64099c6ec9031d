#include "tarmac/viz/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tarmac::viz {
namespace {

struct SiUnit {
  double scale;
  const char* suffix;
};

SiUnit si_unit(double magnitude, double k_from) {
  if (magnitude >= 1e9) return {1e9, "G"};
  if (magnitude >= 1e6) return {1e6, "M"};
  if (magnitude >= k_from) return {1e3, "k"};
  return {1, ""};
}

// Removes trailing zeros of a fixed-point number ("1.50" -> "1.5",
// "2.0" -> "2").
std::string strip_zeros(std::string s) {
  if (s.find('.') == std::string::npos) return s;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

// The fewest decimals that write multiples of `step` exactly (0.25 -> 2,
// 0.2 -> 1, 200 -> 0).
int decimals_for(double step) {
  for (int d = 0; d < 9; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return d;
  }
  return 9;
}

}  // namespace

Ticks nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) {
    const double pad = lo == 0 ? 1 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double residual = raw / magnitude;
  const double factor = residual <= 1   ? 1
                        : residual <= 2 ? 2
                        : residual <= 5 ? 5
                                        : 10;
  Ticks ticks;
  ticks.step = factor * magnitude;
  // A small tolerance keeps values that are multiples of the step up to
  // rounding from growing an extra tick.
  const double eps = 1e-9;
  const long first = static_cast<long>(std::floor(lo / ticks.step + eps));
  const long last = static_cast<long>(std::ceil(hi / ticks.step - eps));
  for (long i = first; i <= last; ++i) ticks.values.push_back(i * ticks.step);
  return ticks;
}

std::vector<std::string> format_ticks(const std::vector<double>& values,
                                      double step) {
  double magnitude = 0;
  for (double v : values) magnitude = std::max(magnitude, std::abs(v));
  // Small axes stay plain ("2000", "2500"); large ones label each tick with
  // its own unit ("800k", "1M", "1.2M").
  const bool si = magnitude >= 1e4;
  std::vector<std::string> labels;
  for (double v : values) {
    const SiUnit unit = si ? si_unit(std::abs(v), 1e3) : SiUnit{1, ""};
    const int decimals = decimals_for(step / unit.scale);
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, v / unit.scale);
    std::string label = strip_zeros(buf);
    if (label == "-0") label = "0";
    labels.push_back(label == "0" ? label : label + unit.suffix);
  }
  return labels;
}

std::string format_si(double value, int significant) {
  const SiUnit unit = si_unit(std::abs(value), 1e3);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", significant, value / unit.scale);
  return std::string(buf) + unit.suffix;
}

}  // namespace tarmac::viz
