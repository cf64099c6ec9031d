// Batched first-person indoor navigation, standing in for the paper's House3D
// find[fireplace] task (TarMAC section 5.3, Table 4; SUNCG, which House3D
// needs, was withdrawn). Each episode draws a procedural house
// (house_layout.h) and spawns num_agents agents at uniformly random free cells
// of its occupancy grid outside the target region, each with a random heading
// (a multiple of 9 degrees); agents share the house but neither block nor (by
// default) see each other, as in the original. All must reach the single
// object of the goal category.
//
// Actions: 0 forward 0.5 m, 1 turn left 9 degrees, 2 turn right 9 degrees,
// 3 stay. A forward move is all-or-nothing: it happens only if a disc of
// agent_radius is clear of walls and furniture at every 0.05 m along the way.
//
// Distance: shortest-path (8-connected) distance on a 0.1 m occupancy grid
// to the target region, the free cells within arrive_dist of the goal
// object's footprint (house_nav.h), computed once per house.
//
// Reward of agent i after a step: reward_scale * (d_before - d_after) in
// metres, plus arrival_bonus on the step it first comes within arrive_dist
// of the goal object's footprint (exact distance). Arrived agents stay alive
// (they keep observing, so a model can still hear them) but are frozen: their
// actions are ignored and their reward is 0 from then on.
//
// Episode end and success: an episode ends when every agent has arrived or
// after max_steps steps; it succeeds if every agent has arrived (and, being
// frozen, is still within arrive_dist). Episode metrics: "success",
// "steps_taken" (steps taken), "arrived_frac", "mean_final_dist" (mean geodesic
// distance to the target region at the end, metres), "mean_start_dist",
// "blocked_frac" (fraction of attempted forward moves that were blocked),
// "rooms".
//
// Observation per agent (dense_dim = height * width * C + 2, sparse_dim =
// number of object categories, 1 slot):
//   dense:  the first-person frame (house_raycast.h), [row][col][channel]
//           with C = 3 (RGB) or 4 (RGB + depth with depth true), values in
//           [0, 1]; then 1 if the agent has arrived, then 1 if its last
//           forward move was blocked;
//   sparse: the goal category (index in category_styles()), weight 1.
// agent_position() gives the agent's cell (row, col) of the 0.1 m occupancy
// grid.
#ifndef TARMAC_ENVS_HOUSE_H_
#define TARMAC_ENVS_HOUSE_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/envs/house_layout.h"
#include "tarmac/envs/house_nav.h"
#include "tarmac/envs/house_raycast.h"
#include "tarmac/envs/house_scene.h"
#include "tarmac/envs/registry.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"

namespace tarmac {

// Parameter table: num_agents, max_steps, goal, width, height, hfov, depth,
// show_agents, reward_scale, arrival_bonus, arrive_dist, agent_radius,
// extra_doors, max_objects, spawn_dist_min, curr_start, curr_end,
// fixed_house.
Params house_params();

// Registry entry "house".
EnvRegistration house_registration();

// A house with its occupancy grid and distance field.
struct HouseData {
  HouseLayout layout;
  OccupancyGrid grid;
  std::vector<float> field;      // geodesic distance per grid cell
  std::vector<int> spawn_cells;  // free, reachable, outside the target
  // With a spawn curriculum: spawn_cells by increasing distance.
  std::vector<int> spawn_by_dist;
};

// E independent house navigation episodes stepped in lockstep.
class HouseEnv : public BatchedEnv {
 public:
  static constexpr int kNumActions = 4;
  static constexpr int kForward = 0, kLeft = 1, kRight = 2, kStay = 3;
  static constexpr int kHeadings = 40;  // 9-degree turns
  static constexpr double kStepLength = 0.5;
  static constexpr double kNavCell = 0.1;
  static constexpr int kExtraFeatures = 2;

  // Builds `num_envs` environments from validated `params`; throws InputError
  // naming the key for a bad value (an unknown goal category included). Every
  // environment starts with the episode of seed derive_seed(0, e).
  HouseEnv(const Params& params, int num_envs);

