// Figures of an experiment report: learning curves of every group, and the
// final metric against one config value with one line per value of another
// (Figure 3 of the TarMAC paper: success against message size, one line per
// number of communication rounds).
#ifndef TARMAC_EVAL_REPORT_PLOTS_H_
#define TARMAC_EVAL_REPORT_PLOTS_H_

#include <string>

#include "tarmac/eval/report.h"
#include "tarmac/viz/image.h"

namespace tarmac {

// The curve metric against environment steps, one line per group with its
// band (the legend says which kind); success metrics in % on a 0..100 axis.
viz::Image render_curves(const Report& report, int width, int height);

// The final metric's mean over seeds (error bars: +- standard error) against
// the config value `x_key`, one line per value of `line_key`. Numeric x
// values spanning a factor of 8 or more get a log2 axis, other numbers a
// linear one, anything else evenly spaced categories. Throws InputError when
// a group's runs disagree on either key or two groups land on the same point.
viz::Image render_xy(const Report& report, const std::string& x_key,
                     const std::string& line_key, int width, int height);

}  // namespace tarmac

#endif  // TARMAC_EVAL_REPORT_PLOTS_H_
