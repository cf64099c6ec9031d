#include "tarmac/eval/interpret.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tarmac/eval/stats.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Pairs (x(t), y(t + shift)) of every episode with x(t) >= min_x.
void shifted_pairs_of(const std::vector<std::vector<int>>& x,
                      const std::vector<std::vector<int>>& y, int shift,
                      int min_x, std::vector<double>* xs,
                      std::vector<double>* ys) {
  for (size_t e = 0; e < x.size() && e < y.size(); ++e) {
    const size_t length = std::min(x[e].size(), y[e].size());
    for (size_t t = 0; t + shift < length; ++t) {
      if (x[e][t] < min_x) continue;
      xs->push_back(x[e][t]);
      ys->push_back(y[e][t + shift]);
    }
  }
}

}  // namespace

double CellStats::mean(int row, int col) const {
  const size_t k = static_cast<size_t>(row) * cols + col;
  return count[k] > 0 ? sum[k] / static_cast<double>(count[k]) : kNan;
}

void CellStats::add(int row, int col, double value) {
  if (row < 0 || col < 0 || row >= rows || col >= cols) return;
  const size_t k = static_cast<size_t>(row) * cols + col;
  sum[k] += value;
  ++count[k];
}

std::vector<double> attention_received(const ReplayStep& step, int round) {
  const auto& w = step.attention[round];
  const size_t n = w.size();
  std::vector<double> out(n, kNan);
  if (n < 2) return out;
  for (size_t i = 0; i < n; ++i) {
    double sum = 0;
    for (size_t j = 0; j < n; ++j) {
      if (j != i) sum += w[j][i];
    }
    out[i] = sum / static_cast<double>(n - 1);
  }
  return out;
}

int attended_count(const ReplayStep& step, int round, double threshold) {
  const auto& w = step.attention[round];
  int count = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    for (size_t j = 0; j < w.size(); ++j) {
      if (j != i && w[j][i] > threshold) {
        ++count;
        break;
      }
    }
  }
  return count;
}

Interpretation::Interpretation(InterpretOptions options) : options_(options) {}

void Interpretation::add(const Replay& replay, const std::string& origin) {
  const ReplayHeader& h = replay.header;
  if (active_.empty()) {
    header_ = h;
    brake_ = replay_action_index(h, "brake");
    if (h.rounds > 0) {
      round_ = options_.round < 0 ? h.rounds - 1 : options_.round;
      if (round_ >= h.rounds) {
        throw InputError(origin + ": no communication round " +
                         std::to_string(options_.round) + " (the model has " +
                         std::to_string(h.rounds) + ", numbered from 0)");
      }
    }
    for (CellStats* s : {&brake_stats_, &attention_stats_}) {
      *s = {h.rows, h.cols,
            std::vector<double>(static_cast<size_t>(h.rows) * h.cols, 0.0),
            std::vector<int64_t>(static_cast<size_t>(h.rows) * h.cols, 0)};
    }
  } else if (h.env_name != header_.env_name || h.rows != header_.rows ||
             h.cols != header_.cols || h.scene != header_.scene ||
             h.rounds != header_.rounds ||
             h.round_timing != header_.round_timing) {
    throw InputError(
        origin +
        ": its environment map or communication rounds (or their timing) "
        "differ "
        "from the first replay's; analyse one setting at a time");
  }
  std::vector<int> active, attended;
  for (const ReplayStep& step : replay.steps) {
    active.push_back(step.n_active);
    for (const ReplayAgent& a : step.agents) {
      if (a.alive && brake_ >= 0)
        brake_stats_.add(a.row, a.col, a.probs[brake_]);
    }
    if (round_ < 0) continue;
    attended.push_back(attended_count(step, round_, options_.threshold));
    const std::vector<double> received = attention_received(step, round_);
    for (size_t k = 0; k < received.size(); ++k) {
      if (std::isnan(received[k])) continue;
      const ReplayAgent& a = step.agents[step.attention_ids[k]];
      attention_stats_.add(a.row, a.col, received[k]);
    }
  }
  active_.push_back(std::move(active));
  attended_.push_back(std::move(attended));
}

double Interpretation::shifted_spearman(int shift, int min_active) const {
  std::vector<double> x, y;
  shifted_pairs_of(active_, attended_, shift, min_active, &x, &y);
  return spearman(x, y);
}

int64_t Interpretation::shifted_pairs(int shift, int min_active) const {
  std::vector<double> x, y;
  shifted_pairs_of(active_, attended_, shift, min_active, &x, &y);
  return static_cast<int64_t>(x.size());
}

std::vector<double> Interpretation::mean_curve(
    const std::vector<std::vector<int>>& series, std::vector<double>* se) {
  size_t length = 0;
  for (const auto& s : series) length = std::max(length, s.size());
  std::vector<double> means(length);
  if (se) se->assign(length, 0.0);
  for (size_t t = 0; t < length; ++t) {
    std::vector<double> values;
    for (const auto& s : series) {
      if (t < s.size()) values.push_back(s[t]);
    }
    means[t] = mean(values);
    if (se) (*se)[t] = standard_error(values);
  }
  return means;
}

double Interpretation::mean_curve_spearman(int shift) const {
  const std::vector<double> a = mean_curve(active_, nullptr);
  const std::vector<double> b = mean_curve(attended_, nullptr);
  std::vector<double> x, y;
  for (size_t t = 0; t + shift < a.size() && t + shift < b.size(); ++t) {
    x.push_back(a[t]);
    y.push_back(b[t + shift]);
  }
  return spearman(x, y);
}

}  // namespace tarmac