  const EnvSpec& spec() const override { return spec_; }
  void reset(int e, uint64_t seed) override;
  void step(const int32_t* actions) override;
  // Spawn curriculum (spawn_dist_min > 0): at epochs <= curr_start agents
  // start at most spawn_dist_min metres (shortest path) from the target; the
  // limit rises linearly to the house's farthest spawn cell at curr_end, and
  // from then on agents start anywhere, drawn exactly as without a curriculum.
  void set_epoch(int epoch) override;

  std::vector<std::string> episode_metric_names() const override;
  void episode_metrics(int e, float* out) const override;
  // Occupancy-grid cell (row, col) of agent i in env e.
  void agent_position(int e, int i, int* row, int* col) const override;

  const HouseRenderer& renderer() const { return renderer_; }
  int goal_category() const { return goal_category_; }
  double agent_radius() const { return radius_; }
  double arrive_dist() const { return arrive_dist_; }
  const HouseData& house(int e) const { return *houses_[e]; }
  // Pose of agent i in env e (heading in radians, heading_index * 9 degrees).
  Pose pose(int e, int i) const;
  int heading_index(int e, int i) const { return heading_[slot(e, i)]; }
  bool arrived(int e, int i) const { return arrived_[slot(e, i)] != 0; }
  // Geodesic distance (metres) of agent i to the target region.
  double distance(int e, int i) const { return dist_[slot(e, i)]; }
  // Largest start distance (metres) allowed in env e's house at the current
  // curriculum stage; kUnreachable when agents may start anywhere.
  double spawn_limit(int e) const { return spawn_limit_of(*houses_[e]); }
  // Renders the view of agent i in env e into out (renderer().frame_size()).
  void render_agent(int e, int i, float* out) const;

  // Test hooks, neither counts as a step. set_layout replaces env e's house
  // (which needs a goal object; std::invalid_argument otherwise) keeping the
  // agents where they are; place_agent moves agent i of env e to (x, y) with
  // heading heading_index * 9 degrees (std::out_of_range if the disc there is
  // not free) and re-evaluates its distance and arrival. Both refresh env e's
  // observations.
  void set_layout(int e, HouseLayout layout);
  void place_agent(int e, int i, double x, double y, int heading_index);

 private:
  size_t slot(int e, int i) const {
    return static_cast<size_t>(e) * spec_.max_agents + i;
  }
  std::shared_ptr<const HouseData> build_house(HouseLayout layout) const;
  bool path_free(const HouseLayout& layout, double x0, double y0, double x1,
                 double y1) const;
  double goal_distance(int e, double x, double y) const;
  double spawn_limit_of(const HouseData& h) const;
  // Draws a start cell of `h` within the current spawn limit.
  int spawn_cell(const HouseData& h, Rng& rng) const;
  void write_observations(int e);

  EnvSpec spec_;
  HouseRenderer renderer_;
  HouseGenOptions gen_;
  int goal_category_ = kFireplace;
  double radius_ = 0.15;
  double arrive_dist_ = 0.5;
  float reward_scale_ = 1.f;
  float arrival_bonus_ = 5.f;
  bool show_agents_ = false;
  double spawn_dist_min_ = -1;  // -1: no spawn curriculum
  int curr_start_ = 0, curr_end_ = 0;
  double spawn_frac_ = 1;  // curriculum stage: 0 start .. 1 whole house
  std::shared_ptr<const HouseData> fixed_;  // with fixed_house != 0

  // Per-agent state [E][N].
  std::vector<double> x_, y_;
  std::vector<int32_t> heading_;
  std::vector<uint8_t> arrived_, blocked_;
  std::vector<double> dist_, start_dist_;
  // Per-env state [E].
  std::vector<std::shared_ptr<const HouseData>> houses_;
  std::vector<Rng> rngs_;
  std::vector<int32_t> forwards_, blocks_;
};

}  // namespace tarmac

#endif  // TARMAC_ENVS_HOUSE_H_
