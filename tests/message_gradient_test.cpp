// Gradients through messages (paper section 4: the policy is trained end to end
// through communication). A sender can only learn what to say if a receiver's
// later loss reaches the sender's earlier observation; environments of a batch
// must never reach each other.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "tarmac/envs/registry.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/rollout.h"
#include "test_util.h"

namespace tarmac {
namespace {

// Gradient norms of agent 0's action logits at step 2 of environment 0 with
// respect to the step-1 observations of: agent 0 itself, the other agents of
// environment 0, and the agents of environment 1.
struct GradientReach {
  double own = 0, teammates = 0, other_env = 0;
};

GradientReach reach(const std::string& comm, int rounds) {
  Config config;
  config.apply_overrides({"env.name=shapes", "env.size=30", "env.num_agents=4",
                          "env.goals=red", "model.comm=" + comm,
                          "model.rounds=" + std::to_string(rounds),
                          "model.hidden=8", "model.key_dim=4",
                          "model.value_dim=6", "model.critic_hidden=8"});
  torch::manual_seed(3);
  Policy policy = testing_util::MakePolicy(config);
  constexpr int kEnvs = 2;
  auto env = make_env("shapes", config.env(), kEnvs);
  for (int e = 0; e < kEnvs; ++e) env->reset(e, 21 + e);
  const int n = env->spec().max_agents;
  const torch::Tensor alive = torch::ones({kEnvs, n});

  ObsBatch first = observation_tensors(*env);
  first.dense.requires_grad_(true);
  PolicyStep s1 = policy->step(first, alive, policy->initial_state(kEnvs, n));
  if (policy->gated()) policy->communicate(&s1, alive, torch::ones({kEnvs, n}));
  PolicyStep s2 = policy->step(observation_tensors(*env), alive, s1.next);
  s2.logits.index({0, 0}).sum().backward();

  const torch::Tensor g = first.dense.grad();
  GradientReach r;
  r.own = g[0].norm().item<double>();
  r.teammates = g.slice(0, 1, n).norm().item<double>();
  r.other_env = g.slice(0, n, kEnvs * n).norm().item<double>();
  return r;
}

TEST(MessageGradient, ReachesTeammatesThroughEveryCommunicationModule) {
  for (const auto& [comm, rounds] : {std::pair<std::string, int>{"tarmac", 1},
                                     {"tarmac", 2},
                                     {"mean", 1},
                                     {"commnet", 1},
                                     {"ic3net", 1},
                                     {"ic3net_tarmac", 2}}) {
    SCOPED_TRACE(comm + " rounds " + std::to_string(rounds));
    const GradientReach r = reach(comm, rounds);
    EXPECT_GT(r.own, 0.0);
    EXPECT_GT(r.teammates, 0.0);
    EXPECT_EQ(r.other_env, 0.0);
  }
}

TEST(MessageGradient, NoCommunicationKeepsAgentsApart) {
  const GradientReach r = reach("none", 1);
  EXPECT_GT(r.own, 0.0);
  EXPECT_EQ(r.teammates, 0.0);
  EXPECT_EQ(r.other_env, 0.0);
}

}  // namespace
}  // namespace tarmac
