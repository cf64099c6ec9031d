#include "tarmac/envs/traffic_junction.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tarmac/envs/action_check.h"
#include "tarmac/envs/registration.h"

namespace tarmac {
namespace {

constexpr int kNumActions = 2;
constexpr int kGas = 0;
constexpr int kBrake = 1;
constexpr int kDenseDim = 2;
constexpr float kTimePenalty = 0.01f;
constexpr float kCollisionPenalty = 10.f;
constexpr double kCurriculumQuantum = 0.01;
constexpr int kMaxVision = 3;
constexpr int kMaxAgentsLimit = 256;

std::string fmt_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

[[noreturn]] void bad(const std::string& keys, const std::string& why) {
  throw InputError("traffic_junction " + keys + ": " + why);
}

}  // namespace

Params traffic_junction_params() {
  std::vector<ParamDef> defs = {
      {"difficulty",
       ParamType::kString,
       "easy",
       "preset: easy (7x7), medium (14x14), hard (18x18)",
       -1e300,
       1e300,
       {"easy", "medium", "hard"}},
      {"max_agents",
       ParamType::kInt,
       "0",
       "maximum cars on the grid (0: preset 5/10/20)",
       0,
       kMaxAgentsLimit,
       {}},
      {"p_arrive",
       ParamType::kDouble,
       "-1",
       "per-entry arrival probability per step (-1: preset 0.30/0.20/0.05)",
       -1,
       1,
       {}},
      {"vision",
       ParamType::kInt,
       "-1",
       "observation radius in cells, 0..3 (-1: preset 1)",
       -1,
       kMaxVision,
       {}},
      {"max_steps",
       ParamType::kInt,
       "0",
       "episode length (0: preset 20/40/80)",
       0,
       1e6,
       {}},
      {"p_arrive_min",
       ParamType::kDouble,
       "-1",
       "curriculum start arrival rate (-1: no curriculum)",
       -1,
       1,
       {}},
      {"curr_start",
       ParamType::kInt,
       "0",
       "epoch at which the arrival-rate curriculum starts",
       0,
       1e9,
       {}},
      {"curr_end",
       ParamType::kInt,
       "0",
       "epoch at which the curriculum reaches p_arrive",
       0,
       1e9,
       {}},
  };
  return Params(std::move(defs), "traffic_junction");
}

EnvRegistration traffic_junction_registration() {
  return registration_of<TrafficJunctionEnv>(
      "traffic_junction",
      "Traffic Junction (IC3Net): cars on fixed routes gas or brake to cross "
      "junctions without "
      "collisions",
      traffic_junction_params);
}

TrafficJunctionEnv::TrafficJunctionEnv(const Params& params, int num_envs)
    : layout_(parse_tj_difficulty(params.get_string("difficulty"))) {
  if (num_envs < 1)
    throw InputError("traffic_junction: number of environments must be >= 1");
  const TjPreset preset = tj_preset(layout_.difficulty());

  // Params only checks values that were set; defaults and hand-built tables are
  // re-checked here.
  const int max_agents = params.get_int("max_agents");
  if (max_agents < 0 || max_agents > kMaxAgentsLimit) {
    bad("key 'max_agents'", "must be 0 (preset) or in [1, " +
                                std::to_string(kMaxAgentsLimit) + "]");
  }
  const double p_arrive = params.get_double("p_arrive");
  if (!(p_arrive == -1 || (p_arrive >= 0 && p_arrive <= 1))) {
    bad("key 'p_arrive'",
        "must be -1 (preset) or in [0, 1], got " + fmt_number(p_arrive));
  }
  const int vision = params.get_int("vision");
  if (vision < -1 || vision > kMaxVision) {
    bad("key 'vision'",
        "must be -1 (preset) or in [0, 3], got " + std::to_string(vision));
  }
  const int max_steps = params.get_int("max_steps");
  if (max_steps < 0) bad("key 'max_steps'", "must be 0 (preset) or >= 1");
  const double p_min = params.get_double("p_arrive_min");
  if (!(p_min == -1 || (p_min >= 0 && p_min <= 1))) {
    bad("key 'p_arrive_min'",
        "must be -1 (no curriculum) or in [0, 1], got " + fmt_number(p_min));
  }
  curr_start_ = params.get_int("curr_start");
  curr_end_ = params.get_int("curr_end");
  if (curr_start_ < 0) bad("key 'curr_start'", "must be >= 0");
  if (curr_end_ < curr_start_) {
    bad("keys 'curr_start' and 'curr_end'",
        "curr_end (" + std::to_string(curr_end_) +
            ") must not be before curr_start (" + std::to_string(curr_start_) +
            ")");
  }

  p_arrive_ = p_arrive < 0 ? preset.p_arrive : p_arrive;
  vision_ = vision < 0 ? preset.vision : vision;
  p_arrive_min_ = p_min;
  if (p_arrive_min_ >= 0) {
    if (p_arrive_min_ > p_arrive_) {
      bad("keys 'p_arrive_min' and 'p_arrive'",
          "p_arrive_min (" + fmt_number(p_arrive_min_) +
              ") must not exceed p_arrive (" + fmt_number(p_arrive_) + ")");
    }
    // A curriculum with no length is almost certainly a forgotten curr_end, not
    // "no curriculum".
    if (curr_end_ <= curr_start_) {
      bad("keys 'p_arrive_min', 'curr_start' and 'curr_end'",
          "a curriculum (p_arrive_min >= 0) needs curr_end > curr_start");
    }
  }
  p_arrive_now_ = p_arrive_min_ >= 0 ? p_arrive_min_ : p_arrive_;

  const int num_road = layout_.num_road_cells();
  const int side = 2 * vision_ + 1;
  window_ = side * side;
  vocab_ = num_road + 2;
  pad_size_ = layout_.size() + 2 * vision_;
  pad_cells_ = pad_size_ * pad_size_;

  spec_.name = "traffic_junction";
  spec_.num_envs = num_envs;
  spec_.max_agents = max_agents > 0 ? max_agents : preset.max_agents;
  spec_.num_actions = kNumActions;
  spec_.dense_dim = kDenseDim;
  spec_.sparse_slots = 2 * window_;
  spec_.sparse_dim = window_ * vocab_;
  spec_.max_steps = max_steps > 0 ? max_steps : preset.max_steps;
  route_scale_ =
      layout_.num_routes() > 1 ? 1.f / (layout_.num_routes() - 1) : 0.f;

  pad_class_.assign(pad_cells_, num_road);
  for (int r = 0; r < layout_.size(); ++r) {
    for (int c = 0; c < layout_.size(); ++c) {
      const int road = layout_.road_index(r, c);
      if (road >= 0) pad_class_[pad_index(r, c)] = road;
    }
  }
  window_offset_.clear();
  for (int dr = -vision_; dr <= vision_; ++dr) {
    for (int dc = -vision_; dc <= vision_; ++dc)
      window_offset_.push_back(dr * pad_size_ + dc);
  }
  route_begin_.assign(1, 0);
  route_cells_.clear();
  for (int id = 0; id < layout_.num_routes(); ++id) {
    for (const TjCell& cell : layout_.route(id)) {
      route_cells_.push_back(pad_index(cell.row, cell.col));
    }
    route_begin_.push_back(static_cast<int>(route_cells_.size()));
  }

  allocate_buffers();
  const size_t agents = static_cast<size_t>(num_envs) * spec_.max_agents;
  route_.assign(agents, -1);
  pos_.assign(agents, -1);
  cell_.assign(agents, -1);
  tau_.assign(agents, 0);
  last_action_.assign(agents, 0);
  occupancy_.assign(static_cast<size_t>(num_envs) * pad_cells_, 0);
  active_count_.assign(num_envs, 0);
  rngs_.assign(num_envs, Rng());
  collided_.assign(num_envs, 0);
  collisions_.assign(num_envs, 0);
  cars_spawned_.assign(num_envs, 0);
  completed_.assign(num_envs, 0);
  active_sum_.assign(num_envs, 0);
  for (int e = 0; e < num_envs; ++e) reset(e, derive_seed(0, e));
}

void TrafficJunctionEnv::reset(int e, uint64_t seed) {
  rngs_[e].seed(seed);
  const int n = spec_.max_agents;
  for (int i = 0; i < n; ++i) {
    const size_t s = slot(e, i);
    alive_[s] = 0;
    spawned_[s] = 0;
    route_[s] = -1;
    pos_[s] = -1;
    cell_[s] = -1;
    tau_[s] = 0;
    last_action_[s] = 0;
    reward_[s] = 0.f;
  }
  std::fill_n(occupancy_.begin() + static_cast<size_t>(e) * pad_cells_,
              pad_cells_, 0);
  active_count_[e] = 0;
  collided_[e] = 0;
  collisions_[e] = 0;
  cars_spawned_[e] = 0;
  completed_[e] = 0;
  active_sum_[e] = 0;
  done_[e] = 0;
  steps_[e] = 0;
  write_observations(e);
}

void TrafficJunctionEnv::step(const int32_t* actions) {
  check_actions(spec_, alive_.data(), done_.data(), actions, spec_.max_agents);
  const int n = spec_.max_agents;
  const int num_entries = layout_.num_entries();
  for (int e = 0; e < spec_.num_envs; ++e) {
    if (done_[e]) continue;
    uint16_t* occ = &occupancy_[static_cast<size_t>(e) * pad_cells_];
    const size_t base = slot(e, 0);
    int active = active_count_[e];
    std::fill_n(spawned_.begin() + base, n, 0);

    for (int i = 0; i < n; ++i) {
      const size_t s = base + i;
      if (!alive_[s]) continue;
      const int32_t a = actions[s];
      ++tau_[s];
      last_action_[s] = static_cast<uint8_t>(a);
      if (a != kGas) continue;
      --occ[cell_[s]];
      const int r = route_[s];
      const int p = ++pos_[s];
      if (route_begin_[r] + p == route_begin_[r + 1]) {
        alive_[s] = 0;
        route_[s] = -1;
        pos_[s] = -1;
        cell_[s] = -1;
        tau_[s] = 0;
        last_action_[s] = 0;
        --active;
        ++completed_[e];
      } else {
        cell_[s] = route_cells_[route_begin_[r] + p];
        ++occ[cell_[s]];
      }
    }

    Rng& rng = rngs_[e];
    for (int k = 0; k < num_entries && active < n; ++k) {
      if (!(rng.uniform() < p_arrive_now_)) continue;
      int pick = static_cast<int>(rng.below(static_cast<uint32_t>(n - active)));
      int i = 0;
      for (;; ++i) {
        if (!alive_[base + i] && pick-- == 0) break;
      }
      const int r = layout_.first_route(k) +
                    static_cast<int>(rng.below(
                        static_cast<uint32_t>(layout_.routes_of_entry(k))));
      const size_t s = base + i;
      alive_[s] = 1;
      spawned_[s] = 1;
      route_[s] = r;
      pos_[s] = 0;
      cell_[s] = route_cells_[route_begin_[r]];
      tau_[s] = 0;
      last_action_[s] = 0;
      ++occ[cell_[s]];
      ++active;
      ++cars_spawned_[e];
    }

    for (int i = 0; i < n; ++i) {
      const size_t s = base + i;
      if (!alive_[s]) {
        reward_[s] = 0.f;
        continue;
      }
      float r = -kTimePenalty * static_cast<float>(tau_[s]);
      if (occ[cell_[s]] > 1) {
        r -= kCollisionPenalty;
        ++collisions_[e];
        collided_[e] = 1;
      }
      reward_[s] = r;
    }

    active_count_[e] = active;
    active_sum_[e] += active;
    if (++steps_[e] >= spec_.max_steps) done_[e] = 1;
    write_observations(e);
  }
}

void TrafficJunctionEnv::write_observations(int e) {
  const int n = spec_.max_agents;
  const int slots = spec_.sparse_slots;
  const int64_t count_class = layout_.num_road_cells() + 1;
  const uint16_t* occ = &occupancy_[static_cast<size_t>(e) * pad_cells_];
  const int32_t* cls = pad_class_.data();
  const int32_t* offset = window_offset_.data();
  for (int i = 0; i < n; ++i) {
    const size_t s = slot(e, i);
    float* dense = &dense_obs_[s * kDenseDim];
    int64_t* index = &sparse_index_[s * slots];
    float* weight = &sparse_weight_[s * slots];
    if (!alive_[s]) {
      dense[0] = 0.f;
      dense[1] = 0.f;
      std::fill_n(index, slots, 0);
      std::fill_n(weight, slots, 0.f);
      continue;
    }
    dense[0] = static_cast<float>(last_action_[s]);  // / (num_actions - 1) == 1
    dense[1] = static_cast<float>(route_[s]) * route_scale_;
    const int center = cell_[s];
    int64_t block = 0;
    for (int w = 0; w < window_; ++w) {
      const int q = center + offset[w];
      index[2 * w] = block + cls[q];
      index[2 * w + 1] = block + count_class;
      weight[2 * w] = 1.f;
      weight[2 * w + 1] = static_cast<float>(occ[q]);
      block += vocab_;
    }
  }
}

void TrafficJunctionEnv::set_epoch(int epoch) {
  if (p_arrive_min_ < 0 || curr_end_ <= curr_start_) return;
  if (epoch <= curr_start_) {
    p_arrive_now_ = p_arrive_min_;
  } else if (epoch >= curr_end_) {
    p_arrive_now_ = p_arrive_;
  } else {
    const double exact =
        p_arrive_min_ + (p_arrive_ - p_arrive_min_) *
                            static_cast<double>(epoch - curr_start_) /
                            static_cast<double>(curr_end_ - curr_start_);
    // The epsilon keeps exact multiples such as 0.3 from rounding down to 0.29.
    p_arrive_now_ =
        std::floor(exact / kCurriculumQuantum + 1e-9) * kCurriculumQuantum;
    p_arrive_now_ = std::max(p_arrive_now_, p_arrive_min_);
  }
}

std::vector<std::string> TrafficJunctionEnv::episode_metric_names() const {
  return {"success", "collisions", "cars_spawned", "cars_completed",
          "mean_active"};
}

void TrafficJunctionEnv::episode_metrics(int e, float* out) const {
  out[0] = collided_[e] ? 0.f : 1.f;
  out[1] = static_cast<float>(collisions_[e]);
  out[2] = static_cast<float>(cars_spawned_[e]);
  out[3] = static_cast<float>(completed_[e]);
  out[4] =
      steps_[e] > 0
          ? static_cast<float>(static_cast<double>(active_sum_[e]) / steps_[e])
          : 0.f;
}

void TrafficJunctionEnv::agent_position(int e, int i, int* row,
                                        int* col) const {
  const int c = cell_[slot(e, i)];
  if (c < 0) {
    *row = -1;
    *col = -1;
    return;
  }
  *row = c / pad_size_ - vision_;
  *col = c % pad_size_ - vision_;
}

int TrafficJunctionEnv::car_route(int e, int i) const {
  return route_[slot(e, i)];
}

int TrafficJunctionEnv::car_route_position(int e, int i) const {
  return pos_[slot(e, i)];
}

void TrafficJunctionEnv::place_car(int e, int i, int route_id, int position,
                                   int tau) {
  if (e < 0 || e >= spec_.num_envs || i < 0 || i >= spec_.max_agents) {
    throw std::out_of_range("traffic_junction place_car: no car slot (" +
                            std::to_string(e) + ", " + std::to_string(i) + ")");
  }
  if (route_id < 0 || route_id >= layout_.num_routes() || position < 0 ||
      position >= route_begin_[route_id + 1] - route_begin_[route_id] ||
      tau < 0) {
    throw std::out_of_range("traffic_junction place_car: bad route " +
                            std::to_string(route_id) + ", position " +
                            std::to_string(position) + " or tau " +
                            std::to_string(tau));
  }
  uint16_t* occ = &occupancy_[static_cast<size_t>(e) * pad_cells_];
  const size_t s = slot(e, i);
  if (alive_[s]) {
    --occ[cell_[s]];
  } else {
    ++active_count_[e];
  }
  alive_[s] = 1;
  route_[s] = route_id;
  pos_[s] = position;
  cell_[s] = route_cells_[route_begin_[route_id] + position];
  tau_[s] = tau;
  last_action_[s] = 0;
  ++occ[cell_[s]];
  write_observations(e);
}

}  // namespace tarmac
