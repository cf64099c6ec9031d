// Same-step communication rounds (model.round_timing=same_step, IC3Net's comm
// passes): rounds 2..R hear this step's observations, gated kinds gate them
// with the previous step's gates, and the packed path for inactive agents
// gives the same numbers as a batch without them.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tarmac/eval/replay_recorder.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "tarmac/train/trainer.h"
#include "test_util.h"
#include "torch_test_util.h"

namespace tarmac {
namespace {

constexpr int kDense = 3;

Policy make_policy(const std::string& kind, int rounds, bool same_step,
                   uint64_t seed = 7) {
  PolicyOptions o = testing_util::SmallPolicyOptions(kind, kDense);
  o.comm.rounds = rounds;
  o.same_step_rounds = same_step;
  torch::manual_seed(seed);
  return Policy(o);
}

ObsBatch observations(const torch::Tensor& dense) {
  return testing_util::DenseObservations(dense);
}

// Action logits of agent 0 at the first step (zero state, no incoming
// message), with `open` as the previous step's gates when defined.
struct FirstStep {
  torch::Tensor agent0_logits;
  PolicyStep out;
};

FirstStep first_step(Policy& policy, const torch::Tensor& dense,
                     const torch::Tensor& open = torch::Tensor()) {
  torch::NoGradGuard no_grad;
  const int64_t n = dense.size(0);
  PolicyState state = policy->initial_state(1, static_cast<int>(n));
  if (open.defined()) state.open = open;
  FirstStep r;
  r.out = policy->step(observations(dense), torch::ones({1, n}), state);
  r.agent0_logits = r.out.logits[0][0].clone();
  return r;
}

// Does agent 0's first action depend on agent 2's observation?
bool hears_agent2_now(Policy& policy,
                      const torch::Tensor& open = torch::Tensor()) {
  torch::manual_seed(3);
  const torch::Tensor dense = torch::randn({3, kDense});
  torch::Tensor other = dense.clone();
  other[2] = other[2] + 5.f;
  const torch::Tensor a = first_step(policy, dense, open).agent0_logits;
  const torch::Tensor b = first_step(policy, other, open).agent0_logits;
  return !torch::allclose(a, b, 0, 1e-6);
}

TEST(SameStepRounds, LaterRoundsHearThisStepsObservations) {
  for (const char* kind : {"tarmac", "commnet", "mean"}) {
    Policy same = make_policy(kind, 2, true);
    EXPECT_TRUE(hears_agent2_now(same)) << kind;
    // The paper's rounds are all read one step later, and one same-step round
    // is the usual model.
    Policy next = make_policy(kind, 2, false);
    EXPECT_FALSE(hears_agent2_now(next)) << kind;
    Policy one = make_policy(kind, 1, true);
    EXPECT_FALSE(hears_agent2_now(one)) << kind;
  }
}

TEST(SameStepRounds, GatedRoundsUseThePreviousStepsGates) {
  for (const char* kind : {"ic3net", "ic3net_tarmac"}) {
    Policy policy = make_policy(kind, 2, true);
    // At an episode's start no gate has been opened yet.
    EXPECT_FALSE(hears_agent2_now(policy)) << kind;
    EXPECT_TRUE(hears_agent2_now(policy, torch::ones({1, 3}))) << kind;
    EXPECT_FALSE(hears_agent2_now(policy, torch::tensor({{1.f, 1.f, 0.f}})))
        << kind << ": agent 2's gate was closed";
  }
}

TEST(SameStepRounds, WeightsListTheSameStepRoundsThenTheNextStepOne) {
  Policy policy = make_policy("tarmac", 3, true);
  const FirstStep r = first_step(policy, torch::randn({3, kDense}));
  ASSERT_EQ(r.out.comm_weights.size(), 3u);
  for (const torch::Tensor& w : r.out.comm_weights) {
    EXPECT_TRUE(torch::allclose(w.sum(2), torch::ones({1, 3}), 1e-5, 1e-5));
  }
  // Gated: the step gives the same-step rounds, communicate() the last one.
  Policy gated = make_policy("ic3net_tarmac", 2, true);
  FirstStep g = first_step(gated, torch::randn({3, kDense}),
                           torch::tensor({{1.f, 0.f, 1.f}}));
  ASSERT_EQ(g.out.comm_weights.size(), 1u);
  EXPECT_EQ(g.out.comm_weights[0][0].select(1, 1).abs().sum().item<float>(),
            0.f);
  const torch::Tensor open = torch::tensor({{0.f, 1.f, 1.f}});
  gated->communicate(&g.out, torch::ones({1, 3}), open);
  ASSERT_EQ(g.out.comm_weights.size(), 2u);
  EXPECT_TRUE(torch::equal(g.out.next.open, open));
}

TEST(SameStepRounds, ParametersOfEachRound) {
  Policy policy = make_policy("ic3net_tarmac", 3, true);
  std::vector<std::string> names;
  for (const auto& p : policy->named_parameters()) names.push_back(p.key());
  for (const char* name : {"comm.kqv.weight", "round2_comm.kqv.weight",
                           "round3_comm.kqv.weight"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  // Every module is single-round: eq. 4's state update is not used.
  for (const std::string& name : names)
    EXPECT_EQ(name.find("next_state"), std::string::npos) << name;
  // Each round has its own heads, initialised independently.
  const auto params = policy->named_parameters();
  EXPECT_FALSE(torch::equal(params["comm.kqv.weight"],
                            params["round2_comm.kqv.weight"]));
  // The paper's rounds keep the model of earlier versions (and their
  // checkpoints): eq. 4's state update, no per-round modules.
  std::vector<std::string> next_names;
  for (const auto& p :
       make_policy("ic3net_tarmac", 2, false)->named_parameters())
    next_names.push_back(p.key());
  EXPECT_NE(
      std::find(next_names.begin(), next_names.end(), "comm.next_state.weight"),
      next_names.end());
  for (const std::string& name : next_names)
    EXPECT_EQ(name.find("round"), std::string::npos) << name;
  // Each further round costs the same: a GRU step and one module.
  const double f1 =
      make_policy("ic3net_tarmac", 1, true)->actor_flops_per_agent(3);
  const double f2 =
      make_policy("ic3net_tarmac", 2, true)->actor_flops_per_agent(3);
  const double f3 = policy->actor_flops_per_agent(3);
  EXPECT_GT(f2, f1);
  EXPECT_DOUBLE_EQ(f3 - f2, f2 - f1);
}

// Ablations reach the same-step rounds too.
TEST(SameStepRounds, ZeroAblationSilencesEveryRound) {
  Policy policy = make_policy("tarmac", 2, true);
  policy->set_message_ablation(MessageAblation::kZero);
  EXPECT_FALSE(hears_agent2_now(policy));
  policy->set_message_ablation(MessageAblation::kNone);
  EXPECT_TRUE(hears_agent2_now(policy));
}

// An inactive slot is skipped by the packed path: the two active agents of a
// 3-slot environment act exactly as a 2-agent environment of the same agents.
TEST(SameStepRounds, InactiveSlotsChangeNothing) {
  for (const char* kind : {"tarmac", "ic3net_tarmac"}) {
    Policy policy = make_policy(kind, 2, true);
    torch::NoGradGuard no_grad;
    const torch::Tensor dense = torch::randn({3, kDense});
    PolicyState three = policy->initial_state(1, 3);
    three.h = torch::randn_like(three.h);
    three.message = torch::randn_like(three.message);
    three.open = torch::ones({1, 3});
    const torch::Tensor keep = torch::tensor({0, 2});
    PolicyState two{three.h.index_select(1, keep),
                    three.message.index_select(1, keep), torch::ones({1, 2})};
    const PolicyStep a = policy->step(observations(dense),
                                      torch::tensor({{1.f, 0.f, 1.f}}), three);
    const PolicyStep b = policy->step(observations(dense.index_select(0, keep)),
                                      torch::ones({1, 2}), two);
    EXPECT_TRUE(
        torch::allclose(a.logits.index_select(1, keep), b.logits, 1e-5, 1e-6))
        << kind;
    EXPECT_EQ(a.next.h[0][1].abs().sum().item<float>(), 0.f) << kind;
    EXPECT_EQ(a.comm_weights[0][0][1].abs().sum().item<float>(), 0.f) << kind;
  }
}

TEST(SameStepRounds, NeedsACommunicatingKind) {
  Config config;
  config.apply_overrides({"env.name=predator_prey", "model.comm=none",
                          "model.rounds=2", "model.round_timing=same_step"});
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { Trainer::check_split(config, 1); }, "model.round_timing"));
  config.apply_overrides({"model.comm=ic3net_tarmac"});
  Trainer::check_split(config, 1);  // accepted
  EXPECT_TRUE(config.policy_options(EnvSpec{}).same_step_rounds);
}

// Replays store one weight matrix per round, for every kind.
TEST(SameStepRounds, ReplaysStoreEveryRound) {
  Config config;
  config.apply_overrides({"env.name=predator_prey", "model.comm=ic3net",
                          "model.rounds=2", "model.round_timing=same_step",
                          "model.hidden=8", "model.critic_hidden=8"});
  torch::manual_seed(4);
  Policy policy = testing_util::MakePolicy(config);
  EXPECT_EQ(comm_weight_rounds(policy->options()), 2);
  ReplayRecordOptions options;
  options.episodes = 2;
  options.seed = 3;
  int steps = 0;
  record_replays(policy, config, options, [&](const Replay& r) {
    EXPECT_EQ(r.header.rounds, 2);
    EXPECT_EQ(r.header.round_timing, "same_step");
    // The timing survives the file round trip.
    EXPECT_EQ(
        replay_from_jsonl(replay_to_jsonl(r), "r.jsonl").header.round_timing,
        "same_step");
    for (const ReplayStep& step : r.steps) {
      EXPECT_EQ(step.attention.size(), 2u);
      ++steps;
    }
  });
  EXPECT_GT(steps, 0);
  config.apply_overrides({"model.round_timing=next_step"});
  EXPECT_EQ(comm_weight_rounds(testing_util::MakePolicy(config)->options()), 1);
}

// IC3Net training with same-step rounds runs, logs and evaluates end to end.
TEST(SameStepRounds, TrainsAndEvaluates) {
  testing_util::ScratchDir dir;
  Config config;
  config.apply_overrides(
      {"env.name=predator_prey", "model.comm=ic3net_tarmac", "model.rounds=2",
       "model.round_timing=same_step", "model.hidden=16", "model.key_dim=4",
       "model.value_dim=8", "model.critic_hidden=8", "train.algo=ic3net",
       "train.num_envs=2", "train.shards=1", "train.updates=2",
       "train.gate_warmup=1", "train.log_interval=1",
       "train.checkpoint_interval=2", "eval.episodes=4", "eval.num_envs=2"});
  Trainer trainer(config, dir.Sub("run"), false, false);
  ASSERT_TRUE(trainer.run());
  EXPECT_TRUE(testing_util::Contains(
      testing_util::ReadFile(dir.Sub("run/final_eval.json")), "steps_taken"));
}

}  // namespace
}  // namespace tarmac
