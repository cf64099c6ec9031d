#include "tarmac/eval/interpret_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tarmac/util/params.h"
#include "tarmac/viz/heatmap.h"
#include "tarmac/viz/palette.h"
#include "tarmac/viz/plot.h"
#include "tarmac/viz/scene.h"

namespace tarmac {
namespace {

constexpr int kPlotWidth = 1200;
constexpr int kPlotHeight = 800;

void require_episodes(const Interpretation& data) {
  if (data.episodes() == 0) throw InputError("no replays to analyse");
}

void require_attention(const Interpretation& data) {
  require_episodes(data);
  if (data.round() < 0) {
    throw InputError("the replays have no attention (model comm '" +
                     data.header().comm + "')");
  }
}

// "traffic_junction easy, tarmac 1 round, 100 episodes".
std::string setting(const Interpretation& data) {
  const ReplayHeader& h = data.header();
  std::string s = viz::make_scene_drawer(h)->title() + ", " + h.comm;
  if (h.comm == "tarmac") {
    s += fmt::format(" {} round{}", h.rounds, h.rounds == 1 ? "" : "s");
  }
  return s + fmt::format(", {} episodes", data.episodes());
}

std::string round_text(const Interpretation& data) {
  return fmt::format("round {} of {}", data.round() + 1, data.header().rounds);
}

viz::Image cell_heatmap(const Interpretation& data, const CellStats& stats,
                        const std::string& title, const std::string& note,
                        const std::string& label) {
  viz::HeatmapSpec spec{title, note, label, stats.rows, stats.cols, {}};
  int64_t total = 0;
  for (int r = 0; r < stats.rows; ++r) {
    for (int c = 0; c < stats.cols; ++c)
      spec.values.push_back(stats.mean(r, c));
  }
  for (int64_t n : stats.count) total += n;
  spec.note += fmt::format("; {} agent-steps", total);
  return viz::render_heatmap(spec, *viz::make_scene_drawer(data.header()));
}

std::string spearman_text(double rho) {
  return std::isfinite(rho) ? fmt::format("{:.2f}", rho) : "n/a";
}

}  // namespace

viz::Image render_brake_heatmap(const Interpretation& data) {
  require_episodes(data);
  if (data.brake_action() < 0) {
    throw InputError("environment '" + data.header().env_name +
                     "' has no 'brake' action");
  }
  return cell_heatmap(data, data.brake(), "Brake probability by location",
                      setting(data), "mean P(brake)");
}

viz::Image render_attention_heatmap(const Interpretation& data) {
  require_attention(data);
  return cell_heatmap(data, data.attention(), "Attention received by location",
                      setting(data) + ", " + round_text(data),
                      "mean attention from others");
}

viz::Image render_active_vs_attended(const Interpretation& data) {
  require_attention(data);
  viz::LinePlot plot("Active agents vs agents attended", "time step t",
                     "number of agents");
  std::vector<double> se_active, se_attended;
  const std::vector<double> active =
      Interpretation::mean_curve(data.active(), &se_active);
  const std::vector<double> attended =
      Interpretation::mean_curve(data.attended(), &se_attended);
  auto series = [](std::string name, size_t color, const std::vector<double>& y,
                   const std::vector<double>& se) {
    viz::Series s{std::move(name), viz::palette_color(color), {}, y, {}, {}};
    for (size_t t = 0; t < y.size(); ++t) {
      s.x.push_back(static_cast<double>(t));
      s.y_low.push_back(y[t] - se[t]);
      s.y_high.push_back(y[t] + se[t]);
    }
    return s;
  };
  plot.add_series(series("active agents", 0, active, se_active));
  plot.add_series(series(
      fmt::format("attended with weight > {:g} (Spearman {} at shift 0, {} "
                  "at 3)",
                  data.options().threshold,
                  spearman_text(data.shifted_spearman(0)),
                  spearman_text(data.shifted_spearman(3))),
      1, attended, se_attended));
  plot.set_y_range(
      0, std::ceil(std::max(
             1.0, *std::max_element(active.begin(), active.end()) + 0.5)));
  plot.set_note(setting(data) + ", " + round_text(data) +
                "; mean +- SE over episodes");
  return plot.render(kPlotWidth, kPlotHeight);
}

viz::Image render_shift_correlation(const Interpretation& data) {
  require_attention(data);
  viz::LinePlot plot("Spearman: active(t) vs attended(t + shift)",
                     "time shift (steps)", "Spearman rank correlation");
  viz::Series pooled{
      "pooled over (episode, t) pairs", viz::palette_color(0), {}, {}, {}, {}};
  viz::Series crowded{
      "pooled, steps with >= 2 active", viz::palette_color(2), {}, {}, {}, {}};
  viz::Series curves{
      "between the mean curves", viz::palette_color(1), {}, {}, {}, {}};
  std::vector<double> ticks;
  std::vector<std::string> labels;
  for (int k = 0; k <= data.options().max_shift; ++k) {
    const double x = k;
    ticks.push_back(x);
    labels.push_back(std::to_string(k));
    pooled.x.push_back(x);
    pooled.y.push_back(data.shifted_spearman(k));
    crowded.x.push_back(x);
    crowded.y.push_back(data.shifted_spearman(k, 2));
    curves.x.push_back(x);
    curves.y.push_back(data.mean_curve_spearman(k));
  }
  plot.add_series(std::move(pooled));
  plot.add_series(std::move(crowded));
  plot.add_series(std::move(curves));
  plot.set_x_ticks(ticks, labels);
  plot.set_markers(true);
  plot.set_y_range(-1, 1);
  plot.set_note(setting(data) + "; paper (hard): 0.49, 0.53 at shift 3");
  return plot.render(kPlotWidth, kPlotHeight);
}

}  // namespace tarmac
