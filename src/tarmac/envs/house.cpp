#include "tarmac/envs/house.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "tarmac/envs/action_check.h"
#include "tarmac/envs/registration.h"

namespace tarmac {
namespace {

constexpr int kMaxAgents = 16;
constexpr double kPi = 3.14159265358979323846;
constexpr double kPathStep = 0.05;    // collision samples along a forward move
constexpr double kAgentHeight = 1.2;  // when other agents are drawn

[[noreturn]] void bad(const std::string& key, const std::string& why) {
  throw InputError("house key '" + key + "': " + why);
}

// Params only checks values that were set; defaults and hand-built tables are
// re-checked here.
int checked_int(const Params& p, const std::string& key, int lo, int hi) {
  const int v = p.get_int(key);
  if (v < lo || v > hi)
    bad(key, std::to_string(v) + " is not in [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]");
  return v;
}

double checked_double(const Params& p, const std::string& key, double lo,
                      double hi) {
  const double v = p.get_double(key);
  if (!(v >= lo && v <= hi))
    bad(key, std::to_string(v) + " is not in [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]");
  return v;
}

CameraOptions camera_from(const Params& p) {
  CameraOptions c;
  c.width = checked_int(p, "width", 8, 1024);
  c.height = checked_int(p, "height", 8, 1024);
  c.hfov_deg = checked_double(p, "hfov", 10, 170);
  c.depth = p.get_bool("depth");
  return c;
}

const Rgb kAgentColors[] = {{0.95f, 0.1f, 0.1f},
                            {0.1f, 0.8f, 0.1f},
                            {0.1f, 0.3f, 0.95f},
                            {0.95f, 0.1f, 0.95f}};

}  // namespace

Params house_params() {
  using T = ParamType;
  std::vector<ParamDef> defs = {
      {"num_agents",
       T::kInt,
       "4",
       "agents per episode (the paper: 4)",
       1,
       kMaxAgents,
       {}},
      {"max_steps",
       T::kInt,
       "500",
       "episode length limit (the paper: 500)",
       1,
       1e6,
       {}},
      {"goal",
       T::kString,
       "fireplace",
       "category of the goal object (one per house): " + category_list(),
       -1e300,
       1e300,
       {}},
      {"width",
       T::kInt,
       "64",
       "frame width in pixels (the paper: 224)",
       8,
       1024,
       {}},
      {"height",
       T::kInt,
       "64",
       "frame height in pixels (the paper: 224)",
       8,
       1024,
       {}},
      {"hfov",
       T::kDouble,
       "60",
       "horizontal field of view in degrees (vertical: 60, House3D's)",
       10,
       170,
       {}},
      {"depth",
       T::kBool,
       "false",
       "add a depth channel (min(d, 10 m) / 10 m) after RGB",
       0,
       1,
       {}},
      {"show_agents",
       T::kBool,
       "false",
       "draw the other agents as coloured cylinders (House3D: invisible)",
       0,
       1,
       {}},
      {"reward_scale",
       T::kDouble,
       "1",
       "reward per metre of decrease of the shortest-path distance to the "
       "goal",
       0,
       1e6,
       {}},
      {"arrival_bonus",
       T::kDouble,
       "5",
       "reward on the step an agent comes within arrive_dist of the goal",
       0,
       1e6,
       {}},
      {"arrive_dist",
       T::kDouble,
       "0.5",
       "an agent has arrived within this many metres of the goal object",
       0.1,
       5,
       {}},
      {"agent_radius",
       T::kDouble,
       "0.15",
       "collision radius of an agent (m)",
       0.05,
       0.4,
       {}},
      {"extra_doors",
       T::kInt,
       "2",
       "openings between rooms beyond the spanning tree of doors",
       0,
       100,
       {}},
      {"max_objects",
       T::kInt,
       "3",
       "furniture per room besides the goal, up to (1..max per room)",
       0,
       10,
       {}},
      {"spawn_dist_min",
       T::kDouble,
       "-1",
       "spawn curriculum: -1 none; otherwise agents start at most this many "
       "metres (shortest path) from the target at epochs <= curr_start, the "
       "limit rising linearly to the whole house at curr_end",
       -1,
       1000,
       {}},
      {"curr_start",
       T::kInt,
       "0",
       "epoch (update) at which the spawn curriculum starts to widen",
       0,
       100000000,
       {}},
      {"curr_end",
       T::kInt,
       "0",
       "epoch (update) from which agents spawn anywhere in the house",
       0,
       100000000,
       {}},
      {"fixed_house",
       T::kInt,
       "0",
       "0: a new house per episode; otherwise the seed of one house used by "
       "every episode",
       0,
       2147483647.0,
       {}},
  };
  return Params(std::move(defs), "house");
}

EnvRegistration house_registration() {
  return registration_of<HouseEnv>(
      "house",
      "first-person navigation in procedural multi-room houses (stands in "
      "for House3D, TarMAC 5.3): agents seeing ray-cast RGB frames find the "
      "goal object (fireplace)",
      house_params);
}

HouseEnv::HouseEnv(const Params& params, int num_envs)
    : renderer_(camera_from(params)) {
  if (num_envs < 1)
    throw InputError("house: number of environments must be >= 1");
  const int num_agents = checked_int(params, "num_agents", 1, kMaxAgents);
  const int max_steps = checked_int(params, "max_steps", 1, 1000000);
  const std::string goal = params.get_string("goal");
  goal_category_ = find_category(goal);
  if (goal_category_ < 0)
    bad("goal",
        "unknown category '" + goal + "' (known: " + category_list() + ")");
  reward_scale_ =
      static_cast<float>(checked_double(params, "reward_scale", 0, 1e6));
  arrival_bonus_ =
      static_cast<float>(checked_double(params, "arrival_bonus", 0, 1e6));
  arrive_dist_ = checked_double(params, "arrive_dist", 0.1, 5);
  radius_ = checked_double(params, "agent_radius", 0.05, 0.4);
  show_agents_ = params.get_bool("show_agents");
  gen_.goal_category = goal_category_;
  gen_.extra_doors = checked_int(params, "extra_doors", 0, 100);
  gen_.max_objects_per_room = checked_int(params, "max_objects", 0, 10);
  gen_.agent_radius = radius_;
  gen_.nav_cell = kNavCell;
  gen_.arrive_dist = arrive_dist_;
  spawn_dist_min_ = params.get_double("spawn_dist_min");
  curr_start_ = params.get_int("curr_start");
  curr_end_ = params.get_int("curr_end");
  if (spawn_dist_min_ != -1) {
    if (!(spawn_dist_min_ > 0))
      bad("spawn_dist_min", "must be -1 (no curriculum) or > 0 metres, got " +
                                std::to_string(spawn_dist_min_));
    // A curriculum with no length is almost certainly a forgotten curr_end,
    // not "no curriculum".
    if (curr_end_ <= curr_start_)
      bad("curr_end",
          "a spawn curriculum (spawn_dist_min > 0) needs curr_end (" +
              std::to_string(curr_end_) + ") > curr_start (" +
              std::to_string(curr_start_) + ")");
    spawn_frac_ = 0;
  }
  const int fixed_seed = params.get_int("fixed_house");
  if (fixed_seed < 0) bad("fixed_house", "must be >= 0");

  spec_.name = "house";
  spec_.num_envs = num_envs;
  spec_.max_agents = num_agents;
  spec_.num_actions = kNumActions;
  spec_.dense_dim = renderer_.frame_size() + kExtraFeatures;
  spec_.sparse_slots = 1;
  spec_.sparse_dim = kNumCategories;
  spec_.max_steps = max_steps;

  if (fixed_seed > 0) {
    Rng rng(static_cast<uint64_t>(fixed_seed));
    fixed_ = build_house(generate_house(gen_, rng));
  }
  allocate_buffers();
  const size_t agents = static_cast<size_t>(num_envs) * num_agents;
  x_.assign(agents, 0);
  y_.assign(agents, 0);
  heading_.assign(agents, 0);
  arrived_.assign(agents, 0);
  blocked_.assign(agents, 0);
  dist_.assign(agents, 0);
  start_dist_.assign(agents, 0);
  houses_.assign(num_envs, nullptr);
  rngs_.assign(num_envs, Rng());
  forwards_.assign(num_envs, 0);
  blocks_.assign(num_envs, 0);
  for (int e = 0; e < num_envs; ++e) reset(e, derive_seed(0, e));
}

std::shared_ptr<const HouseData> HouseEnv::build_house(
    HouseLayout layout) const {
  if (layout.goal() < 0)
    throw std::invalid_argument("house: the layout has no goal object");
  auto data = std::make_shared<HouseData>();
  data->layout = std::move(layout);
  data->grid = house_occupancy(data->layout, kNavCell, radius_);
  const HouseObject& goal = data->layout.objects()[data->layout.goal()];
  const std::vector<uint8_t> target =
      target_region(data->grid, goal, arrive_dist_);
  data->field = distance_field(data->grid, target);
  for (size_t k = 0; k < data->field.size(); ++k) {
    if (data->grid.free[k] && !target[k] && data->field[k] < kUnreachable)
      data->spawn_cells.push_back(static_cast<int>(k));
  }
  if (spawn_dist_min_ > 0) {
    data->spawn_by_dist = data->spawn_cells;
    // Ties broken by cell index keep the order independent of the sort.
    std::sort(data->spawn_by_dist.begin(), data->spawn_by_dist.end(),
              [&f = data->field](int a, int b) {
                return f[a] < f[b] || (f[a] == f[b] && a < b);
              });
  }
  return data;
}

void HouseEnv::reset(int e, uint64_t seed) {
  Rng& rng = rngs_[e];
  rng.seed(seed);
  houses_[e] = fixed_ ? fixed_ : build_house(generate_house(gen_, rng));
  const HouseData& h = *houses_[e];
  for (int i = 0; i < spec_.max_agents; ++i) {
    const size_t s = slot(e, i);
    // A house without spawn cells would be all target; generation always
    // leaves the rest of the house free.
    const int k = spawn_cell(h, rng);
    x_[s] = h.grid.center_x(k % h.grid.cols);
    y_[s] = h.grid.center_y(k / h.grid.cols);
    heading_[s] = static_cast<int32_t>(rng.below(kHeadings));
    dist_[s] = start_dist_[s] = goal_distance(e, x_[s], y_[s]);
    arrived_[s] = 0;
    blocked_[s] = 0;
    alive_[s] = 1;
    spawned_[s] = 1;
    reward_[s] = 0.f;
  }
  forwards_[e] = blocks_[e] = 0;
  done_[e] = 0;
  steps_[e] = 0;
  write_observations(e);
}

double HouseEnv::spawn_limit_of(const HouseData& h) const {
  if (spawn_frac_ >= 1 || h.spawn_by_dist.empty()) return kUnreachable;
  const double far = h.field[h.spawn_by_dist.back()];
  return std::min(far, spawn_dist_min_ +
                           spawn_frac_ * std::max(0.0, far - spawn_dist_min_));
}

int HouseEnv::spawn_cell(const HouseData& h, Rng& rng) const {
  if (h.spawn_cells.empty()) return 0;
  const double limit = spawn_limit_of(h);
  // The last stage draws exactly as without a curriculum, so evaluations of
  // curriculum runs see the same episodes as every other run.
  if (limit >= kUnreachable)
    return h
        .spawn_cells[rng.below(static_cast<uint32_t>(h.spawn_cells.size()))];
  const auto end =
      std::upper_bound(h.spawn_by_dist.begin(), h.spawn_by_dist.end(), limit,
                       [&h](double d, int k) { return d < h.field[k]; });
  // At least the nearest cell, for a limit inside the target's first ring.
  const auto n = std::max<ptrdiff_t>(1, end - h.spawn_by_dist.begin());
  return h.spawn_by_dist[rng.below(static_cast<uint32_t>(n))];
}

void HouseEnv::set_epoch(int epoch) {
  if (spawn_dist_min_ <= 0) return;
  if (epoch <= curr_start_) {
    spawn_frac_ = 0;
  } else if (epoch >= curr_end_) {
    spawn_frac_ = 1;
  } else {
    spawn_frac_ = static_cast<double>(epoch - curr_start_) /
                  static_cast<double>(curr_end_ - curr_start_);
  }
}

double HouseEnv::goal_distance(int e, double x, double y) const {
  const HouseData& h = *houses_[e];
  const double d = distance_at(h.grid, h.field, x, y);
  // Legal positions always have a free cell within two cells; the fallback
  // only guards against a layout set by a test hook.
  return d < kUnreachable ? d : 0.0;
}

bool HouseEnv::path_free(const HouseLayout& layout, double x0, double y0,
                         double x1, double y1) const {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(len / kPathStep)));
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    if (!layout.disc_free(x0 + t * (x1 - x0), y0 + t * (y1 - y0), radius_))
      return false;
  }
  return true;
}

