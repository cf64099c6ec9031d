// Axis ticks at "nice" round values (steps of 1, 2 or 5 times a power of ten)
// and compact number labels with SI suffixes (k, M, G) for large values such
// as environment steps.
#ifndef TARMAC_VIZ_TICKS_H_
#define TARMAC_VIZ_TICKS_H_

#include <string>
#include <vector>

namespace tarmac::viz {

// Tick positions and the step between them.
struct Ticks {
  std::vector<double> values;
  double step = 1;
};

// About `target` ticks at multiples of a 1-2-5 step, covering [lo, hi]: the
// first tick is <= lo and the last >= hi (the range is widened to whole
// steps). An empty or inverted range is widened around its value first.
Ticks nice_ticks(double lo, double hi, int target = 6);

// Labels for the ticks of one axis, with as many decimals as `step` needs and
// trailing zeros dropped ("0.25", "0.5", "1"). When some tick reaches 10^4,
// each label gets the SI suffix of its own magnitude ("0", "800k", "1M",
// "1.2M").
std::vector<std::string> format_ticks(const std::vector<double>& values,
                                      double step);

// `value` with `significant` significant digits and an SI suffix from 10^3
// ("960k", "1.5M", "42", "0.125").
std::string format_si(double value, int significant = 3);

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_TICKS_H_
