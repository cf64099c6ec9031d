#include "tarmac/eval/report_plots.h"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "tarmac/util/params.h"
#include "tarmac/viz/palette.h"
#include "tarmac/viz/plot.h"

namespace tarmac {
namespace {

// The axis label of a metric, with its unit for success metrics.
std::string metric_label(const std::string& metric) {
  return metric + (is_percent_metric(metric) ? " (%)" : "");
}

// The value of `key` shared by all runs of `group`.
const std::string& shared_value(const GroupReport& group,
                                const std::string& key) {
  const auto it = group.config.find(key);
  if (it == group.config.end()) {
    throw InputError("group '" + group.name + "': its runs have no common '" +
                     key + "' (group them by it, e.g. --group-by " + key + ")");
  }
  return it->second;
}

bool all_numbers(const std::vector<std::string>& texts,
                 std::vector<double>* values) {
  values->clear();
  for (const auto& text : texts) {
    char* end = nullptr;
    values->push_back(std::strtod(text.c_str(), &end));
    if (text.empty() || *end != '\0') return false;
  }
  return true;
}

// Indices that sort `texts` numerically when they all are numbers, else
// keep their order.
std::vector<size_t> display_order(const std::vector<std::string>& texts) {
  std::vector<size_t> order(texts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<double> values;
  if (all_numbers(texts, &values)) {
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return values[a] < values[b]; });
  }
  return order;
}

}  // namespace

viz::Image render_curves(const Report& report, int width, int height) {
  const double scale = is_percent_metric(report.curve_metric) ? 100 : 1;
  viz::LinePlot plot(report.curve_metric + " during training",
                     "environment steps", metric_label(report.curve_metric));
  plot.set_note(
      "lines: mean over seeds; bands: mean +- SE (3+ seeds) or min-max (2)");
  if (scale == 100) plot.set_y_range(0, 100);
  for (size_t i = 0; i < report.groups.size(); ++i) {
    const GroupReport& group = report.groups[i];
    const Curve& curve = group.curve;
    if (curve.x.empty()) continue;
    viz::Series series;
    series.name = group.name + " (n=" + std::to_string(curve.runs) +
                  (curve.band == "none" ? "" : ", " + curve.band) + ")";
    series.color = viz::palette_color(i);
    series.x = curve.x;
    for (size_t k = 0; k < curve.x.size(); ++k) {
      series.y.push_back(scale * curve.mean[k]);
      if (curve.band == "none") continue;
      series.y_low.push_back(scale * curve.low[k]);
      series.y_high.push_back(scale * curve.high[k]);
    }
    plot.add_series(std::move(series));
  }
  return plot.render(width, height);
}

viz::Image render_xy(const Report& report, const std::string& x_key,
                     const std::string& line_key, int width, int height) {
  const double scale = is_percent_metric(report.metric) ? 100 : 1;
  // Distinct x and line values in order of appearance, and the group at each
  // (line, x) point.
  std::vector<std::string> x_texts, line_texts;
  std::map<std::pair<std::string, std::string>, const GroupReport*> points;
  for (const GroupReport& group : report.groups) {
    if (group.runs.empty()) continue;
    const std::string& x = shared_value(group, x_key);
    const std::string& line = shared_value(group, line_key);
    if (std::find(x_texts.begin(), x_texts.end(), x) == x_texts.end()) {
      x_texts.push_back(x);
    }
    if (std::find(line_texts.begin(), line_texts.end(), line) ==
        line_texts.end()) {
      line_texts.push_back(line);
    }
    const auto [it, fresh] = points.emplace(std::make_pair(line, x), &group);
    if (!fresh) {
      throw InputError("groups '" + it->second->name + "' and '" + group.name +
                       "' both have " + x_key + "=" + x + " and " + line_key +
                       "=" + line + "; group by more keys to separate them");
    }
  }
  const std::vector<size_t> x_order = display_order(x_texts);
  std::vector<double> x_numbers;
  const bool numeric = all_numbers(x_texts, &x_numbers);
  // The plotted x of each distinct value: the number itself, or the rank of
  // a category.
  std::map<std::string, double> x_position;
  std::vector<double> tick_positions;
  std::vector<std::string> tick_labels;
  for (size_t rank = 0; rank < x_order.size(); ++rank) {
    const size_t i = x_order[rank];
    x_position[x_texts[i]] = numeric ? x_numbers[i] : rank;
    tick_positions.push_back(x_position[x_texts[i]]);
    tick_labels.push_back(x_texts[i]);
  }
  const auto [lo, hi] = std::minmax_element(x_numbers.begin(), x_numbers.end());
  const bool log2 = numeric && !x_numbers.empty() && *lo > 0 && *hi >= 8 * *lo;

  const std::string line_label = line_key.substr(line_key.rfind('.') + 1);
  viz::LinePlot plot(report.metric + " against " + x_key, x_key,
                     metric_label(report.metric));
  plot.set_note("points: mean over seeds; error bars: +- SE");
  plot.set_markers(true);
  plot.set_range_style(viz::RangeStyle::kErrorBars);
  if (log2) plot.set_x_scale(viz::AxisScale::kLog2);
  if (log2 || !numeric) plot.set_x_ticks(tick_positions, tick_labels);
  const std::vector<size_t> line_order = display_order(line_texts);
  for (size_t n = 0; n < line_order.size(); ++n) {
    const std::string& line = line_texts[line_order[n]];
    viz::Series series;
    series.name = line_label + "=" + line;
    series.color = viz::palette_color(n);
    for (size_t i : x_order) {
      const auto it = points.find({line, x_texts[i]});
      if (it == points.end()) continue;
      const GroupReport& g = *it->second;
      series.x.push_back(x_position[x_texts[i]]);
      series.y.push_back(scale * g.mean);
      series.y_low.push_back(scale * (g.mean - g.standard_error));
      series.y_high.push_back(scale * (g.mean + g.standard_error));
    }
    plot.add_series(std::move(series));
  }
  return plot.render(width, height);
}

}  // namespace tarmac
