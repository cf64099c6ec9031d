// Batched SHAPES cooperative navigation (TarMAC section 5.1, Table 2). Each
// episode draws a SHAPES image (shapes_image.h) and spawns num_agents agents
// at uniformly random pixels; agent i must reach a pixel covered by a shape
// with all attributes of its goal, goals[i mod len] (shapes_goal.h). All
// agents are active for the whole episode, which lasts exactly max_steps
// steps.
//
// Solvability: reset() draws images from the episode's Rng until every goal
// of the episode is present (at most kMaxImageDraws draws), then spawns the
// agents (per agent rng.below(size) for the row, then the column).
//
// Actions: 0 up (row - step_size), 1 down (row + step_size), 2 left (col -
// step_size), 3 right (col + step_size), 4 stay; positions are clamped to the
// image.
//
// Reward: after every step, every agent gets the team reward
// r_t = (#agents on goal) / (#agents). With goal_region "shape" (the default)
// an agent is on its goal when the shape covering its pixel (label map, exact
// pixel-centre coverage) matches its goal; with "cell" when the shape of the
// 10 px cell holding its pixel does (the rule of the paper's original code,
// which looked up the cell of the patch centre).
//
// Success rule: an episode succeeds when all agents are on their goals after
// its last step (episodes never end early, so agents must reach their goals
// and stay there). Episode metrics, for the positions after the last step
// taken: "success" (all agents on goal), "on_goal_final" (fraction of agents
// on goal), "on_goal_mean" (mean of r_t
// over the steps taken), "all_on_goal_ever" (1 if all agents were on goal at
// the same time after some step), "image_draws" (images drawn to make the
// episode solvable).
//
// Observation per agent (dense_dim = 77, sparse_dim = 11, 3 slots):
//   dense:  the 5x5 RGB patch centred on the agent, [dr][dc][channel] for dr,
//           dc in -2..2 (zero outside the image), then row / (size - 1) and
//           col / (size - 1);
//   sparse: the goal's attributes as one-hots: slot 0 colour (red, green,
//           blue, any: indices 0..3), slot 1 shape (circle, square, triangle,
//           any: 4..7), slot 2 size (small, big, any: 8..10), weight 1.
#ifndef TARMAC_ENVS_SHAPES_H_
#define TARMAC_ENVS_SHAPES_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/envs/registry.h"
#include "tarmac/envs/shapes_goal.h"
#include "tarmac/envs/shapes_image.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"

namespace tarmac {

// Parameter table: size, cells, num_agents, goals, step_size, max_steps,
// empty_prob, goal_region (0 means "use the default" where the help says so).
Params shapes_params();

// Registry entry "shapes".
EnvRegistration shapes_registration();

// E independent SHAPES navigation episodes stepped in lockstep.
class ShapesEnv : public BatchedEnv {
 public:
  static constexpr int kNumActions = 5;
  static constexpr int kUp = 0, kDown = 1, kLeft = 2, kRight = 3, kStay = 4;
  static constexpr int kPatch = 5;  // observation patch side
  static constexpr int kMaxImageDraws = 10000;

  // Builds `num_envs` environments from validated `params`; throws InputError
  // for a bad goal string or inconsistent values. Every environment starts
  // with the episode of seed derive_seed(0, e).
  ShapesEnv(const Params& params, int num_envs);

  const EnvSpec& spec() const override { return spec_; }
  // Draws the image (until every goal is present) and spawns the agents; throws
  // std::runtime_error if no solvable image came up in kMaxImageDraws draws.
  void reset(int e, uint64_t seed) override;
  void step(const int32_t* actions) override;

  std::vector<std::string> episode_metric_names() const override;
  void episode_metrics(int e, float* out) const override;
  // Pixel (row, col) of agent i in env e.
  void agent_position(int e, int i, int* row, int* col) const override;

  const ShapesImageLayout& layout() const { return layout_; }
  int step_size() const { return step_size_; }
  // The goal list as parsed (agent i has goals()[i % goals().size()]).
  const std::vector<ShapeGoal>& goals() const { return goals_; }
  const ShapeGoal& agent_goal(int i) const { return goals_[i % goals_.size()]; }
  // The image of env e's current episode.
  const ShapesImage& image(int e) const { return images_[e]; }
  // True if agent i of env e is on its goal: on a pixel of a matching shape,
  // or (goal_region "cell") in the cell of a matching shape.
  bool on_goal(int e, int i) const;

  // Test hooks: replace env e's image, or move agent i of env e to pixel
  // (row, col), and refresh env e's observations. Neither counts as a step.
  void set_image(int e, ShapesImage image);
  void place_agent(int e, int i, int row, int col);

 private:
  size_t slot(int e, int i) const {
    return static_cast<size_t>(e) * spec_.max_agents + i;
  }
  int count_on_goal(int e) const;
  void write_observations(int e);

  EnvSpec spec_;
  ShapesImageLayout layout_;
  std::vector<ShapeGoal> goals_;
  int step_size_ = 2;
  double empty_prob_ = 0.2;
  bool cell_goal_ = false;  // goal_region == "cell"
  float coord_scale_ = 0;   // 1 / (size - 1)

  // Per-agent state [E][N].
  std::vector<int32_t> row_;
  std::vector<int32_t> col_;
  // Per-env state [E].
  std::vector<ShapesImage> images_;
  std::vector<Rng> rngs_;
  std::vector<double> reward_sum_;  // sum of r_t
  std::vector<uint8_t> all_ever_;
  std::vector<int32_t> image_draws_;
};

}  // namespace tarmac

#endif  // TARMAC_ENVS_SHAPES_H_
