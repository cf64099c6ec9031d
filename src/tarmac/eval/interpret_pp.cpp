#include "tarmac/eval/interpret_pp.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "tarmac/eval/interpret_output.h"
#include "tarmac/util/params.h"
#include "tarmac/viz/palette.h"
#include "tarmac/viz/plot.h"

namespace tarmac {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int cell(int relation, int group) { return relation * kSenderGroups + group; }

int scene_int(const Replay& replay, const char* key,
              const std::string& origin) {
  const nlohmann::json& s = replay.header.scene;
  if (!s.contains(key) || !s[key].is_number_integer()) {
    throw InputError(origin + ": the Predator-Prey scene has no integer '" +
                     key + "'");
  }
  return s[key].get<int>();
}

// A sender whose gate is closed sends nothing this step.
bool sends(const ReplayAgent& agent) { return agent.gate_open.value_or(true); }

}  // namespace

const char* prey_relation_name(int relation) {
  static const char* const kNames[] = {"far", "in_view", "on_prey"};
  return kNames[relation];
}

const char* sender_group_name(int group) {
  static const char* const kNames[] = {"far", "in_view", "on_prey", "self",
                                       "prey"};
  return kNames[group];
}

int prey_relation(int row, int col, int prey_row, int prey_col, int vision) {
  const int d = std::max(std::abs(row - prey_row), std::abs(col - prey_col));
  if (d == 0) return kOnPrey;
  return d <= vision ? kInView : kFar;
}

PpAttention::PpAttention(int round) : requested_round_(round) {}

void PpAttention::add(const Replay& replay, const std::string& origin) {
  const ReplayHeader& h = replay.header;
  if (h.env_name != "predator_prey") {
    throw InputError(origin + ": figure " + kPpAttentionFigure +
                     " needs Predator-Prey replays, not '" + h.env_name + "'");
  }
  if (h.rounds == 0) {
    throw InputError(origin + ": the model (comm '" + h.comm +
                     "') records no attention");
  }
  const int round = requested_round_ < 0 ? h.rounds - 1 : requested_round_;
  if (round >= h.rounds) {
    throw InputError(origin + ": --round " + std::to_string(requested_round_) +
                     ": the replay has " + std::to_string(h.rounds) +
                     " communication round(s), numbered from 0");
  }
  if (episodes_ == 0) {
    header_ = h;
    round_ = round;
  } else if (h.rounds != header_.rounds || h.env_params != header_.env_params) {
    throw InputError(origin +
                     ": its preset or rounds differ from the first "
                     "replay's; analyse one model and setting at a time");
  }
  const int predators = scene_int(replay, "predators", origin);
  const int vision = scene_int(replay, "vision", origin);
  const nlohmann::json& prey =
      h.scene.contains("prey") ? h.scene["prey"] : nlohmann::json();
  if (!prey.is_array() || prey.size() != 2) {
    throw InputError(origin + ": the Predator-Prey scene has no prey cell");
  }
  const int prey_row = prey[0].get<int>(), prey_col = prey[1].get<int>();

  std::array<double, kCells> sum{};
  std::array<int64_t, kCells> count{};
  std::vector<int> group;
  for (const ReplayStep& step : replay.steps) {
    if (round >= static_cast<int>(step.attention.size())) continue;
    const std::vector<int>& ids = step.attention_ids;
    group.assign(ids.size(), -1);
    for (size_t b = 0; b < ids.size(); ++b) {
      const ReplayAgent& s = step.agents[ids[b]];
      group[b] = ids[b] >= predators
                     ? kPreyGroup
                     : prey_relation(s.row, s.col, prey_row, prey_col, vision);
    }
    const auto& matrix = step.attention[round];
    for (size_t a = 0; a < ids.size(); ++a) {
      if (ids[a] >= predators) continue;  // the prey is not a receiver here
      int far = 0, near = 0;
      for (size_t b = 0; b < ids.size(); ++b) {
        if (b == a || group[b] == kPreyGroup || !sends(step.agents[ids[b]]))
          continue;
        (group[b] == kFar ? far : near) += 1;
      }
      if (far == 0 || near == 0) continue;
      const int relation = group[a];
      rows_[relation] += 1;
      for (size_t b = 0; b < ids.size(); ++b) {
        if (!sends(step.agents[ids[b]])) continue;
        const int g = b == a ? kSelfGroup : group[b];
        sum[cell(relation, g)] += matrix[a][b];
        count[cell(relation, g)] += 1;
      }
    }
  }
  std::array<double, kCells> means;
  for (int k = 0; k < kCells; ++k) {
    sum_[k] += sum[k];
    count_[k] += count[k];
    means[k] = count[k] > 0 ? sum[k] / count[k] : kNaN;
  }
  episode_means_.push_back(means);
  ++episodes_;
}