void HouseEnv::step(const int32_t* actions) {
  check_actions(spec_, alive_.data(), done_.data(), actions, spec_.max_agents);
  const int n = spec_.max_agents;
  for (int e = 0; e < spec_.num_envs; ++e) {
    if (done_[e]) continue;
    const HouseData& h = *houses_[e];
    const HouseObject& goal = h.layout.objects()[h.layout.goal()];
    int arrived = 0;
    for (int i = 0; i < n; ++i) {
      const size_t s = slot(e, i);
      spawned_[s] = 0;
      reward_[s] = 0.f;
      if (arrived_[s]) {
        ++arrived;
        continue;
      }
      switch (actions[s]) {
        case kForward: {
          const double a = heading_[s] * (2 * kPi / kHeadings);
          const double nx = x_[s] + kStepLength * std::cos(a);
          const double ny = y_[s] + kStepLength * std::sin(a);
          ++forwards_[e];
          blocked_[s] = path_free(h.layout, x_[s], y_[s], nx, ny) ? 0 : 1;
          if (blocked_[s]) {
            ++blocks_[e];
          } else {
            x_[s] = nx;
            y_[s] = ny;
          }
          break;
        }
        case kLeft:
          heading_[s] = (heading_[s] + kHeadings - 1) % kHeadings;
          break;
        case kRight:
          heading_[s] = (heading_[s] + 1) % kHeadings;
          break;
        default:  // kStay; check_actions() rejected every other value
          break;
      }
      const double d = goal_distance(e, x_[s], y_[s]);
      float r = reward_scale_ * static_cast<float>(dist_[s] - d);
      dist_[s] = d;
      if (goal.distance(x_[s], y_[s]) <= arrive_dist_) {
        arrived_[s] = 1;
        r += arrival_bonus_;
        ++arrived;
      }
      reward_[s] = r;
    }
    if (++steps_[e] >= spec_.max_steps || arrived == n) done_[e] = 1;
    write_observations(e);
  }
}

