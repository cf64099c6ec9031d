// Message ablations of PolicyImpl::set_message_ablation: they change only the
// messages the next step reads, never the current step's actions or state.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <stdexcept>
#include <string>

#include "tarmac/envs/registry.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/rollout.h"
#include "test_util.h"

namespace tarmac {
namespace {

struct AblationFixture {
  Policy policy{nullptr};
  ObsBatch obs;
  torch::Tensor alive;
  PolicyState state;
};

// A TarMAC 2-round policy on `num_envs` Traffic Junction easy environments,
// every slot alive, with random hidden states and incoming messages.
AblationFixture make_setup(int num_envs) {
  Config config;
  config.apply_overrides({"env.name=traffic_junction", "env.difficulty=easy",
                          "model.comm=tarmac", "model.rounds=2",
                          "model.hidden=8", "model.key_dim=4",
                          "model.value_dim=6", "model.critic_hidden=8"});
  torch::manual_seed(5);
  AblationFixture s;
  s.policy = testing_util::MakePolicy(config);
  auto env = make_env("traffic_junction", config.env(), num_envs);
  for (int e = 0; e < num_envs; ++e) env->reset(e, 40 + e);
  s.obs = observation_tensors(*env);
  const int n = env->spec().max_agents;
  s.alive = torch::ones({num_envs, n});
  s.state = s.policy->initial_state(num_envs, n);
  s.state.h = torch::randn_like(s.state.h);
  s.state.message = torch::randn_like(s.state.message);
  return s;
}

PolicyStep step_with(AblationFixture& s, MessageAblation a) {
  torch::NoGradGuard no_grad;
  s.policy->set_message_ablation(a);
  return s.policy->step(s.obs, s.alive, s.state);
}

TEST(MessageAblation, ZeroReplacesOnlyTheOutgoingMessages) {
  AblationFixture s = make_setup(3);
  const PolicyStep base = step_with(s, MessageAblation::kNone);
  const PolicyStep zero = step_with(s, MessageAblation::kZero);
  ASSERT_GT(base.next.message.abs().sum().item<float>(), 0.f);
  EXPECT_EQ(zero.next.message.abs().sum().item<float>(), 0.f);
  EXPECT_TRUE(torch::equal(zero.logits, base.logits));
  EXPECT_TRUE(torch::equal(zero.next.h, base.next.h));
  ASSERT_EQ(zero.comm_weights.size(), base.comm_weights.size());
  for (size_t r = 0; r < base.comm_weights.size(); ++r)
    EXPECT_TRUE(torch::equal(zero.comm_weights[r], base.comm_weights[r]));
}

TEST(MessageAblation, ShuffleGivesEachEnvironmentTheNextOnesMessages) {
  AblationFixture s = make_setup(3);
  const PolicyStep base = step_with(s, MessageAblation::kNone);
  const PolicyStep shuffled = step_with(s, MessageAblation::kShuffle);
  for (int e = 0; e < 3; ++e) {
    EXPECT_TRUE(
        torch::equal(shuffled.next.message[e], base.next.message[(e + 1) % 3]))
        << "environment " << e;
  }
  EXPECT_FALSE(torch::equal(shuffled.next.message, base.next.message));
  EXPECT_TRUE(torch::equal(shuffled.logits, base.logits));
}

TEST(MessageAblation, ShuffleOfOneEnvironmentIsZero) {
  AblationFixture s = make_setup(1);
  const PolicyStep shuffled = step_with(s, MessageAblation::kShuffle);
  EXPECT_EQ(shuffled.next.message.abs().sum().item<float>(), 0.f);
}

TEST(MessageAblation, ParsesNamesAndRejectsOthers) {
  EXPECT_EQ(parse_message_ablation("none"), MessageAblation::kNone);
  EXPECT_EQ(parse_message_ablation("zero"), MessageAblation::kZero);
  EXPECT_EQ(parse_message_ablation("shuffle"), MessageAblation::kShuffle);
  try {
    parse_message_ablation("mute");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mute"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("shuffle"), std::string::npos);
  }
}

}  // namespace
}  // namespace tarmac
