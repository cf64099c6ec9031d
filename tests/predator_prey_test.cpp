// Predator-Prey rules on hand-worked cases: presets, movement and clamping,
// freezing, each reward mode, termination, observation encoding, determinism.
#include "tarmac/envs/predator_prey.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

std::unique_ptr<PredatorPreyEnv> make_pp(
    const std::vector<std::pair<std::string, std::string>>& kv,
    int num_envs = 1) {
  Params p = predator_prey_params();
  for (const auto& [k, v] : kv) p.set(k, v);
  return std::make_unique<PredatorPreyEnv>(p, num_envs);
}

std::pair<int, int> pos(const PredatorPreyEnv& env, int e, int i) {
  int r, c;
  env.agent_position(e, i, &r, &c);
  return {r, c};
}

TEST(PredatorPrey, PresetsAndSizes) {
  auto easy = make_pp({});
  EXPECT_EQ(easy->spec().max_agents, 3);
  EXPECT_EQ(easy->dim(), 5);
  EXPECT_EQ(easy->vision(), 0);
  EXPECT_EQ(easy->spec().max_steps, 20);
  EXPECT_EQ(easy->spec().num_actions, 5);
  EXPECT_EQ(easy->spec().dense_dim, 0);
  EXPECT_EQ(easy->spec().sparse_slots, 3);
  EXPECT_EQ(easy->spec().sparse_dim, 28);
  auto medium = make_pp({{"difficulty", "medium"}});
  EXPECT_EQ(medium->spec().max_agents, 5);
  EXPECT_EQ(medium->dim(), 10);
  EXPECT_EQ(medium->spec().max_steps, 40);
  EXPECT_EQ(medium->spec().sparse_dim, 9 * 103);
  auto hard = make_pp({{"difficulty", "hard"}});
  EXPECT_EQ(hard->spec().max_agents, 10);
  EXPECT_EQ(hard->spec().max_steps, 80);
  EXPECT_EQ(hard->spec().sparse_dim, 9 * 403);
  EXPECT_EQ(hard->spec().sparse_slots, 27);
  auto custom = make_pp({{"difficulty", "hard"},
                         {"predators", "2"},
                         {"dim", "4"},
                         {"vision", "2"},
                         {"max_steps", "7"},
                         {"prey_comm", "true"}});
  EXPECT_EQ(custom->spec().max_agents, 3);
  EXPECT_EQ(custom->num_predators(), 2);
  EXPECT_EQ(custom->spec().max_steps, 7);
  EXPECT_EQ(custom->spec().sparse_dim, 25 * 19);
}

TEST(PredatorPrey, RegisteredAndValidated) {
  auto env = make_env("predator_prey", env_params("predator_prey"), 2);
  EXPECT_EQ(env->spec().name, "predator_prey");
  Params p = predator_prey_params();
  EXPECT_THROW(p.set("mode", "selfish"), InputError);
  EXPECT_THROW(p.set("vision", "9"), InputError);
  p.set("dim", "2");
  p.set("predators", "4");  // 4 predators + prey > 4 cells
  EXPECT_THROW(PredatorPreyEnv(p, 1), InputError);
}

TEST(PredatorPrey, ResetPlacesEveryoneOnDistinctCells) {
  auto env = make_pp({{"difficulty", "hard"}}, 8);
  for (int e = 0; e < 8; ++e) {
    env->reset(e, 100 + e);
    std::set<std::pair<int, int>> cells;
    for (int i = 0; i < 10; ++i) cells.insert(pos(*env, e, i));
    int r, c;
    env->prey_position(e, &r, &c);
    cells.insert({r, c});
    EXPECT_EQ(cells.size(), 11u);
    for (int i = 0; i < 10; ++i) {
      EXPECT_TRUE(env->alive()[e * 10 + i]);
      EXPECT_TRUE(env->spawned()[e * 10 + i]);
    }
  }
}

