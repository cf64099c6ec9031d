#include "tarmac/envs/shapes.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "tarmac/envs/action_check.h"
#include "tarmac/envs/registration.h"

namespace tarmac {
namespace {

constexpr int kPatchRadius = ShapesEnv::kPatch / 2;
constexpr int kPatchDim = ShapesEnv::kPatch * ShapesEnv::kPatch * 3;
constexpr int kDenseDim = kPatchDim + 2;
constexpr int kSlots = 3;
constexpr int kColorBase = 0;  // red, green, blue, any
constexpr int kKindBase = kColorBase + kNumShapeColors + 1;  // 3 shapes, any
constexpr int kSizeBase = kKindBase + kNumShapeKinds + 1;    // 2 sizes, any
constexpr int kSparseDim = kSizeBase + kNumShapeSizes + 1;
constexpr int kMaxAgents = 64;
constexpr int kCellSize = 10;

[[noreturn]] void bad(const std::string& key, const std::string& why) {
  throw InputError("shapes key '" + key + "': " + why);
}

}  // namespace

Params shapes_params() {
  std::vector<ParamDef> defs = {
      {"size",
       ParamType::kInt,
       "30",
       "image side in pixels (30: the paper's 3x3 cells, 50: 5x5)",
       10,
       1000,
       {}},
      {"cells",
       ParamType::kInt,
       "0",
       "cells per image side (0: size / 10, i.e. 10 px cells)",
       0,
       100,
       {}},
      {"num_agents",
       ParamType::kInt,
       "4",
       "agents per episode",
       1,
       kMaxAgents,
       {}},
      {"goals",
       ParamType::kString,
       "red",
       "comma list of goals, agent i gets goal i mod len (e.g. red or "
       "red,red,green,blue or 'small green circle')",
       -1e300,
       1e300,
       {}},
      {"step_size",
       ParamType::kInt,
       "2",
       "pixels covered by one move",
       1,
       1000,
       {}},
      {"max_steps",
       ParamType::kInt,
       "0",
       "episode length (0: the image size, i.e. 30 for 30x30 and 50 for "
       "50x50)",
       0,
       1e6,
       {}},
      {"empty_prob",
       ParamType::kDouble,
       "0.2",
       "probability that a cell holds no shape",
       0,
       1,
       {}},
      {"goal_region",
       ParamType::kString,
       "shape",
       "where an agent counts as on its goal: shape (a pixel of a matching "
       "shape) or cell (any pixel of the cell of a matching shape, as in the "
       "paper's original code)",
       -1e300,
       1e300,
       {"shape", "cell"}},
  };
  return Params(std::move(defs), "shapes");
}

EnvRegistration shapes_registration() {
  return registration_of<ShapesEnv>(
      "shapes",
      "SHAPES cooperative navigation (TarMAC 5.1): agents seeing 5x5 patches "
      "of a shapes image move to shapes matching their goals",
      shapes_params);
}

ShapesEnv::ShapesEnv(const Params& params, int num_envs) {
  if (num_envs < 1)
    throw InputError("shapes: number of environments must be >= 1");
  // Params only checks values that were set; defaults and hand-built tables
  // are re-checked here.
  const int size = params.get_int("size");
  const int cells = params.get_int("cells");
  if (size < kCellSize) bad("size", "must be at least 10");
  if (cells < 0) bad("cells", "must be 0 (size / 10) or positive");
  layout_.size = size;
  layout_.cells = cells > 0 ? cells : size / kCellSize;
  if (size % layout_.cells != 0 || size / layout_.cells < kCellSize) {
    bad("cells", "size " + std::to_string(size) + " must split into " +
                     std::to_string(layout_.cells) +
                     " cells of at least 10 px each");
  }
  const int num_agents = params.get_int("num_agents");
  if (num_agents < 1 || num_agents > kMaxAgents)
    bad("num_agents", "must be in [1, 64]");
  try {
    goals_ = parse_shape_goals(params.get_string("goals"));
  } catch (const InputError& e) {
    bad("goals", e.what());
  }
  step_size_ = params.get_int("step_size");
  if (step_size_ < 1) bad("step_size", "must be >= 1");
  const int max_steps = params.get_int("max_steps");
  if (max_steps < 0) bad("max_steps", "must be 0 (image size) or >= 1");
  empty_prob_ = params.get_double("empty_prob");
  // With every cell empty no goal can ever be present.
  if (!(empty_prob_ >= 0 && empty_prob_ < 1))
    bad("empty_prob", "must be in [0, 1) so that goals can appear");
  const std::string region = params.get_string("goal_region");
  if (region != "shape" && region != "cell")
    bad("goal_region", "'" + region + "' is not one of: shape, cell");
  cell_goal_ = region == "cell";

  spec_.name = "shapes";
  spec_.num_envs = num_envs;
  spec_.max_agents = num_agents;
  spec_.num_actions = kNumActions;
  spec_.dense_dim = kDenseDim;
  spec_.sparse_slots = kSlots;
  spec_.sparse_dim = kSparseDim;
  spec_.max_steps = max_steps > 0 ? max_steps : size;
  coord_scale_ = 1.f / static_cast<float>(size - 1);

  allocate_buffers();
  const size_t agents = static_cast<size_t>(num_envs) * num_agents;
  row_.assign(agents, 0);
  col_.assign(agents, 0);
  images_.assign(num_envs, ShapesImage());
  rngs_.assign(num_envs, Rng());
  reward_sum_.assign(num_envs, 0.0);
  all_ever_.assign(num_envs, 0);
  image_draws_.assign(num_envs, 0);
  for (int e = 0; e < num_envs; ++e) reset(e, derive_seed(0, e));
}

void ShapesEnv::reset(int e, uint64_t seed) {
  Rng& rng = rngs_[e];
  rng.seed(seed);
  // Only the goals of agents in play must be present.
  std::vector<ShapeGoal> needed;
  for (int i = 0; i < spec_.max_agents; ++i) needed.push_back(agent_goal(i));
  int draws = 0;
  images_[e] = draw_image_with_goals(layout_, empty_prob_, needed,
                                     kMaxImageDraws, rng, &draws);
  image_draws_[e] = draws;
  const uint32_t size = static_cast<uint32_t>(layout_.size);
  for (int i = 0; i < spec_.max_agents; ++i) {
    const size_t s = slot(e, i);
    row_[s] = static_cast<int32_t>(rng.below(size));
    col_[s] = static_cast<int32_t>(rng.below(size));
    alive_[s] = 1;
    spawned_[s] = 1;
    reward_[s] = 0.f;
  }
  reward_sum_[e] = 0.0;
  all_ever_[e] = 0;
  done_[e] = 0;
  steps_[e] = 0;
  write_observations(e);
}

void ShapesEnv::step(const int32_t* actions) {
  check_actions(spec_, alive_.data(), done_.data(), actions, spec_.max_agents);
  const int n = spec_.max_agents;
  const int last = layout_.size - 1;
  for (int e = 0; e < spec_.num_envs; ++e) {
    if (done_[e]) continue;
    for (int i = 0; i < n; ++i) {
      const size_t s = slot(e, i);
      spawned_[s] = 0;
      const int32_t a = actions[s];
      switch (a) {
        case kUp:
          row_[s] = std::max(0, row_[s] - step_size_);
          break;
        case kDown:
          row_[s] = std::min(last, row_[s] + step_size_);
          break;
        case kLeft:
          col_[s] = std::max(0, col_[s] - step_size_);
          break;
        case kRight:
          col_[s] = std::min(last, col_[s] + step_size_);
          break;
        case kStay:
          break;
        default:  // check_actions() rejected every other value
          break;
      }
    }
    const int count = count_on_goal(e);
    const float r = static_cast<float>(count) / static_cast<float>(n);
    for (int i = 0; i < n; ++i) reward_[slot(e, i)] = r;
    reward_sum_[e] += r;
    if (count == n) all_ever_[e] = 1;
    if (++steps_[e] >= spec_.max_steps) done_[e] = 1;
    write_observations(e);
  }
}

bool ShapesEnv::on_goal(int e, int i) const {
  const size_t s = slot(e, i);
  const ShapesImage& image = images_[e];
  if (cell_goal_) {
    const int cell = layout_.cell_size();
    const int cell_row = row_[s] / cell, cell_col = col_[s] / cell;
    for (const Shape& shape : image.shapes()) {
      if (shape.cell_row == cell_row && shape.cell_col == cell_col)
        return agent_goal(i).matches(shape);
    }
    return false;
  }
  const int label = image.label(row_[s], col_[s]);
  return label >= 0 && agent_goal(i).matches(image.shapes()[label]);
}

int ShapesEnv::count_on_goal(int e) const {
  int count = 0;
  for (int i = 0; i < spec_.max_agents; ++i) count += on_goal(e, i) ? 1 : 0;
  return count;
}

void ShapesEnv::write_observations(int e) {
  const ShapesImage& image = images_[e];
  const int size = layout_.size;
  for (int i = 0; i < spec_.max_agents; ++i) {
    const size_t s = slot(e, i);
    float* dense = &dense_obs_[s * kDenseDim];
    const int r0 = row_[s], c0 = col_[s];
    for (int dr = -kPatchRadius; dr <= kPatchRadius; ++dr) {
      for (int dc = -kPatchRadius; dc <= kPatchRadius; ++dc) {
        const int r = r0 + dr, c = c0 + dc;
        const bool inside = r >= 0 && r < size && c >= 0 && c < size;
        for (int ch = 0; ch < 3; ++ch)
          *dense++ = inside ? image.pixel(r, c, ch) : 0.f;
      }
    }
    *dense++ = static_cast<float>(r0) * coord_scale_;
    *dense++ = static_cast<float>(c0) * coord_scale_;
    const ShapeGoal& goal = agent_goal(i);
    int64_t* index = &sparse_index_[s * kSlots];
    float* weight = &sparse_weight_[s * kSlots];
    index[0] = kColorBase + (goal.color >= 0 ? goal.color : kNumShapeColors);
    index[1] = kKindBase + (goal.kind >= 0 ? goal.kind : kNumShapeKinds);
    index[2] = kSizeBase + (goal.size >= 0 ? goal.size : kNumShapeSizes);
    std::fill_n(weight, kSlots, 1.f);
  }
}

std::vector<std::string> ShapesEnv::episode_metric_names() const {
  return {"success", "on_goal_final", "on_goal_mean", "all_on_goal_ever",
          "image_draws"};
}

void ShapesEnv::episode_metrics(int e, float* out) const {
  const int n = spec_.max_agents;
  const int count = count_on_goal(e);
  out[0] = count == n ? 1.f : 0.f;
  out[1] = static_cast<float>(count) / static_cast<float>(n);
  out[2] = steps_[e] > 0 ? static_cast<float>(reward_sum_[e] / steps_[e]) : 0.f;
  out[3] = static_cast<float>(all_ever_[e]);
  out[4] = static_cast<float>(image_draws_[e]);
}

void ShapesEnv::agent_position(int e, int i, int* row, int* col) const {
  const size_t s = slot(e, i);
  *row = row_[s];
  *col = col_[s];
}

void ShapesEnv::set_image(int e, ShapesImage image) {
  if (image.size() != layout_.size) {
    throw std::invalid_argument(
        "shapes set_image: image of size " + std::to_string(image.size()) +
        " in an environment of size " + std::to_string(layout_.size));
  }
  images_[e] = std::move(image);
  write_observations(e);
}

void ShapesEnv::place_agent(int e, int i, int row, int col) {
  if (e < 0 || e >= spec_.num_envs || i < 0 || i >= spec_.max_agents ||
      row < 0 || row >= layout_.size || col < 0 || col >= layout_.size) {
    throw std::out_of_range("shapes place_agent: no agent (" +
                            std::to_string(e) + ", " + std::to_string(i) +
                            ") or pixel (" + std::to_string(row) + ", " +
                            std::to_string(col) + ")");
  }
  row_[slot(e, i)] = row;
  col_[slot(e, i)] = col;
  write_observations(e);
}

}  // namespace tarmac