Pose HouseEnv::pose(int e, int i) const {
  const size_t s = slot(e, i);
  return {x_[s], y_[s], heading_[s] * (2 * kPi / kHeadings)};
}

void HouseEnv::render_agent(int e, int i, float* out) const {
  std::vector<HouseObject> others;
  if (show_agents_) {
    for (int j = 0; j < spec_.max_agents; ++j) {
      if (j == i) continue;
      const size_t s = slot(e, j);
      HouseObject o;
      o.category = -1;
      o.shape = ObjectShape::kCylinder;
      o.cx = x_[s];
      o.cy = y_[s];
      o.hx = o.hy = radius_;
      o.height = kAgentHeight;
      o.color = kAgentColors[j % 4];
      others.push_back(o);
    }
  }
  renderer_.render(houses_[e]->layout, pose(e, i), others, out);
}

void HouseEnv::write_observations(int e) {
  const int frame = renderer_.frame_size();
  for (int i = 0; i < spec_.max_agents; ++i) {
    const size_t s = slot(e, i);
    float* dense = &dense_obs_[s * spec_.dense_dim];
    render_agent(e, i, dense);
    dense[frame] = arrived_[s] ? 1.f : 0.f;
    dense[frame + 1] = blocked_[s] ? 1.f : 0.f;
    sparse_index_[s] = goal_category_;
    sparse_weight_[s] = 1.f;
  }
}