TEST(PredatorPrey, MovesAndClampsAtWalls) {
  auto env = make_pp({{"predators", "2"}, {"dim", "3"}, {"max_steps", "50"}});
  env->place_prey(0, 2, 2);
  env->place_predator(0, 0, 0, 0);
  env->place_predator(0, 1, 1, 1);
  // Agent 0 in the corner: up and left are clamped. Agent 1 goes around.
  const std::vector<std::vector<int32_t>> script = {
      {PredatorPreyEnv::kUp, PredatorPreyEnv::kUp},
      {PredatorPreyEnv::kLeft, PredatorPreyEnv::kLeft},
      {PredatorPreyEnv::kRight, PredatorPreyEnv::kDown},
      {PredatorPreyEnv::kDown, PredatorPreyEnv::kStay},
      {PredatorPreyEnv::kStay, PredatorPreyEnv::kRight}};
  const std::vector<std::pair<int, int>> want0 = {
      {0, 0}, {0, 0}, {0, 1}, {1, 1}, {1, 1}};
  const std::vector<std::pair<int, int>> want1 = {
      {0, 1}, {0, 0}, {1, 0}, {1, 0}, {1, 1}};
  for (size_t t = 0; t < script.size(); ++t) {
    env->step(script[t].data());
    EXPECT_EQ(pos(*env, 0, 0), want0[t]) << "step " << t;
    EXPECT_EQ(pos(*env, 0, 1), want1[t]) << "step " << t;
    EXPECT_FLOAT_EQ(env->reward()[0], -0.05f);
  }
  // Clamping at the far walls.
  env->place_predator(0, 0, 2, 0);
  const int32_t down_left[2] = {PredatorPreyEnv::kDown, PredatorPreyEnv::kStay};
  env->step(down_left);
  EXPECT_EQ(pos(*env, 0, 0), std::make_pair(2, 0));
  env->place_predator(0, 0, 0, 2);
  const int32_t right[2] = {PredatorPreyEnv::kRight, PredatorPreyEnv::kStay};
  env->step(right);
  EXPECT_EQ(pos(*env, 0, 0), std::make_pair(0, 2));
  const int32_t bad[2] = {5, 0};
  EXPECT_THROW(env->step(bad), std::out_of_range);
}

TEST(PredatorPrey, PredatorOnPreyFreezesAndMixedRewards) {
  auto env = make_pp({{"predators", "2"}, {"dim", "4"}});
  env->place_prey(0, 1, 1);
  env->place_predator(0, 0, 0, 1);
  env->place_predator(0, 1, 3, 3);
  const int32_t a1[2] = {PredatorPreyEnv::kDown, PredatorPreyEnv::kUp};
  env->step(a1);
  EXPECT_EQ(pos(*env, 0, 0), std::make_pair(1, 1));
  EXPECT_TRUE(env->frozen(0, 0));
  EXPECT_FALSE(env->frozen(0, 1));
  EXPECT_FLOAT_EQ(env->reward()[0], 0.05f);
  EXPECT_FLOAT_EQ(env->reward()[1], -0.05f);
  EXPECT_FALSE(env->done()[0]);
  // The frozen predator ignores its action and keeps earning.
  const int32_t a2[2] = {PredatorPreyEnv::kRight, PredatorPreyEnv::kLeft};
  env->step(a2);
  EXPECT_EQ(pos(*env, 0, 0), std::make_pair(1, 1));
  EXPECT_EQ(pos(*env, 0, 1), std::make_pair(2, 2));
  EXPECT_FLOAT_EQ(env->reward()[0], 0.05f);
  float m[2];
  env->episode_metrics(0, m);
  EXPECT_EQ(m[0], 0.f);
  EXPECT_EQ(m[1], 2.f);
  const int32_t a3[2] = {PredatorPreyEnv::kStay, PredatorPreyEnv::kUp};
  env->step(a3);
  const int32_t a4[2] = {PredatorPreyEnv::kStay, PredatorPreyEnv::kLeft};
  env->step(a4);
  EXPECT_FLOAT_EQ(env->reward()[1], 0.05f);
  EXPECT_TRUE(env->done()[0]);
  env->episode_metrics(0, m);
  EXPECT_EQ(m[0], 1.f);
  EXPECT_EQ(m[1], 4.f);
  EXPECT_EQ(env->steps(0), 4);
  // A finished env does not move any more.
  env->step(a3);
  EXPECT_EQ(env->steps(0), 4);
}

