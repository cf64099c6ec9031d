// Batched Predator-Prey environment (IC3Net, Singh et al. 2019; TarMAC paper
// section 5.4). n predators search a dim x dim grid for one stationary prey;
// each predator sees the (2v+1)^2 window around it.
//
// Agent slots: predators 0..n-1; with `prey_comm` one more slot n holds the
// prey, which observes its own window and takes part in communication (and,
// with IC3Net gating, decides whether to speak) but whose environment actions
// are ignored. Every slot is alive from reset until the episode ends.
//
// Actions (IC3Net's order): 0 up (row - 1), 1 right (col + 1), 2 down (row +
// 1), 3 left (col - 1), 4 stay. A move off the grid leaves the predator where
// it is. A predator that is on the prey after a step is frozen there for the
// rest of the episode (its later actions are ignored, but must still be in
// 0..4 like every alive agent's).
//
// Step order: (1) every unfrozen predator, in index order, applies its action
// (predators never block each other); (2) the predators on the prey's cell are
// counted (k) and rewards given: a predator not on the prey gets -0.05; a
// predator on the prey gets, by `mode`,
//   mixed (paper, default):  +on_prey_reward (default 0.05, the paper's
//                            r_prey; IC3Net's code uses 0),
//   cooperative (IC3Net):    +0.05 * k,
//   competitive (IC3Net):    +0.05 / k;
// the prey gets +0.05 while k == 0 and 0 afterwards (as predators stay frozen
// on it, that is "until the first predator reaches it"). (3) predators on the
// prey are frozen; (4) the episode ends when every predator is on the prey or
// after max_steps steps. IC3Net ends early only in mixed mode; here every mode
// ends early, so that `steps` means the same thing in all of them.
//
// Reset: predators and prey take distinct uniformly random cells: a partial
// Fisher-Yates shuffle of the dim^2 cell indices with rng.below(), predators
// first, then the prey.
//
// Observation (no dense part; B = dim^2 location classes, V = B + 3): for each
// window cell w (row-major, dr and dc in -v..v) three sparse slots
//   slot 3w   = w*V + class (r*dim + c, or B outside the grid), weight 1;
//   slot 3w+1 = w*V + B + 1 (prey),      weight = number of prey on the cell;
//   slot 3w+2 = w*V + B + 2 (predators), weight = predators on the cell (the
//               observer included).
// sparse_slots = 3W, sparse_dim = W*V. IC3Net's vocabulary has one more,
// never-set class (B + 4 per cell); the information is the same. Sizes: easy
// 1 * 28 = 28, medium 9 * 103 = 927, hard 9 * 403 = 3627.
//
// Episode metrics: "success" (every predator on the prey when the episode
// ended) and "steps_taken" (steps taken, the paper's figure; IC3Net's name,
// which also keeps the trainer's "env_" column from clashing with its
// "env_steps" column).
#ifndef TARMAC_ENVS_PREDATOR_PREY_H_
#define TARMAC_ENVS_PREDATOR_PREY_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/envs/registry.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"

namespace tarmac {

// Reward modes (see the file comment).
enum class PredatorPreyMode { kMixed, kCooperative, kCompetitive };

// Parameter table: difficulty, predators, dim, vision, max_steps (0 / -1 mean
// "use the preset"), mode, on_prey_reward, prey_comm.
Params predator_prey_params();

// Registry entry "predator_prey".
EnvRegistration predator_prey_registration();

// E independent Predator-Prey episodes stepped in lockstep.
class PredatorPreyEnv : public BatchedEnv {
 public:
  // Action ids.
  static constexpr int kUp = 0, kRight = 1, kDown = 2, kLeft = 3, kStay = 4;
  // Reward constants of IC3Net and the paper.
  static constexpr float kStepPenalty = -0.05f;
  static constexpr float kPreyUnit = 0.05f;

  // Builds `num_envs` environments from validated `params` (InputError for an
  // inconsistent combination, e.g. more agents than cells); each starts as if
  // reset with seed derive_seed(0, e).
  PredatorPreyEnv(const Params& params, int num_envs);

  const EnvSpec& spec() const override { return spec_; }
  void reset(int e, uint64_t seed) override;
  void step(const int32_t* actions) override;

  // "success", "steps_taken".
  std::vector<std::string> episode_metric_names() const override;
  void episode_metrics(int e, float* out) const override;
  // (row, col) of predator i, or of the prey for the prey slot.
  void agent_position(int e, int i, int* row, int* col) const override;

  int num_predators() const { return predators_; }
  int dim() const { return dim_; }
  int vision() const { return vision_; }
  PredatorPreyMode mode() const { return mode_; }
  bool prey_comm() const { return prey_comm_; }
  // Prey cell of env e.
  void prey_position(int e, int* row, int* col) const;
  // True once predator i of env e is frozen on the prey.
  bool frozen(int e, int i) const { return frozen_[slot(e, i)] != 0; }

  // Test hook: places predator i of env e at (row, col), unfrozen (a step that
  // ends with it on the prey freezes it), and refreshes the observations.
  void place_predator(int e, int i, int row, int col);
  // Test hook: moves env e's prey to (row, col) and refreshes observations.
  void place_prey(int e, int row, int col);

 private:
  size_t slot(int e, int i) const {
    return static_cast<size_t>(e) * spec_.max_agents + i;
  }
  void write_observations(int e);

  EnvSpec spec_;
  int predators_ = 3;
  int dim_ = 5;
  int vision_ = 0;
  int window_ = 1;  // W
  int vocab_ = 0;   // V
  PredatorPreyMode mode_ = PredatorPreyMode::kMixed;
  float on_prey_reward_ = 0.05f;
  bool prey_comm_ = false;

  // Per-slot state [E][N] (the prey slot's row/col mirror the prey).
  std::vector<int32_t> row_, col_;
  std::vector<uint8_t> frozen_;
  // Per-env state [E].
  std::vector<int32_t> prey_row_, prey_col_;
  std::vector<int32_t> on_prey_;          // predators on the prey now
  std::vector<uint16_t> predator_count_;  // [E][dim^2] predators per cell
  std::vector<Rng> rngs_;
  std::vector<int32_t> cells_;  // scratch for the reset shuffle
};

}  // namespace tarmac

#endif  // TARMAC_ENVS_PREDATOR_PREY_H_