std::vector<std::string> HouseEnv::episode_metric_names() const {
  return {"success",         "steps_taken",  "arrived_frac", "mean_final_dist",
          "mean_start_dist", "blocked_frac", "rooms"};
}

void HouseEnv::episode_metrics(int e, float* out) const {
  const int n = spec_.max_agents;
  int arrived = 0;
  double final_dist = 0, start_dist = 0;
  for (int i = 0; i < n; ++i) {
    const size_t s = slot(e, i);
    arrived += arrived_[s];
    final_dist += arrived_[s] ? 0.0 : dist_[s];
    start_dist += start_dist_[s];
  }
  out[0] = arrived == n ? 1.f : 0.f;
  out[1] = static_cast<float>(steps_[e]);
  out[2] = static_cast<float>(arrived) / static_cast<float>(n);
  out[3] = static_cast<float>(final_dist / n);
  out[4] = static_cast<float>(start_dist / n);
  out[5] =
      forwards_[e] > 0 ? static_cast<float>(blocks_[e]) / forwards_[e] : 0.f;
  out[6] = static_cast<float>(houses_[e]->layout.rooms().size());
}

void HouseEnv::agent_position(int e, int i, int* row, int* col) const {
  const size_t s = slot(e, i);
  *row = static_cast<int>(std::floor(y_[s] / kNavCell));
  *col = static_cast<int>(std::floor(x_[s] / kNavCell));
}

void HouseEnv::set_layout(int e, HouseLayout layout) {
  houses_[e] = build_house(std::move(layout));
  for (int i = 0; i < spec_.max_agents; ++i) {
    const size_t s = slot(e, i);
    dist_[s] = goal_distance(e, x_[s], y_[s]);
  }
  write_observations(e);
}

void HouseEnv::place_agent(int e, int i, double x, double y,
                           int heading_index) {
  if (e < 0 || e >= spec_.num_envs || i < 0 || i >= spec_.max_agents ||
      !houses_[e]->layout.disc_free(x, y, radius_)) {
    throw std::out_of_range("house place_agent: no agent (" +
                            std::to_string(e) + ", " + std::to_string(i) +
                            ") or (" + std::to_string(x) + ", " +
                            std::to_string(y) + ") is not free");
  }
  const size_t s = slot(e, i);
  x_[s] = x;
  y_[s] = y;
  heading_[s] = ((heading_index % kHeadings) + kHeadings) % kHeadings;
  dist_[s] = goal_distance(e, x, y);
  const HouseLayout& l = houses_[e]->layout;
  arrived_[s] = l.objects()[l.goal()].distance(x, y) <= arrive_dist_ ? 1 : 0;
  write_observations(e);
}

}  // namespace tarmac