TEST(PredatorPrey, MixedOnPreyRewardIsAParameter) {
  auto env =
      make_pp({{"predators", "2"}, {"dim", "4"}, {"on_prey_reward", "0"}});
  env->place_prey(0, 0, 0);
  env->place_predator(0, 0, 0, 1);
  env->place_predator(0, 1, 3, 3);
  const int32_t a[2] = {PredatorPreyEnv::kLeft, PredatorPreyEnv::kStay};
  env->step(a);
  EXPECT_FLOAT_EQ(env->reward()[0], 0.f);
}

// Three predators, two reach the prey on the same step, the third does not.
std::vector<float> two_arrive_rewards(const std::string& mode) {
  auto env = make_pp({{"dim", "5"}, {"mode", mode}, {"prey_comm", "true"}});
  env->place_prey(0, 2, 2);
  env->place_predator(0, 0, 1, 2);
  env->place_predator(0, 1, 2, 3);
  env->place_predator(0, 2, 4, 4);
  // Before anyone arrives, the prey earns.
  const int32_t wait[4] = {4, 4, 4, 0};
  env->step(wait);
  EXPECT_FLOAT_EQ(env->reward()[3], 0.05f) << mode;
  const int32_t go[4] = {PredatorPreyEnv::kDown, PredatorPreyEnv::kLeft,
                         PredatorPreyEnv::kStay, PredatorPreyEnv::kUp};
  env->step(go);
  EXPECT_EQ(pos(*env, 0, 3), std::make_pair(2, 2)) << "the prey never moves";
  return {env->reward()[0], env->reward()[1], env->reward()[2],
          env->reward()[3]};
}

TEST(PredatorPrey, RewardModes) {
  const auto mixed = two_arrive_rewards("mixed");
  EXPECT_FLOAT_EQ(mixed[0], 0.05f);
  EXPECT_FLOAT_EQ(mixed[1], 0.05f);
  EXPECT_FLOAT_EQ(mixed[2], -0.05f);
  EXPECT_FLOAT_EQ(mixed[3], 0.f);
  const auto coop = two_arrive_rewards("cooperative");
  EXPECT_FLOAT_EQ(coop[0], 0.1f);
  EXPECT_FLOAT_EQ(coop[1], 0.1f);
  EXPECT_FLOAT_EQ(coop[2], -0.05f);
  EXPECT_FLOAT_EQ(coop[3], 0.f);
  const auto comp = two_arrive_rewards("competitive");
  EXPECT_FLOAT_EQ(comp[0], 0.025f);
  EXPECT_FLOAT_EQ(comp[1], 0.025f);
  EXPECT_FLOAT_EQ(comp[2], -0.05f);
  EXPECT_FLOAT_EQ(comp[3], 0.f);
}

TEST(PredatorPrey, EndsAtMaxSteps) {
  auto env = make_pp({{"max_steps", "3"}});
  env->place_prey(0, 0, 0);
  env->place_predator(0, 0, 4, 4);
  env->place_predator(0, 1, 4, 3);
  env->place_predator(0, 2, 3, 4);
  const int32_t stay[3] = {4, 4, 4};
  for (int t = 0; t < 3; ++t) {
    EXPECT_FALSE(env->done()[0]);
    env->step(stay);
  }
  EXPECT_TRUE(env->done()[0]);
  float m[2];
  env->episode_metrics(0, m);
  EXPECT_EQ(m[0], 0.f);
  EXPECT_EQ(m[1], 3.f);
}

