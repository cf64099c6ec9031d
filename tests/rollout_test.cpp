// collect_rollout on environments that end at different steps: what a
// finished environment contributes after its end.
#include "tarmac/train/rollout.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <vector>

#include "tarmac/envs/predator_prey.h"
#include "tarmac/envs/registry.h"
#include "test_util.h"
#include "torch_test_util.h"

namespace tarmac {
namespace {

// Env 0 ends after its first step (every predator starts on the prey and
// stays); env 1 runs on. Env 0's reward buffer keeps its last rewards (+0.05
// per frozen predator), which must not be added to its episode after the end:
// its episode reward is that one step's, 3 x 0.05, and each env's episode
// reward is the sum of its agents' step rewards.
TEST(Rollout, EpisodeRewardStopsWhenItsEnvironmentEnds) {
  Config config;
  config.apply_overrides({"env.name=predator_prey", "env.difficulty=easy",
                          "env.mode=mixed", "env.on_prey_reward=0.05",
                          "model.comm=none", "model.hidden=8",
                          "model.critic_hidden=8"});
  torch::manual_seed(3);
  Policy policy = testing_util::MakePolicy(config);
  // Every agent stays (action 4) whatever it sees.
  torch::Tensor bias = torch::full({5}, -50.f);
  bias[PredatorPreyEnv::kStay] = 50.f;
  testing_util::set_linear(*policy, "action_head", torch::zeros({5, 8}), bias);
  auto base = make_env("predator_prey", config.env(), 2);
  auto* env = dynamic_cast<PredatorPreyEnv*>(base.get());
  ASSERT_NE(env, nullptr);
  std::vector<Rng> rngs;
  for (int e = 0; e < 2; ++e) {
    env->reset(e, 500 + e);
    rngs.emplace_back(9 + e);
  }
  env->place_prey(0, 2, 2);
  env->place_prey(1, 0, 0);
  for (int i = 0; i < 3; ++i) {
    env->place_predator(0, i, 2, 2);
    env->place_predator(1, i, 4, 4);
  }
  const Rollout r = collect_rollout(policy, *env, rngs, /*greedy=*/true,
                                    /*with_grad=*/false);
  ASSERT_EQ(r.steps, 20);  // env 1 never reaches the prey
  EXPECT_NEAR(r.episode_reward[0], 3 * 0.05, 1e-6);
  EXPECT_NEAR(r.episode_reward[1], 20 * 3 * -0.05, 1e-4);
  const int n = env->spec().max_agents;
  for (int e = 0; e < 2; ++e) {
    double sum = 0;
    for (int t = 0; t < r.steps; ++t)
      for (int i = 0; i < n; ++i) sum += r.reward[(t * 2 + e) * n + i];
    EXPECT_NEAR(r.episode_reward[e], sum, 1e-4) << "env " << e;
  }
}

}  // namespace
}  // namespace tarmac
