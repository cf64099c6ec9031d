#include "tarmac/envs/traffic_junction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/envs/tj_layout.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"
#include "test_util.h"

namespace tarmac {
namespace {

using testing_util::ThrowsInputError;

using Kv = std::vector<std::pair<std::string, std::string>>;

Params tj_params(const Kv& kv) {
  Params p = traffic_junction_params();
  for (const auto& [k, v] : kv) p.set(k, v);
  return p;
}

std::unique_ptr<TrafficJunctionEnv> make_tj(const Kv& kv, int num_envs = 1) {
  return std::make_unique<TrafficJunctionEnv>(tj_params(kv), num_envs);
}

std::vector<TjCell> cells(std::vector<std::pair<int, int>> rc) {
  std::vector<TjCell> out;
  for (auto [r, c] : rc) out.push_back({r, c});
  return out;
}

// The integers from `from` to `to`, both included, counting up or down.
std::vector<int> inclusive_range(int from, int to) {
  std::vector<int> out;
  const int step = to >= from ? 1 : -1;
  for (int i = from;; i += step) {
    out.push_back(i);
    if (i == to) break;
  }
  return out;
}

// The cells of column `col` from row `row_from` to row `row_to`, in order.
std::vector<TjCell> column(int col, int row_from, int row_to) {
  std::vector<TjCell> out;
  for (int r : inclusive_range(row_from, row_to)) out.push_back({r, col});
  return out;
}

// The cells of row `row` from column `col_from` to column `col_to`, in order.
std::vector<TjCell> row_cells(int row, int col_from, int col_to) {
  std::vector<TjCell> out;
  for (int c : inclusive_range(col_from, col_to)) out.push_back({row, c});
  return out;
}

std::vector<TjCell> concat(std::vector<std::vector<TjCell>> parts) {
  std::vector<TjCell> out;
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

int direction_of(TjCell a, TjCell b) {
  if (b.row == a.row - 1 && b.col == a.col) return kTjNorth;
  if (b.row == a.row + 1 && b.col == a.col) return kTjSouth;
  if (b.row == a.row && b.col == a.col + 1) return kTjEast;
  if (b.row == a.row && b.col == a.col - 1) return kTjWest;
  return -1;
}

// The episode metrics of env `e`: success, collisions, cars_spawned,
// cars_completed, mean_active.
std::array<float, 5> metrics_of(const BatchedEnv& env, int e) {
  std::array<float, 5> m;
  EXPECT_EQ(env.episode_metric_names().size(), m.size());
  env.episode_metrics(e, m.data());
  return m;
}

TEST(TjLayoutTest, RouteAndRoadCounts) {
  const TjLayout easy(TjDifficulty::kEasy), medium(TjDifficulty::kMedium),
      hard(TjDifficulty::kHard);
  EXPECT_EQ(easy.num_routes(), 2);
  EXPECT_EQ(medium.num_routes(), 12);
  EXPECT_EQ(hard.num_routes(), 56);
  EXPECT_EQ(easy.num_entries(), 2);
  EXPECT_EQ(medium.num_entries(), 4);
  EXPECT_EQ(hard.num_entries(), 8);
  EXPECT_EQ(easy.num_road_cells(), 13);
  EXPECT_EQ(medium.num_road_cells(), 52);
  EXPECT_EQ(hard.num_road_cells(), 128);
  for (int k = 0; k < medium.num_entries(); ++k)
    EXPECT_EQ(medium.routes_of_entry(k), 3);
  for (int k = 0; k < hard.num_entries(); ++k) {
    EXPECT_EQ(hard.routes_of_entry(k), 7);
    EXPECT_EQ(hard.first_route(k), 7 * k);
  }
}

TEST(TjLayoutTest, RoutesAreLegalWalks) {
  for (TjDifficulty d :
       {TjDifficulty::kEasy, TjDifficulty::kMedium, TjDifficulty::kHard}) {
    SCOPED_TRACE(tj_difficulty_name(d));
    const TjLayout layout(d);
    const int n = layout.size();
    std::set<std::vector<std::pair<int, int>>> distinct;
    for (int id = 0; id < layout.num_routes(); ++id) {
      SCOPED_TRACE("route " + std::to_string(id));
      const auto& route = layout.route(id);
      ASSERT_GE(route.size(), 2u);
      const int k = layout.route_entry(id);
      EXPECT_GE(id, layout.first_route(k));
      EXPECT_LT(id, layout.first_route(k) + layout.routes_of_entry(k));
      EXPECT_EQ(route.front(), layout.entry(k));
      std::set<std::pair<int, int>> seen;
      std::vector<std::pair<int, int>> key;
      int dir = layout.entry_dir(k);
      for (size_t j = 0; j < route.size(); ++j) {
        const TjCell c = route[j];
        ASSERT_TRUE(layout.in_grid(c.row, c.col));
        EXPECT_GE(layout.road_index(c.row, c.col), 0);
        EXPECT_TRUE(seen.insert({c.row, c.col}).second) << "repeated cell";
        key.push_back({c.row, c.col});
        if (j == 0) continue;
        dir = direction_of(route[j - 1], c);
        ASSERT_GE(dir, 0) << "not 4-connected";
        // Motion follows a lane of both cells (turns happen on junction cells,
        // which carry both a horizontal and a vertical lane).
        EXPECT_TRUE(layout.lane_dirs(c.row, c.col) & (1 << dir));
        const TjCell prev = route[j - 1];
        EXPECT_TRUE(layout.lane_dirs(prev.row, prev.col) & (1 << dir));
        if (j >= 2 && direction_of(route[j - 2], prev) != dir) {
          EXPECT_TRUE(layout.is_junction(prev.row, prev.col))
              << "turn outside a junction";
        }
      }
      // The last cell is on the border and the next move leaves the grid.
      const TjCell last = route.back();
      EXPECT_FALSE(
          layout.in_grid(last.row + tj_drow(dir), last.col + tj_dcol(dir)));
      EXPECT_TRUE(last.row == 0 || last.col == 0 || last.row == n - 1 ||
                  last.col == n - 1);
      EXPECT_TRUE(distinct.insert(key).second) << "duplicate route";
    }
  }
}

TEST(TjLayoutTest, EasyRoutesByHand) {
  const TjLayout easy(TjDifficulty::kEasy);
  EXPECT_EQ(easy.route(0), column(3, 0, 6));
  EXPECT_EQ(easy.route(1), row_cells(3, 0, 6));
  EXPECT_EQ(easy.road_index(0, 3), 0);
  EXPECT_EQ(easy.road_index(3, 0), 3);
  EXPECT_EQ(easy.road_index(3, 3), 6);
  EXPECT_EQ(easy.road_index(6, 3), 12);
  EXPECT_EQ(easy.road_index(0, 0), -1);
}

TEST(TjLayoutTest, MediumRoutesByHand) {
  const TjLayout m(TjDifficulty::kMedium);
  EXPECT_EQ(m.entry(0), (TjCell{0, 6}));
  EXPECT_EQ(m.entry(1), (TjCell{7, 0}));
  EXPECT_EQ(m.entry(2), (TjCell{13, 7}));
  EXPECT_EQ(m.entry(3), (TjCell{6, 13}));
  // Entry (0,6): straight, right, left.
  EXPECT_EQ(m.route(0), column(6, 0, 13));
  EXPECT_EQ(m.route(1), concat({column(6, 0, 6), row_cells(6, 5, 0)}));
  EXPECT_EQ(m.route(2), concat({column(6, 0, 7), row_cells(7, 7, 13)}));
  // Entry (7,0): right, left.
  EXPECT_EQ(m.route(4), concat({row_cells(7, 0, 6), column(6, 8, 13)}));
  EXPECT_EQ(m.route(5), concat({row_cells(7, 0, 7), column(7, 6, 0)}));
}

TEST(TjLayoutTest, HardRoutesByHand) {
  const TjLayout h(TjDifficulty::kHard);
  // Entry (0,4): straight-straight, right, left-straight.
  EXPECT_EQ(h.route(0), column(4, 0, 17));
  EXPECT_EQ(h.route(0).size(), 18u);
  EXPECT_EQ(h.route(3), cells({{0, 4},
                               {1, 4},
                               {2, 4},
                               {3, 4},
                               {4, 4},
                               {4, 3},
                               {4, 2},
                               {4, 1},
                               {4, 0}}));
  EXPECT_EQ(h.route(4), concat({column(4, 0, 5), row_cells(5, 5, 17)}));
  EXPECT_EQ(h.route(4).size(), 19u);
  // Entry (0,4), straight then left at the second junction, then straight
  // through the third.
  EXPECT_EQ(h.route(2), concat({column(4, 0, 13), row_cells(13, 5, 17)}));
  // Entry (0,12): its right turn meets the junction at cols 4-5, its left turn
  // exits directly.
  EXPECT_EQ(h.route(10), concat({column(12, 0, 4), row_cells(4, 11, 0)}));
  EXPECT_EQ(h.route(11),
            concat({column(12, 0, 4), row_cells(4, 11, 5), column(5, 3, 0)}));
  EXPECT_EQ(h.route(13), concat({column(12, 0, 5), row_cells(5, 13, 17)}));
  EXPECT_EQ(h.route(13).size(), 11u);

  const std::set<std::pair<int, int>> expected_exits = {
      {0, 5}, {0, 13}, {4, 0}, {12, 0}, {17, 4}, {17, 12}, {5, 17}, {13, 17}};
  std::set<std::pair<int, int>> exits;
  for (int id = 0; id < h.num_routes(); ++id)
    exits.insert({h.route(id).back().row, h.route(id).back().col});
  EXPECT_EQ(exits, expected_exits);
  const std::vector<TjCell> entries = cells(
      {{0, 4}, {0, 12}, {5, 0}, {13, 0}, {17, 5}, {17, 13}, {4, 17}, {12, 17}});
  for (int k = 0; k < 8; ++k) EXPECT_EQ(h.entry(k), entries[k]);
}

TEST(TrafficJunctionTest, ObservationSizes) {
  EXPECT_EQ(make_tj({{"difficulty", "easy"}})->spec().obs_dim(), 137);
  EXPECT_EQ(make_tj({{"difficulty", "medium"}})->spec().obs_dim(), 488);
  EXPECT_EQ(make_tj({{"difficulty", "hard"}})->spec().obs_dim(), 1172);
  auto env = make_tj({{"difficulty", "hard"}}, 3);
  const EnvSpec& s = env->spec();
  EXPECT_EQ(s.name, "traffic_junction");
  EXPECT_EQ(s.num_envs, 3);
  EXPECT_EQ(s.max_agents, 20);
  EXPECT_EQ(s.num_actions, 2);
  EXPECT_EQ(s.dense_dim, 2);
  EXPECT_EQ(s.sparse_slots, 18);
  EXPECT_EQ(s.sparse_dim, 9 * 130);
  EXPECT_EQ(s.max_steps, 80);
  auto wide = make_tj({{"difficulty", "easy"}, {"vision", "2"}});
  EXPECT_EQ(wide->spec().sparse_slots, 50);
  EXPECT_EQ(wide->spec().sparse_dim, 25 * 15);
}

TEST(TrafficJunctionTest, RegistryCreates) {
  Params p = env_params("traffic_junction");
  p.set("difficulty", "medium");
  auto env = make_env("traffic_junction", p, 2);
  EXPECT_EQ(env->spec().max_agents, 10);
  EXPECT_EQ(env->spec().max_steps, 40);
}

TEST(TrafficJunctionTest, InactiveCarsObserveZeros) {
  auto env = make_tj({{"difficulty", "medium"}});
  env->reset(0, 1);
  const EnvSpec& s = env->spec();
  for (int i = 0; i < s.max_agents; ++i) EXPECT_EQ(env->alive()[i], 0);
  for (int j = 0; j < s.max_agents * s.dense_dim; ++j)
    EXPECT_EQ(env->dense_obs()[j], 0.f);
  for (int j = 0; j < s.max_agents * s.sparse_slots; ++j) {
    EXPECT_EQ(env->sparse_weight()[j], 0.f);
    EXPECT_GE(env->sparse_index()[j], 0);
    EXPECT_LT(env->sparse_index()[j], s.sparse_dim);
  }
}

TEST(TrafficJunctionTest, HandWorkedObservation) {
  auto env = make_tj({{"difficulty", "easy"}, {"p_arrive", "0"}});
  env->reset(0, 1);
  // Car 0 on route 1 (from the left) at (3,3), car 1 on route 0 (from the top)
  // at (2,3).
  env->place_car(0, 0, 1, 3, 0);
  env->place_car(0, 1, 0, 2, 0);
  const int slots = env->spec().sparse_slots;
  const int v = 15, outside = 13, count = 14;
  // Window of (3,3): (2,2) (2,3) (2,4) / (3,2) (3,3) (3,4) / (4,2) (4,3) (4,4).
  const int classes0[9] = {outside, 2, outside, 5, 6, 7, outside, 10, outside};
  const float cars0[9] = {0, 1, 0, 0, 1, 0, 0, 0, 0};
  // Window of (2,3): (1,2) (1,3) (1,4) / (2,2) (2,3) (2,4) / (3,2) (3,3) (3,4).
  const int classes1[9] = {outside, 1, outside, outside, 2, outside, 5, 6, 7};
  const float cars1[9] = {0, 0, 0, 0, 1, 0, 0, 1, 0};
  for (int w = 0; w < 9; ++w) {
    EXPECT_EQ(env->sparse_index()[2 * w], w * v + classes0[w]);
    EXPECT_EQ(env->sparse_index()[2 * w + 1], w * v + count);
    EXPECT_EQ(env->sparse_weight()[2 * w], 1.f);
    EXPECT_EQ(env->sparse_weight()[2 * w + 1], cars0[w]);
    EXPECT_EQ(env->sparse_index()[slots + 2 * w], w * v + classes1[w]);
    EXPECT_EQ(env->sparse_weight()[slots + 2 * w + 1], cars1[w]);
  }
  EXPECT_EQ(env->dense_obs()[0], 0.f);  // last action
  EXPECT_EQ(env->dense_obs()[1], 1.f);  // route 1 of 2
  EXPECT_EQ(env->dense_obs()[2], 0.f);
  EXPECT_EQ(env->dense_obs()[3], 0.f);  // route 0
  int row, col;
  env->agent_position(0, 0, &row, &col);
  EXPECT_EQ(row, 3);
  EXPECT_EQ(col, 3);
  env->agent_position(0, 2, &row, &col);
  EXPECT_EQ(row, -1);
  EXPECT_EQ(col, -1);

  // A car on the entry cell (0,3) sees padding above the grid as "outside".
  env->reset(0, 1);
  env->place_car(0, 0, 0, 0, 0);
  const int classes2[9] = {outside, outside, outside, outside, 0,
                           outside, outside, 1,       outside};
  for (int w = 0; w < 9; ++w) {
    EXPECT_EQ(env->sparse_index()[2 * w], w * v + classes2[w]);
    EXPECT_EQ(env->sparse_weight()[2 * w + 1], w == 4 ? 1.f : 0.f);
  }
  // After braking, the last action feature is 1.
  const int32_t brake[5] = {1, 0, 0, 0, 0};
  env->step(brake);
  EXPECT_EQ(env->dense_obs()[0], 1.f);
}

TEST(TrafficJunctionTest, BothEntriesSpawnOnFirstStep) {
  auto env = make_tj({{"difficulty", "easy"}, {"p_arrive", "1"}});
  env->reset(0, 3);
  const int32_t gas[5] = {0, 0, 0, 0, 0};
  env->step(gas);
  int active = 0;
  std::set<std::pair<int, int>> where;
  for (int i = 0; i < 5; ++i) {
    if (!env->alive()[i]) continue;
    ++active;
    int r, c;
    env->agent_position(0, i, &r, &c);
    where.insert({r, c});
    EXPECT_EQ(env->car_tau(0, i), 0);
    EXPECT_EQ(env->car_route_position(0, i), 0);
    EXPECT_EQ(env->reward()[i], 0.f);
  }
  EXPECT_EQ(active, 2);
  EXPECT_EQ(where, (std::set<std::pair<int, int>>{{0, 3}, {3, 0}}));
  const std::array<float, 5> m = metrics_of(*env, 0);
  EXPECT_EQ(m[2], 2.f);  // cars_spawned
  EXPECT_EQ(m[4], 2.f);  // mean_active
}

TEST(TrafficJunctionTest, SpawningNeverExceedsMaxAgents) {
  for (const Kv& kv :
       {Kv{{"difficulty", "hard"}, {"p_arrive", "1"}},
        Kv{{"difficulty", "medium"}, {"p_arrive", "1"}, {"max_agents", "3"}},
        Kv{{"difficulty", "easy"}, {"p_arrive", "1"}, {"max_steps", "200"}}}) {
    auto env = make_tj(kv, 4);
    const int n = env->spec().max_agents;
    Rng rng(5);
    std::vector<int32_t> actions(4 * n);
    int max_seen = 0;
    for (int e = 0; e < 4; ++e) env->reset(e, 100 + e);
    while (!env->done()[0]) {
      for (auto& a : actions) a = static_cast<int32_t>(rng.below(2));
      env->step(actions.data());
      for (int e = 0; e < 4; ++e) {
        int active = 0;
        for (int i = 0; i < n; ++i) active += env->alive()[e * n + i];
        EXPECT_LE(active, n);
        max_seen = std::max(max_seen, active);
      }
    }
    EXPECT_EQ(max_seen, n);
  }
}

TEST(TrafficJunctionTest, TimePenalty) {
  auto env = make_tj({{"difficulty", "easy"}, {"p_arrive", "0"}});
  env->reset(0, 1);
  env->place_car(0, 2, 0, 0, 3);
  const int32_t gas[5] = {0, 0, 0, 0, 0};
  env->step(gas);
  EXPECT_NEAR(env->reward()[2], -0.04f, 1e-6);
  EXPECT_EQ(env->car_tau(0, 2), 4);
  EXPECT_EQ(env->car_route_position(0, 2), 1);
  const int32_t brake[5] = {0, 0, 1, 0, 0};
  env->step(brake);
  EXPECT_NEAR(env->reward()[2], -0.05f, 1e-6);
  EXPECT_EQ(env->car_route_position(0, 2), 1);
  const std::array<float, 5> m = metrics_of(*env, 0);
  EXPECT_EQ(m[0], 1.f);
  EXPECT_EQ(m[1], 0.f);
}

TEST(TrafficJunctionTest, CollisionPenaltyAndFailure) {
  auto env = make_tj({{"difficulty", "easy"}, {"p_arrive", "0"}});
  env->reset(0, 1);
  env->place_car(0, 0, 0, 2, 5);  // (2,3), moving down
  env->place_car(0, 1, 1, 2, 1);  // (3,2), moving right
  const int32_t gas[5] = {0, 0, 0, 0, 0};
  env->step(gas);
  EXPECT_NEAR(env->reward()[0], -10.06f, 1e-5);
  EXPECT_NEAR(env->reward()[1], -10.02f, 1e-5);
  std::array<float, 5> m = metrics_of(*env, 0);
  EXPECT_EQ(m[0], 0.f);
  EXPECT_EQ(m[1], 2.f);
  // Both cars report 2 cars on their own (shared) cell.
  EXPECT_EQ(env->sparse_weight()[2 * 4 + 1], 2.f);
  // Moving apart does not restore success.
  env->step(gas);
  EXPECT_NEAR(env->reward()[0], -0.07f, 1e-5);
  m = metrics_of(*env, 0);
  EXPECT_EQ(m[0], 0.f);
  EXPECT_EQ(m[1], 2.f);
}

TEST(TrafficJunctionTest, SpawnOntoOccupiedEntryCollides) {
  auto env =
      make_tj({{"difficulty", "easy"}, {"p_arrive", "1"}, {"max_agents", "2"}});
  env->reset(0, 1);
  env->place_car(0, 0, 0, 0, 0);  // sits on entry (0,3)
  const int32_t brake[2] = {1, 1};
  env->step(
      brake);  // entry 0 spawns car 1 on (0,3); entry 1 finds the grid full
  EXPECT_EQ(env->alive()[1], 1);
  EXPECT_EQ(env->car_route(0, 1), 0);
  EXPECT_NEAR(env->reward()[0], -10.01f, 1e-5);
  EXPECT_NEAR(env->reward()[1], -10.f, 1e-5);
  const std::array<float, 5> m = metrics_of(*env, 0);
  EXPECT_EQ(m[0], 0.f);
}

TEST(TrafficJunctionTest, ExitingCarBecomesInactive) {
  auto env = make_tj({{"difficulty", "easy"}, {"p_arrive", "0"}});
  env->reset(0, 1);
  env->place_car(0, 4, 1, 6, 7);  // last cell (3,6) of route 1
  const int32_t gas[5] = {0, 0, 0, 0, 0};
  env->step(gas);
  EXPECT_EQ(env->alive()[4], 0);
  EXPECT_EQ(env->reward()[4], 0.f);
  EXPECT_EQ(env->car_tau(0, 4), 0);
  EXPECT_EQ(env->car_route(0, 4), -1);
  EXPECT_EQ(env->car_route_position(0, 4), -1);
  int r, c;
  env->agent_position(0, 4, &r, &c);
  EXPECT_EQ(r, -1);
  EXPECT_EQ(c, -1);
  const int slots = env->spec().sparse_slots;
  for (int j = 0; j < slots; ++j)
    EXPECT_EQ(env->sparse_weight()[4 * slots + j], 0.f);
  EXPECT_EQ(env->dense_obs()[8], 0.f);
  EXPECT_EQ(env->dense_obs()[9], 0.f);
  const std::array<float, 5> m = metrics_of(*env, 0);
  EXPECT_EQ(m[3], 1.f);  // cars_completed
  EXPECT_EQ(m[0], 1.f);
}

TEST(TrafficJunctionTest, EpisodeLengthAndDone) {
  auto env = make_tj(
      {{"difficulty", "easy"}, {"max_steps", "5"}, {"p_arrive", "1"}}, 2);
  env->reset(0, 1);
  env->reset(1, 2);
  std::vector<int32_t> gas(10, 0);
  for (int t = 1; t <= 5; ++t) {
    EXPECT_EQ(env->done()[0], 0);
    env->step(gas.data());
    EXPECT_EQ(env->steps(0), t);
  }
  EXPECT_EQ(env->done()[0], 1);
  EXPECT_EQ(env->done()[1], 1);
  // Finished environments are ignored.
  std::vector<float> reward(env->reward(), env->reward() + 10);
  env->step(gas.data());
  EXPECT_EQ(env->steps(0), 5);
  EXPECT_EQ(std::vector<float>(env->reward(), env->reward() + 10), reward);
  env->reset(0, 1);
  EXPECT_EQ(env->done()[0], 0);
  EXPECT_EQ(env->steps(0), 0);
  EXPECT_EQ(env->done()[1], 1);
}

TEST(TrafficJunctionTest, SuccessIffNoCollision) {
  auto env = make_tj({{"difficulty", "medium"}, {"p_arrive", "0.05"}}, 8);
  const int n = env->spec().max_agents;
  Rng rng(9);
  std::vector<int32_t> actions(8 * n);
  int failures = 0, successes = 0;
  for (int round = 0; round < 5; ++round) {
    for (int e = 0; e < 8; ++e) env->reset(e, derive_seed(round, e));
    std::vector<int> collided(8, 0), hits(8, 0);
    while (!env->done()[0]) {
      for (auto& a : actions) a = rng.uniform() < 0.7 ? 0 : 1;
      env->step(actions.data());
      for (int e = 0; e < 8; ++e) {
        for (int i = 0; i < n; ++i) {
          if (env->reward()[e * n + i] <= -5.f) {
            collided[e] = 1;
            ++hits[e];
          }
        }
      }
    }
    for (int e = 0; e < 8; ++e) {
      const std::array<float, 5> m = metrics_of(*env, e);
      EXPECT_EQ(m[0], collided[e] ? 0.f : 1.f);
      EXPECT_EQ(m[1], static_cast<float>(hits[e]));
      EXPECT_GT(m[2], 0.f);
      (collided[e] ? failures : successes)++;
    }
  }
  EXPECT_GT(failures, 0);
  EXPECT_GT(successes, 0);
}

struct Snapshot {
  std::vector<float> dense, weight, reward;
  std::vector<int64_t> index;
  std::vector<uint8_t> alive, done;
  bool operator==(const Snapshot& o) const {
    return dense == o.dense && weight == o.weight && reward == o.reward &&
           index == o.index && alive == o.alive && done == o.done;
  }
};

// Buffers of env e of `env`.
Snapshot snapshot(const BatchedEnv& env, int e) {
  const EnvSpec& s = env.spec();
  const int n = s.max_agents;
  Snapshot out;
  out.dense.assign(env.dense_obs() + e * n * s.dense_dim,
                   env.dense_obs() + (e + 1) * n * s.dense_dim);
  out.weight.assign(env.sparse_weight() + e * n * s.sparse_slots,
                    env.sparse_weight() + (e + 1) * n * s.sparse_slots);
  out.index.assign(env.sparse_index() + e * n * s.sparse_slots,
                   env.sparse_index() + (e + 1) * n * s.sparse_slots);
  out.reward.assign(env.reward() + e * n, env.reward() + (e + 1) * n);
  out.alive.assign(env.alive() + e * n, env.alive() + (e + 1) * n);
  out.done.assign(env.done() + e, env.done() + e + 1);
  return out;
}

TEST(TrafficJunctionTest, DeterministicPerSeed) {
  // Env 1 of a batch of 3 must replay env 0 of a single batch, whatever the
  // other envs do.
  auto a = make_tj({{"difficulty", "hard"}, {"p_arrive", "0.3"}}, 1);
  auto b = make_tj({{"difficulty", "hard"}, {"p_arrive", "0.3"}}, 3);
  auto c = make_tj({{"difficulty", "hard"}, {"p_arrive", "0.3"}}, 1);
  const int n = a->spec().max_agents;
  a->reset(0, 42);
  b->reset(0, 7);
  b->reset(1, 42);
  b->reset(2, 9);
  c->reset(0, 43);
  Rng rng(1), other(2);
  std::vector<int32_t> act_a(n), act_b(3 * n);
  bool differs = false;
  while (!a->done()[0]) {
    for (int i = 0; i < n; ++i) act_a[i] = static_cast<int32_t>(rng.below(2));
    for (int i = 0; i < 3 * n; ++i)
      act_b[i] = static_cast<int32_t>(other.below(2));
    std::copy(act_a.begin(), act_a.end(), act_b.begin() + n);
    a->step(act_a.data());
    b->step(act_b.data());
    c->step(act_a.data());
    ASSERT_TRUE(snapshot(*a, 0) == snapshot(*b, 1)) << "step " << a->steps(0);
    differs = differs || !(snapshot(*a, 0) == snapshot(*c, 0));
  }
  EXPECT_TRUE(b->done()[1]);
  EXPECT_TRUE(differs);
  EXPECT_EQ(metrics_of(*a, 0), metrics_of(*b, 1));
}

TEST(TrafficJunctionTest, Curriculum) {
  auto env = make_tj({{"p_arrive", "0.3"},
                      {"p_arrive_min", "0.1"},
                      {"curr_start", "10"},
                      {"curr_end", "20"}});
  EXPECT_DOUBLE_EQ(env->arrival_rate(), 0.1);
  env->set_epoch(0);
  EXPECT_NEAR(env->arrival_rate(), 0.1, 1e-12);
  env->set_epoch(11);
  EXPECT_NEAR(env->arrival_rate(), 0.12, 1e-12);
  env->set_epoch(15);
  EXPECT_NEAR(env->arrival_rate(), 0.2, 1e-12);
  env->set_epoch(20);
  EXPECT_NEAR(env->arrival_rate(), 0.3, 1e-12);
  env->set_epoch(500);
  EXPECT_NEAR(env->arrival_rate(), 0.3, 1e-12);

  auto q =
      make_tj({{"p_arrive", "0.25"}, {"p_arrive_min", "0"}, {"curr_end", "3"}});
  q->set_epoch(1);  // 0.0833 -> 0.08
  EXPECT_NEAR(q->arrival_rate(), 0.08, 1e-12);
  q->set_epoch(2);  // 0.1667 -> 0.16
  EXPECT_NEAR(q->arrival_rate(), 0.16, 1e-12);

  auto none = make_tj({{"difficulty", "medium"}});
  none->set_epoch(100);
  EXPECT_DOUBLE_EQ(none->arrival_rate(), 0.2);
}

// Succeeds when building a Traffic Junction with `kv` is an InputError naming
// `key`.
::testing::AssertionResult make_tj_rejects(const Kv& kv,
                                           const std::string& key) {
  return ThrowsInputError([&] { make_tj(kv); }, key);
}

TEST(TrafficJunctionTest, ParameterValidation) {
  Params p = traffic_junction_params();
  EXPECT_TRUE(
      ThrowsInputError([&] { p.set("difficulty", "extreme"); }, "difficulty"));
  EXPECT_TRUE(ThrowsInputError([&] { p.set("p_arrive", "2"); }, "p_arrive"));
  EXPECT_TRUE(ThrowsInputError([&] { p.set("bogus", "1"); }, "bogus"));
  EXPECT_TRUE(ThrowsInputError([&] { p.set("vision", "4"); }, "vision"));
  EXPECT_TRUE(make_tj_rejects({{"p_arrive", "-0.5"}}, "p_arrive"));
  EXPECT_TRUE(
      make_tj_rejects({{"curr_start", "5"}, {"curr_end", "2"}}, "curr_end"));
  EXPECT_TRUE(make_tj_rejects(
      {{"p_arrive", "0.3"}, {"p_arrive_min", "0.5"}, {"curr_end", "10"}},
      "p_arrive_min"));
  // Preset p_arrive (hard: 0.05) is the upper end of the curriculum.
  EXPECT_TRUE(make_tj_rejects(
      {{"difficulty", "hard"}, {"p_arrive_min", "0.1"}, {"curr_end", "10"}},
      "p_arrive_min"));
  EXPECT_TRUE(make_tj_rejects({{"p_arrive_min", "0.1"}}, "curr_end"));
  EXPECT_TRUE(ThrowsInputError(
      [&] { make_env("traffic_junction", traffic_junction_params(), 0); },
      "number of environments"));
  EXPECT_NO_THROW(make_tj({{"max_agents", "7"}, {"vision", "0"}}));
}

}  // namespace
}  // namespace tarmac