TEST(PredatorPrey, ObservationEncoding) {
  // dim 3, vision 1: V = 9 + 3 = 12, W = 9.
  auto env = make_pp({{"predators", "2"},
                      {"dim", "3"},
                      {"vision", "1"},
                      {"prey_comm", "true"}});
  env->place_prey(0, 1, 1);
  env->place_predator(0, 0, 0, 0);
  env->place_predator(0, 1, 0, 1);
  const int slots = env->spec().sparse_slots;
  ASSERT_EQ(slots, 27);
  const int64_t* idx = env->sparse_index();
  const float* wt = env->sparse_weight();
  // Predator 0 at (0, 0): window rows -1..1, cols -1..1.
  // w = 0..2 (row -1) and w = 3, 6 (col -1) are outside: class 9.
  for (int w : {0, 1, 2, 3, 6}) {
    EXPECT_EQ(idx[3 * w], w * 12 + 9) << w;
    EXPECT_EQ(wt[3 * w], 1.f);
    EXPECT_EQ(wt[3 * w + 1], 0.f);
    EXPECT_EQ(wt[3 * w + 2], 0.f);
  }
  // w = 4 is its own cell (0, 0) = class 0 with one predator (itself).
  EXPECT_EQ(idx[12], 4 * 12 + 0);
  EXPECT_EQ(idx[14], 4 * 12 + 11);
  EXPECT_EQ(wt[14], 1.f);
  // w = 5 is (0, 1): class 1, predator 1 on it.
  EXPECT_EQ(idx[15], 5 * 12 + 1);
  EXPECT_EQ(wt[17], 1.f);
  // w = 8 is (1, 1): class 4, the prey.
  EXPECT_EQ(idx[24], 8 * 12 + 4);
  EXPECT_EQ(idx[25], 8 * 12 + 10);
  EXPECT_EQ(wt[25], 1.f);
  EXPECT_EQ(wt[26], 0.f);
  // The prey slot (2) sees both predators in its top row and itself centred.
  const int64_t* pidx = idx + 2 * slots;
  const float* pwt = wt + 2 * slots;
  EXPECT_EQ(pidx[0], 0 * 12 + 0);
  EXPECT_EQ(pwt[2], 1.f);
  EXPECT_EQ(pwt[5], 1.f);
  EXPECT_EQ(pidx[12], 4 * 12 + 4);
  EXPECT_EQ(pwt[13], 1.f);
  // Two predators on one cell count 2.
  env->place_predator(0, 1, 0, 0);
  EXPECT_EQ(wt[14], 2.f);
}

// A run of `steps` steps with actions derived from the step and slot.
std::vector<float> trace(PredatorPreyEnv& env, int e, int steps) {
  std::vector<float> out;
  const int n = env.spec().max_agents;
  std::vector<int32_t> actions(env.spec().num_envs * n);
  for (int t = 0; t < steps; ++t) {
    for (size_t k = 0; k < actions.size(); ++k)
      actions[k] = static_cast<int32_t>((t * 7 + k * 3) % 5);
    env.step(actions.data());
    for (int i = 0; i < n; ++i) {
      const auto p = pos(env, e, i);
      out.push_back(p.first);
      out.push_back(p.second);
      out.push_back(env.reward()[e * n + i]);
    }
    out.push_back(env.done()[e]);
  }
  return out;
}

TEST(PredatorPrey, DeterministicAndIndependentOfOtherEnvs) {
  auto a = make_pp({{"difficulty", "medium"}}, 1);
  auto b = make_pp({{"difficulty", "medium"}}, 3);
  a->reset(0, 42);
  b->reset(0, 7);
  b->reset(1, 42);
  b->reset(2, 9);
  const auto ta = trace(*a, 0, 40);
  // Env 1 of b uses actions offset by its slots, so replay a with the same.
  auto c = make_pp({{"difficulty", "medium"}}, 3);
  c->reset(0, 1234);
  c->reset(1, 42);
  c->reset(2, 5678);
  EXPECT_EQ(trace(*b, 1, 40), trace(*c, 1, 40));
  auto d = make_pp({{"difficulty", "medium"}}, 1);
  d->reset(0, 42);
  EXPECT_EQ(ta, trace(*d, 0, 40));
  // Different seeds give different starts.
  a->reset(0, 43);
  d->reset(0, 42);
  EXPECT_NE(trace(*a, 0, 1), trace(*d, 0, 1));
}

}  // namespace
}  // namespace tarmac
