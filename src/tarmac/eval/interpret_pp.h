// Whom the predators listen to in Predator-Prey (paper section 5.4), from
// replays: the attention weight (paper eq. 2) a predator gives each sender,
// grouped by where receiver and sender stand relative to the prey. Targeted
// communication shows as more weight on the predators that see the prey than
// on those that do not.
// Definitions:
// - A predator is on the prey (its cell), in view of it (Chebyshev distance
//   at most the preset's vision, not on it) or far (farther).
// - Senders of a receiver's row: itself ("self"), the other predators by
//   relation, and the prey's slot when it communicates (`prey_comm`). Only
//   senders whose gate is open at the step count: a closed gate sends
//   nothing, so its zero weight says nothing about attention.
// - A row counts only when its receiver has a choice: among the other open
//   predators at least one is far and at least one is not.
// - Each cell's value is the mean weight per sender over all counted
//   (row, sender) pairs; its standard error is that of the per-episode means
//   over the episodes that have the cell.
#ifndef TARMAC_EVAL_INTERPRET_PP_H_
#define TARMAC_EVAL_INTERPRET_PP_H_

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarmac/eval/replay.h"
#include "tarmac/viz/image.h"

namespace tarmac {

// Name of the figure in `tarmac analyze --figure`.
inline constexpr char kPpAttentionFigure[] = "pp_attention";

// Where a predator stands relative to the prey.
enum PreyRelation : int { kFar = 0, kInView = 1, kOnPrey = 2 };
inline constexpr int kPreyRelations = 3;

// Sender groups: the three relations, then the receiver itself and the prey.
inline constexpr int kSelfGroup = kPreyRelations;
inline constexpr int kPreyGroup = kPreyRelations + 1;
inline constexpr int kSenderGroups = kPreyRelations + 2;
// Sender groups in the order the figure and `tarmac analyze` show them.
inline constexpr int kSenderGroupOrder[kSenderGroups] = {
    kSelfGroup, kFar, kInView, kOnPrey, kPreyGroup};

// "far", "in_view", "on_prey".
const char* prey_relation_name(int relation);
// "far", "in_view", "on_prey", "self", "prey".
const char* sender_group_name(int group);

// Relation of a predator at (row, col) to the prey at (prey_row, prey_col)
// for observation radius `vision`.
int prey_relation(int row, int col, int prey_row, int prey_col, int vision);

// Accumulates the grouped attention over Predator-Prey replays of one model.
class PpAttention {
 public:
  // `round`: communication round analysed, from 0 (-1: the last).
  explicit PpAttention(int round);

  // Adds one episode; throws InputError naming `origin` when it is not
  // Predator-Prey, has no attention, lacks the round, or differs in rounds
  // or preset from the first replay.
  void add(const Replay& replay, const std::string& origin);

  int episodes() const { return episodes_; }
  // The analysed round (valid once an episode was added).
  int round() const { return round_; }
  const ReplayHeader& header() const { return header_; }

  // Mean weight per sender of `group` in the rows of receivers in
  // `relation`; NaN when no such pair was counted.
  double mean(int relation, int group) const;
  // Standard error of that mean over episodes (NaN with fewer than 2).
  double standard_error(int relation, int group) const;
  // Number of (row, sender) pairs behind mean().
  int64_t pairs(int relation, int group) const;
  // Number of counted rows of receivers in `relation`.
  int64_t rows(int relation) const { return rows_[relation]; }

  // Every cell with its mean, standard error, pairs and episodes, plus the
  // replays' provenance.
  nlohmann::ordered_json to_json() const;
  // The figure: mean weight per sender against the sender group, one line
  // with error bars per receiver relation.
  viz::Image render() const;

 private:
  static constexpr int kCells = kPreyRelations * kSenderGroups;
  int requested_round_;
  int round_ = -1;
  int episodes_ = 0;
  ReplayHeader header_;
  std::array<double, kCells> sum_{};
  std::array<int64_t, kCells> count_{};
  std::array<int64_t, kPreyRelations> rows_{};
  // Per-episode means of each cell (NaN where the episode has none).
  std::vector<std::array<double, kCells>> episode_means_;
};

}  // namespace tarmac

#endif  // TARMAC_EVAL_INTERPRET_PP_H_
