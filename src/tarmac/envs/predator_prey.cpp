#include "tarmac/envs/predator_prey.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "tarmac/envs/action_check.h"
#include "tarmac/envs/registration.h"

namespace tarmac {
namespace {

constexpr int kNumActions = 5;
constexpr int kSlotsPerCell = 3;
constexpr int kMaxVision = 5;
constexpr int kMaxDim = 256;
constexpr int kMaxPredators = 256;

struct PpPreset {
  int predators, dim, vision, max_steps;
};

PpPreset pp_preset(const std::string& difficulty) {
  if (difficulty == "easy") return {3, 5, 0, 20};
  if (difficulty == "medium") return {5, 10, 1, 40};
  if (difficulty == "hard") return {10, 20, 1, 80};
  throw InputError("predator_prey key 'difficulty': unknown preset '" +
                   difficulty + "' (known: easy medium hard)");
}

PredatorPreyMode parse_mode(const std::string& mode) {
  if (mode == "mixed") return PredatorPreyMode::kMixed;
  if (mode == "cooperative") return PredatorPreyMode::kCooperative;
  if (mode == "competitive") return PredatorPreyMode::kCompetitive;
  throw InputError("predator_prey key 'mode': unknown mode '" + mode +
                   "' (known: mixed cooperative competitive)");
}

[[noreturn]] void bad(const std::string& key, const std::string& why) {
  throw InputError("predator_prey key '" + key + "': " + why);
}

}  // namespace

Params predator_prey_params() {
  std::vector<ParamDef> defs = {
      {"difficulty",
       ParamType::kString,
       "easy",
       "preset: easy (3 predators, 5x5, vision 0, 20 steps), medium (5, "
       "10x10, 1, 40), hard (10, 20x20, 1, 80)",
       -1e300,
       1e300,
       {"easy", "medium", "hard"}},
      {"predators",
       ParamType::kInt,
       "0",
       "number of predators (0: preset 3/5/10)",
       0,
       kMaxPredators,
       {}},
      {"dim",
       ParamType::kInt,
       "0",
       "grid side (0: preset 5/10/20)",
       0,
       kMaxDim,
       {}},
      {"vision",
       ParamType::kInt,
       "-1",
       "observation radius in cells, 0..5 (-1: preset 0/1/1)",
       -1,
       kMaxVision,
       {}},
      {"max_steps",
       ParamType::kInt,
       "0",
       "episode limit (0: preset 20/40/80)",
       0,
       1e6,
       {}},
      {"mode",
       ParamType::kString,
       "mixed",
       "reward mode: mixed (paper), cooperative or competitive (IC3Net)",
       -1e300,
       1e300,
       {"mixed", "cooperative", "competitive"}},
      {"on_prey_reward",
       ParamType::kDouble,
       "0.05",
       "mixed mode: reward per step of a predator on the prey (paper 0.05, "
       "IC3Net's code 0)",
       -100,
       100,
       {}},
      {"prey_comm",
       ParamType::kBool,
       "false",
       "the prey takes an extra agent slot that observes and communicates; its "
       "actions are ignored",
       0,
       1,
       {}},
  };
  return Params(std::move(defs), "predator_prey");
}

EnvRegistration predator_prey_registration() {
  return registration_of<PredatorPreyEnv>(
      "predator_prey",
      "Predator-Prey (IC3Net): predators with limited vision search a grid "
      "for a stationary prey",
      predator_prey_params);
}

PredatorPreyEnv::PredatorPreyEnv(const Params& params, int num_envs) {
  if (num_envs < 1)
    throw InputError("predator_prey: number of environments must be >= 1");
  const PpPreset preset = pp_preset(params.get_string("difficulty"));
  mode_ = parse_mode(params.get_string("mode"));
  // Params only checks values that were set; defaults and hand-built tables
  // are re-checked here.
  const int predators = params.get_int("predators");
  if (predators < 0 || predators > kMaxPredators)
    bad("predators", "must be 0 (preset) or in [1, 256]");
  const int dim = params.get_int("dim");
  if (dim < 0 || dim > kMaxDim) bad("dim", "must be 0 (preset) or in [1, 256]");
  const int vision = params.get_int("vision");
  if (vision < -1 || vision > kMaxVision)
    bad("vision", "must be -1 (preset) or in [0, 5]");
  const int max_steps = params.get_int("max_steps");
  if (max_steps < 0) bad("max_steps", "must be 0 (preset) or >= 1");
  predators_ = predators > 0 ? predators : preset.predators;
  dim_ = dim > 0 ? dim : preset.dim;
  vision_ = vision >= 0 ? vision : preset.vision;
  on_prey_reward_ = static_cast<float>(params.get_double("on_prey_reward"));
  prey_comm_ = params.get_bool("prey_comm");
  if (predators_ + 1 > dim_ * dim_) {
    throw InputError("predator_prey keys 'predators' and 'dim': " +
                     std::to_string(predators_) +
                     " predators and the prey need distinct cells, but a " +
                     std::to_string(dim_) + "x" + std::to_string(dim_) +
                     " grid has only " + std::to_string(dim_ * dim_));
  }

  const int side = 2 * vision_ + 1;
  window_ = side * side;
  vocab_ = dim_ * dim_ + 3;
  spec_.name = "predator_prey";
  spec_.num_envs = num_envs;
  spec_.max_agents = predators_ + (prey_comm_ ? 1 : 0);
  spec_.num_actions = kNumActions;
  spec_.dense_dim = 0;
  spec_.sparse_slots = kSlotsPerCell * window_;
  spec_.sparse_dim = window_ * vocab_;
  spec_.max_steps = max_steps > 0 ? max_steps : preset.max_steps;

  allocate_buffers();
  const size_t agents = static_cast<size_t>(num_envs) * spec_.max_agents;
  row_.assign(agents, 0);
  col_.assign(agents, 0);
  frozen_.assign(agents, 0);
  prey_row_.assign(num_envs, 0);
  prey_col_.assign(num_envs, 0);
  on_prey_.assign(num_envs, 0);
  predator_count_.assign(static_cast<size_t>(num_envs) * dim_ * dim_, 0);
  rngs_.assign(num_envs, Rng());
  for (int e = 0; e < num_envs; ++e) reset(e, derive_seed(0, e));
}

void PredatorPreyEnv::reset(int e, uint64_t seed) {
  Rng& rng = rngs_[e];
  rng.seed(seed);
  const int cells = dim_ * dim_;
  cells_.resize(cells);
  for (int c = 0; c < cells; ++c) cells_[c] = c;
  // Partial Fisher-Yates: position j takes a uniform pick of the rest.
  for (int j = 0; j <= predators_; ++j) {
    const int pick =
        j + static_cast<int>(rng.below(static_cast<uint32_t>(cells - j)));
    std::swap(cells_[j], cells_[pick]);
  }
  uint16_t* count = &predator_count_[static_cast<size_t>(e) * cells];
  std::fill_n(count, cells, 0);
  for (int i = 0; i < predators_; ++i) {
    const size_t s = slot(e, i);
    row_[s] = cells_[i] / dim_;
    col_[s] = cells_[i] % dim_;
    frozen_[s] = 0;
    ++count[cells_[i]];
  }
  prey_row_[e] = cells_[predators_] / dim_;
  prey_col_[e] = cells_[predators_] % dim_;
  on_prey_[e] = 0;
  for (int i = 0; i < spec_.max_agents; ++i) {
    const size_t s = slot(e, i);
    alive_[s] = 1;
    spawned_[s] = 1;
    reward_[s] = 0.f;
    if (i >= predators_) {
      row_[s] = prey_row_[e];
      col_[s] = prey_col_[e];
      frozen_[s] = 0;
    }
  }
  done_[e] = 0;
  steps_[e] = 0;
  write_observations(e);
}

void PredatorPreyEnv::step(const int32_t* actions) {
  check_actions(spec_, alive_.data(), done_.data(), actions, predators_);
  const int n = spec_.max_agents;
  const int cells = dim_ * dim_;
  for (int e = 0; e < spec_.num_envs; ++e) {
    if (done_[e]) continue;
    const size_t base = slot(e, 0);
    uint16_t* count = &predator_count_[static_cast<size_t>(e) * cells];
    std::fill_n(spawned_.begin() + base, n, 0);
    for (int i = 0; i < predators_; ++i) {
      const size_t s = base + i;
      const int32_t a = actions[s];
      if (frozen_[s]) continue;
      int r = row_[s], c = col_[s];
      if (a == kUp) r = std::max(0, r - 1);
      if (a == kDown) r = std::min(dim_ - 1, r + 1);
      if (a == kLeft) c = std::max(0, c - 1);
      if (a == kRight) c = std::min(dim_ - 1, c + 1);
      --count[row_[s] * dim_ + col_[s]];
      row_[s] = r;
      col_[s] = c;
      ++count[r * dim_ + c];
    }
    const int k = count[prey_row_[e] * dim_ + prey_col_[e]];
    for (int i = 0; i < predators_; ++i) {
      const size_t s = base + i;
      const bool on = row_[s] == prey_row_[e] && col_[s] == prey_col_[e];
      float r = kStepPenalty;
      if (on) {
        switch (mode_) {
          case PredatorPreyMode::kMixed:
            r = on_prey_reward_;
            break;
          case PredatorPreyMode::kCooperative:
            r = kPreyUnit * static_cast<float>(k);
            break;
          case PredatorPreyMode::kCompetitive:
            r = kPreyUnit / static_cast<float>(k);
            break;
        }
        frozen_[s] = 1;
      }
      reward_[s] = r;
    }
    if (prey_comm_) reward_[base + predators_] = k == 0 ? kPreyUnit : 0.f;
    on_prey_[e] = k;
    ++steps_[e];
    if (k == predators_ || steps_[e] >= spec_.max_steps) done_[e] = 1;
    write_observations(e);
  }
}

void PredatorPreyEnv::write_observations(int e) {
  const int n = spec_.max_agents;
  const int slots = spec_.sparse_slots;
  const int cells = dim_ * dim_;
  const int64_t outside = cells, prey_class = cells + 1,
                predator_class = cells + 2;
  const uint16_t* count = &predator_count_[static_cast<size_t>(e) * cells];
  for (int i = 0; i < n; ++i) {
    const size_t s = slot(e, i);
    int64_t* index = &sparse_index_[s * slots];
    float* weight = &sparse_weight_[s * slots];
    int w = 0;
    for (int dr = -vision_; dr <= vision_; ++dr) {
      for (int dc = -vision_; dc <= vision_; ++dc, ++w) {
        const int r = row_[s] + dr, c = col_[s] + dc;
        const int64_t block = static_cast<int64_t>(w) * vocab_;
        const bool inside = r >= 0 && r < dim_ && c >= 0 && c < dim_;
        const int cell = r * dim_ + c;
        index[3 * w] = block + (inside ? cell : outside);
        weight[3 * w] = 1.f;
        index[3 * w + 1] = block + prey_class;
        weight[3 * w + 1] =
            inside && r == prey_row_[e] && c == prey_col_[e] ? 1.f : 0.f;
        index[3 * w + 2] = block + predator_class;
        weight[3 * w + 2] = inside ? static_cast<float>(count[cell]) : 0.f;
      }
    }
  }
}

std::vector<std::string> PredatorPreyEnv::episode_metric_names() const {
  return {"success", "steps_taken"};
}

void PredatorPreyEnv::episode_metrics(int e, float* out) const {
  out[0] = on_prey_[e] == predators_ ? 1.f : 0.f;
  out[1] = static_cast<float>(steps_[e]);
}

void PredatorPreyEnv::agent_position(int e, int i, int* row, int* col) const {
  const size_t s = slot(e, i);
  *row = row_[s];
  *col = col_[s];
}

void PredatorPreyEnv::prey_position(int e, int* row, int* col) const {
  *row = prey_row_[e];
  *col = prey_col_[e];
}

void PredatorPreyEnv::place_predator(int e, int i, int row, int col) {
  if (e < 0 || e >= spec_.num_envs || i < 0 || i >= predators_ || row < 0 ||
      row >= dim_ || col < 0 || col >= dim_) {
    throw std::out_of_range("predator_prey place_predator: bad arguments");
  }
  const size_t s = slot(e, i);
  uint16_t* count = &predator_count_[static_cast<size_t>(e) * dim_ * dim_];
  --count[row_[s] * dim_ + col_[s]];
  row_[s] = row;
  col_[s] = col;
  frozen_[s] = 0;
  ++count[row * dim_ + col];
  write_observations(e);
}

void PredatorPreyEnv::place_prey(int e, int row, int col) {
  if (e < 0 || e >= spec_.num_envs || row < 0 || row >= dim_ || col < 0 ||
      col >= dim_) {
    throw std::out_of_range("predator_prey place_prey: bad arguments");
  }
  prey_row_[e] = row;
  prey_col_[e] = col;
  for (int i = predators_; i < spec_.max_agents; ++i) {
    row_[slot(e, i)] = row;
    col_[slot(e, i)] = col;
  }
  write_observations(e);
}

}  // namespace tarmac
