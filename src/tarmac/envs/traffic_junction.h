// Batched Traffic Junction environment (IC3Net / TarMAC). Cars enter the grid
// at random, follow a fixed route and, each step, either gas (action 0: advance
// one cell) or brake (action 1: stay). Each step costs a car -0.01 * tau (tau =
// actions taken since it entered) and sharing a cell with another car costs
// -10; an episode succeeds if no two cars ever share a cell. Episodes last
// exactly max_steps steps.
//
// Step order: (1) every active car, in index order, increments tau and applies
// its action; a car gassing on the last cell of its route leaves and becomes
// inactive (reward 0, tau reset). (2) For each entry in order, while fewer than
// N_max cars are active: draw rng.uniform() < p_arrive; on success an inactive
// slot (rng.below(#inactive), counted in index order) is activated on the first
// cell of a random route of that entry (rng.below(#routes of entry)), with tau
// 0 and last action 0. Once N_max cars are active the remaining entries of the
// step draw nothing. (3) Rewards and collisions are computed for the cars
// active after the step.
//
// Observation per car (IC3Net "bool" vocabulary sized by the R road cells; V =
// R + 2):
//   dense (2):  last action / (num_actions - 1), route id / (num_routes - 1);
//   sparse:     for each of the W = (2v+1)^2 window cells w (row-major, dr and
//   dc in -v..v):
//               slot 2w   = w*V + class (road index 0..R-1, or R off-road /
//               off-grid), weight 1; slot 2w+1 = w*V + R + 1 (car count),
//               weight = number of active cars on the cell.
//   sparse_slots = 2W, sparse_dim = W*V. Inactive cars observe all zeros.
// Sizes with vision 1 (dense + sparse): easy 2 + 9*15 = 137, medium 2 + 9*54 =
// 488, hard 2 + 9*130 = 1172.
#ifndef TARMAC_ENVS_TRAFFIC_JUNCTION_H_
#define TARMAC_ENVS_TRAFFIC_JUNCTION_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/envs/registry.h"
#include "tarmac/envs/tj_layout.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"

namespace tarmac {

// Parameter table of the environment: difficulty, max_agents, p_arrive, vision,
// max_steps, p_arrive_min, curr_start, curr_end (0 / -1 mean "use the preset",
// see the help texts).
Params traffic_junction_params();

// Registry entry "traffic_junction".
EnvRegistration traffic_junction_registration();

// E independent Traffic Junction episodes stepped in lockstep.
class TrafficJunctionEnv : public BatchedEnv {
 public:
  // Builds `num_envs` environments from validated `params`; throws InputError
  // naming the keys of an inconsistent combination. Every environment starts
  // empty, as if reset with seed derive_seed(0, e); call reset() to seed
  // episodes.
  TrafficJunctionEnv(const Params& params, int num_envs);

  const EnvSpec& spec() const override { return spec_; }
  void reset(int e, uint64_t seed) override;
  void step(const int32_t* actions) override;
  // Curriculum: with p_arrive_min >= 0 and curr_end > curr_start, the arrival
  // rate rises linearly from p_arrive_min (epochs <= curr_start) to p_arrive
  // (epochs >= curr_end), rounded down to a multiple of 0.01.
  void set_epoch(int epoch) override;

  // "success", "collisions", "cars_spawned", "cars_completed", "mean_active".
  std::vector<std::string> episode_metric_names() const override;
  void episode_metrics(int e, float* out) const override;
  void agent_position(int e, int i, int* row, int* col) const override;

  // Road grid and routes.
  const TjLayout& layout() const { return layout_; }
  // Arrival probability currently in use (after the curriculum).
  double arrival_rate() const { return p_arrive_now_; }
  // Route id of car i in env e, or -1 when inactive.
  int car_route(int e, int i) const;
  // Index of car i's cell along its route, or -1 when inactive.
  int car_route_position(int e, int i) const;
  // Actions taken by car i since it entered (0 when inactive).
  int car_tau(int e, int i) const { return tau_[slot(e, i)]; }

  // Test hook: activates (or moves) car i of env e at cell `position` of route
  // `route_id` with the given tau and last action 0, and refreshes env e's
  // observations. Does not count as a spawn.
  void place_car(int e, int i, int route_id, int position, int tau);

 private:
  size_t slot(int e, int i) const {
    return static_cast<size_t>(e) * spec_.max_agents + i;
  }
  // Padded-grid index of a cell; the padding of `vision` cells makes every
  // window in-bounds.
  int pad_index(int row, int col) const {
    return (row + vision_) * pad_size_ + col + vision_;
  }
  void write_observations(int e);

  TjLayout layout_;
  EnvSpec spec_;
  int vision_ = 1;
  int window_ = 9;            // W
  int vocab_ = 0;             // V = R + 2
  int pad_size_ = 0;          // grid size + 2 * vision
  int pad_cells_ = 0;         // pad_size_^2
  double p_arrive_ = 0;       // target arrival rate
  double p_arrive_min_ = -1;  // curriculum start (-1: none)
  int curr_start_ = 0;
  int curr_end_ = 0;
  double p_arrive_now_ = 0;
  float route_scale_ = 0;  // 1 / (num_routes - 1)

  // Layout tables.
  std::vector<int> route_begin_;  // [num_routes + 1] offsets into route_cells_
  std::vector<int32_t> route_cells_;  // padded cell index of every route cell
  std::vector<int32_t> pad_class_;    // [pad_cells_] road index or R
  std::vector<int32_t>
      window_offset_;  // [W] padded-index offset of each window cell

  // Per-car state [E][N].
  std::vector<int32_t> route_;  // -1 when inactive
  std::vector<int32_t> pos_;
  std::vector<int32_t> cell_;  // padded cell index, -1 when inactive
  std::vector<int32_t> tau_;
  std::vector<uint8_t> last_action_;
  // Per-env state [E].
  std::vector<uint16_t> occupancy_;  // [E][pad_cells_] active cars per cell
  std::vector<int32_t> active_count_;
  std::vector<Rng> rngs_;
  std::vector<uint8_t> collided_;
  std::vector<int32_t> collisions_;
  std::vector<int32_t> cars_spawned_;
  std::vector<int32_t> completed_;
  std::vector<int64_t> active_sum_;
};

}  // namespace tarmac

#endif  // TARMAC_ENVS_TRAFFIC_JUNCTION_H_