double PpAttention::mean(int relation, int group) const {
  const int k = cell(relation, group);
  return count_[k] > 0 ? sum_[k] / count_[k] : kNaN;
}

double PpAttention::standard_error(int relation, int group) const {
  const int k = cell(relation, group);
  double s = 0, s2 = 0;
  int n = 0;
  for (const auto& means : episode_means_) {
    if (!std::isfinite(means[k])) continue;
    s += means[k];
    s2 += means[k] * means[k];
    ++n;
  }
  if (n < 2) return kNaN;
  const double m = s / n;
  const double var = std::max(0.0, (s2 - n * m * m) / (n - 1));
  return std::sqrt(var / n);
}

int64_t PpAttention::pairs(int relation, int group) const {
  return count_[cell(relation, group)];
}

nlohmann::ordered_json PpAttention::to_json() const {
  nlohmann::ordered_json j;
  j["figure"] = kPpAttentionFigure;
  j["env"] = header_.env_name;
  j["env_params"] = header_.env_params;
  j["model"] = {{"comm", header_.comm}, {"rounds", header_.rounds}};
  j["round"] = round_;
  j["checkpoint"] = header_.checkpoint;
  j["seed"] = header_.seed;
  j["greedy"] = header_.greedy;
  j["episodes"] = episodes_;
  nlohmann::ordered_json receivers = nlohmann::ordered_json::object();
  for (int r = 0; r < kPreyRelations; ++r) {
    nlohmann::ordered_json senders = nlohmann::ordered_json::object();
    for (int g = 0; g < kSenderGroups; ++g) {
      int with = 0;
      for (const auto& means : episode_means_) {
        with += std::isfinite(means[cell(r, g)]) ? 1 : 0;
      }
      senders[sender_group_name(g)] = {
          {"mean", json_number(mean(r, g))},
          {"se", json_number(standard_error(r, g))},
          {"pairs", pairs(r, g)},
          {"episodes", with}};
    }
    receivers[prey_relation_name(r)] = {{"rows", rows_[r]},
                                        {"senders", std::move(senders)}};
  }
  j["receivers"] = std::move(receivers);
  return j;
}

viz::Image PpAttention::render() const {
  viz::LinePlot plot("Predator-Prey: whom predators attend to (round " +
                         std::to_string(round_ + 1) + " of " +
                         std::to_string(header_.rounds) + ")",
                     "sender", "mean attention weight per sender");
  plot.set_note(
      std::to_string(episodes_) +
      " episodes; lines: receiver's place; bars: +- SE over episodes");
  plot.set_markers(true);
  plot.set_range_style(viz::RangeStyle::kErrorBars);
  // Categories with data only: the prey column exists only with prey_comm.
  std::vector<int> shown;
  std::vector<double> positions;
  std::vector<std::string> labels;
  for (int g : kSenderGroupOrder) {
    int64_t n = 0;
    for (int r = 0; r < kPreyRelations; ++r) n += pairs(r, g);
    if (n == 0) continue;
    positions.push_back(static_cast<double>(shown.size()));
    labels.push_back(sender_group_name(g));
    shown.push_back(g);
  }
  if (!shown.empty()) plot.set_x_ticks(positions, labels);
  double top = 0;
  for (int r = 0; r < kPreyRelations; ++r) {
    viz::Series series;
    series.name = std::string("receiver ") + prey_relation_name(r) + " (rows " +
                  std::to_string(rows_[r]) + ")";
    series.color = viz::palette_color(r);
    for (size_t i = 0; i < shown.size(); ++i) {
      const double m = mean(r, shown[i]);
      if (!std::isfinite(m)) continue;
      const double se = standard_error(r, shown[i]);
      const double e = std::isfinite(se) ? se : 0;
      series.x.push_back(static_cast<double>(i));
      series.y.push_back(m);
      series.y_low.push_back(m - e);
      series.y_high.push_back(m + e);
      top = std::max(top, m + e);
    }
    if (!series.x.empty()) plot.add_series(std::move(series));
  }
  plot.set_y_range(0, top > 0 ? std::min(1.0, top * 1.1) : 1.0);
  return plot.render();
}

}  // namespace tarmac
