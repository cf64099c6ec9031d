// The numbers behind the paper's interpretation figures (Figure 4, section
// 5.2, Traffic Junction), computed from replays, one episode at a time:
//   4a  mean brake probability of the agents at each grid cell;
//   4b  mean attention received by the agents at each grid cell;
//   4c  number of active agents and number of agents attended with weight
//       > 0.1 at each step, and their Spearman rank correlation at time shifts
//       0..5.
// Definitions (docs/replay_format.md has the long form):
// - An agent-step is an alive agent at a decision step, at the cell where it
//   decided.
// - Attention received by sender i at a step: the mean, over the other alive
//   receivers j != i, of alpha_ji (paper eq. 2) in the analysed round; steps
//   where i is alone do not count. Self-attention is left out because it
//   carries no communication.
// - Attended count at a step: the number of alive agents i with alpha_ji >
//   threshold for at least one alive j != i ("cars being attended to with
//   probability > 0.1", paper section 5.2).
// - Shift k: pairs (active(t), attended(t + k)) within the same episode, for
//   every t with t + k < episode length: attention lags behind team size
//   changes, the paper's "right shift".
#ifndef TARMAC_EVAL_INTERPRET_H_
#define TARMAC_EVAL_INTERPRET_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tarmac/eval/replay.h"

namespace tarmac {

// What to analyse.
struct InterpretOptions {
  int round = -1;          // communication round (-1: the last one)
  double threshold = 0.1;  // Figure 4c attention threshold
  int max_shift = 5;       // Figure 4c time shifts 0..max_shift
};

// Sums and counts per grid cell, row-major.
struct CellStats {
  int rows = 0;
  int cols = 0;
  std::vector<double> sum;
  std::vector<int64_t> count;

  // Mean at (row, col); NaN where nothing was counted.
  double mean(int row, int col) const;
  // Adds `value` at (row, col) (ignored outside the grid).
  void add(int row, int col, double value);
};

// Per-step quantities of Figure 4 (exposed for tests and other tools).
// Attention received by each of step.attention_ids (same order) in `round`;
// NaN for an agent with no other alive receiver.
std::vector<double> attention_received(const ReplayStep& step, int round);
// Number of agents attended by another agent with weight > threshold.
int attended_count(const ReplayStep& step, int round, double threshold);

// Accumulates Figure 4 over replays of one environment map.
class Interpretation {
 public:
  explicit Interpretation(InterpretOptions options);

  // Adds one episode; throws InputError naming `origin` when its map or
  // communication rounds differ from the first replay's, or the round does
  // not exist.
  void add(const Replay& replay, const std::string& origin);

  int episodes() const { return static_cast<int>(active_.size()); }
  // Header of the first replay (map and scene for drawing); valid once an
  // episode was added.
  const ReplayHeader& header() const { return header_; }
  const InterpretOptions& options() const { return options_; }
  // The analysed round, -1 when the replays have no attention.
  int round() const { return round_; }
  // Index of the "brake" action, -1 if the environment has none.
  int brake_action() const { return brake_; }

  // Figure 4a: mean probability of "brake" per cell.
  const CellStats& brake() const { return brake_stats_; }
  // Figure 4b: mean attention received per cell.
  const CellStats& attention() const { return attention_stats_; }
  // Figure 4c series: [episode][t].
  const std::vector<std::vector<int>>& active() const { return active_; }
  const std::vector<std::vector<int>>& attended() const { return attended_; }

  // Spearman correlation of active(t) with attended(t + shift) over all pairs
  // (see the header comment) with active(t) >= min_active; NaN when
  // undefined. min_active 2 leaves out the steps where nobody can be attended
  // by someone else.
  double shifted_spearman(int shift, int min_active = 0) const;
  // Number of those pairs.
  int64_t shifted_pairs(int shift, int min_active = 0) const;
  // Mean over episodes of a series at each t (episodes shorter than t + 1
  // do not count), and its standard error.
  static std::vector<double> mean_curve(
      const std::vector<std::vector<int>>& series, std::vector<double>* se);
  // Spearman correlation of the two mean curves, mean_active(t) against
  // mean_attended(t + shift).
  double mean_curve_spearman(int shift) const;

 private:
  InterpretOptions options_;
  ReplayHeader header_;
  int round_ = -1;
  int brake_ = -1;
  CellStats brake_stats_;
  CellStats attention_stats_;
  std::vector<std::vector<int>> active_;
  std::vector<std::vector<int>> attended_;
};

}  // namespace tarmac

#endif  // TARMAC_EVAL_INTERPRET_H_
