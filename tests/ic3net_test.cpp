// IC3Net gating and IC3Net's trainer: gated communication on hand-computed
// cases, masking and equivariance, the gate in rollouts (sampling, log-prob,
// gradients) and the ic3net loss, returns and training updates.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/models/gated_comm.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "tarmac/train/ic3net_loss.h"
#include "tarmac/train/rollout.h"
#include "tarmac/train/trainer.h"
#include "test_util.h"
#include "torch_test_util.h"

namespace tarmac {
namespace {

using testing_util::set_linear;

float at(const torch::Tensor& t, int a, int b, int c) {
  return t[a][b][c].item<float>();
}

TEST(Ic3NetComm, ClosedGateRemovesTheSender) {
  Ic3NetComm comm(2, /*blocks_receiving=*/false);
  // W_c = identity, bias 1: a receiver without senders must still get 0.
  set_linear(comm, "map", torch::eye(2), torch::ones({2}));
  torch::Tensor h = torch::tensor({{{1.f, 0.f}, {0.f, 2.f}, {4.f, 4.f}}});
  torch::Tensor alive = torch::ones({1, 3});
  CommOutput out =
      comm.forward_gated(h, alive, torch::tensor({{1.f, 0.f, 1.f}}));
  // Receiver 0 hears only agent 2; receiver 1 (silent itself) hears 0 and 2;
  // receiver 2 hears only agent 0.
  EXPECT_FLOAT_EQ(at(out.message, 0, 0, 0), 4 + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 0, 1), 4 + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 1, 0), 2.5f + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 1, 1), 2 + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 2, 0), 1 + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 2, 1), 0 + 1);
  const torch::Tensor w = out.weights[0];
  EXPECT_FLOAT_EQ(at(w, 0, 0, 2), 1.f);
  EXPECT_FLOAT_EQ(at(w, 0, 1, 0), 0.5f);
  EXPECT_FLOAT_EQ(at(w, 0, 1, 2), 0.5f);
  for (int r = 0; r < 3; ++r) EXPECT_FLOAT_EQ(at(w, 0, r, 1), 0.f);
  // Only agent 0 open: agent 0 has nobody else to hear.
  out = comm.forward_gated(h, alive, torch::tensor({{1.f, 0.f, 0.f}}));
  EXPECT_FLOAT_EQ(at(out.message, 0, 0, 0), 0.f);
  EXPECT_FLOAT_EQ(at(out.message, 0, 0, 1), 0.f);
  EXPECT_FLOAT_EQ(at(out.message, 0, 2, 0), 2.f);
  // An inactive agent neither sends (even with its gate open) nor receives.
  out = comm.forward_gated(h, torch::tensor({{1.f, 1.f, 0.f}}),
                           torch::ones({1, 3}));
  EXPECT_FLOAT_EQ(at(out.message, 0, 0, 1), 2 + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 2, 0), 0.f);
  EXPECT_FLOAT_EQ(at(out.weights[0], 0, 0, 2), 0.f);
}

// IC3Net's rule (the default): a silent agent neither sends nor receives.
TEST(Ic3NetComm, ClosedGateAlsoBlocksReceiving) {
  Ic3NetComm comm(2, /*blocks_receiving=*/true);
  EXPECT_TRUE(comm.blocks_receiving());
  set_linear(comm, "map", torch::eye(2), torch::ones({2}));
  torch::Tensor h = torch::tensor({{{1.f, 0.f}, {0.f, 2.f}, {4.f, 4.f}}});
  CommOutput out = comm.forward_gated(h, torch::ones({1, 3}),
                                      torch::tensor({{1.f, 0.f, 1.f}}));
  // Receivers 0 and 2 hear each other as before; receiver 1 (silent) gets
  // nothing, not even the bias.
  EXPECT_FLOAT_EQ(at(out.message, 0, 0, 0), 4 + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 2, 1), 0 + 1);
  EXPECT_FLOAT_EQ(at(out.message, 0, 1, 0), 0.f);
  EXPECT_FLOAT_EQ(at(out.message, 0, 1, 1), 0.f);
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(at(out.weights[0], 0, 1, i), 0.f);
}

TEST(Ic3NetTarmacComm, ClosedGateAlsoBlocksReceiving) {
  Ic3NetTarmacComm comm(2, 1, 1, 1, /*blocks_receiving=*/true);
  set_linear(comm, "kqv", torch::tensor({{1.f, 0.f}, {0.f, 1.f}, {1.f, 1.f}}),
             torch::zeros({3}));
  torch::Tensor h = torch::tensor({{{1.f, 2.f}, {3.f, -1.f}, {0.f, 5.f}}});
  CommOutput out = comm.forward_gated(h, torch::ones({1, 3}),
                                      torch::tensor({{1.f, 0.f, 1.f}}));
  const torch::Tensor w = out.weights[0];
  // Receiver 0: q 2 over senders 0 (k 1) and 2 (k 0), as without blocking.
  const double a00 = std::exp(2.0) / (std::exp(2.0) + 1.0);
  EXPECT_NEAR(at(w, 0, 0, 0), a00, 1e-6);
  EXPECT_NEAR(at(w, 0, 0, 2), 1 - a00, 1e-6);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(at(w, 0, 1, i), 0.f);
  EXPECT_EQ(at(out.message, 0, 1, 0), 0.f);
}

TEST(Ic3NetTarmacComm, ClosedGateRemovesTheSender) {
  // hidden 2, d_k 1, d_v 1: k = h0, q = h1, v = h0 + h1.
  Ic3NetTarmacComm comm(2, 1, 1, 1, /*blocks_receiving=*/false);
  set_linear(comm, "kqv", torch::tensor({{1.f, 0.f}, {0.f, 1.f}, {1.f, 1.f}}),
             torch::zeros({3}));
  torch::Tensor h = torch::tensor({{{1.f, 2.f}, {3.f, -1.f}, {0.f, 5.f}}});
  CommOutput out = comm.forward_gated(h, torch::ones({1, 3}),
                                      torch::tensor({{1.f, 0.f, 1.f}}));
  // Senders 0 (k 1, v 3) and 2 (k 0, v 5). Receiver 0: q 2 -> scores 2, 0.
  const double a00 = std::exp(2.0) / (std::exp(2.0) + 1.0);
  // Receiver 1 (silent, still listens): q -1 -> scores -1, 0.
  const double a10 = std::exp(-1.0) / (std::exp(-1.0) + 1.0);
  // Receiver 2: q 5 -> scores 5, 0.
  const double a20 = std::exp(5.0) / (std::exp(5.0) + 1.0);
  const torch::Tensor w = out.weights[0];
  EXPECT_NEAR(at(w, 0, 0, 0), a00, 1e-6);
  EXPECT_NEAR(at(w, 0, 0, 2), 1 - a00, 1e-6);
  EXPECT_NEAR(at(w, 0, 1, 0), a10, 1e-6);
  EXPECT_NEAR(at(w, 0, 2, 0), a20, 1e-6);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(at(w, 0, r, 1), 0.f);
  EXPECT_NEAR(at(out.message, 0, 0, 0), a00 * 3 + (1 - a00) * 5, 1e-5);
  EXPECT_NEAR(at(out.message, 0, 1, 0), a10 * 3 + (1 - a10) * 5, 1e-5);
  // Everyone silent: zero rows and messages.
  out = comm.forward_gated(h, torch::ones({1, 3}), torch::zeros({1, 3}));
  EXPECT_EQ(out.weights[0].abs().sum().item<float>(), 0.f);
  EXPECT_EQ(out.message.abs().sum().item<float>(), 0.f);
}

TEST(Ic3NetTarmacComm, RowsSumToOneOverOpenSendersInEveryRound) {
  torch::manual_seed(3);
  Ic3NetTarmacComm comm(8, 4, 5, 3, /*blocks_receiving=*/true);
  torch::Tensor h = torch::randn({2, 5, 8});
  torch::Tensor alive =
      torch::tensor({{1.f, 1.f, 1.f, 0.f, 1.f}, {1.f, 1.f, 1.f, 1.f, 1.f}});
  torch::Tensor open =
      torch::tensor({{0.f, 1.f, 1.f, 1.f, 0.f}, {1.f, 0.f, 0.f, 0.f, 0.f}});
  CommOutput out = comm.forward_gated(h, alive, open);
  ASSERT_EQ(out.weights.size(), 3u);
  const torch::Tensor senders = alive * open;
  for (const torch::Tensor& w : out.weights) {
    torch::Tensor rows = w.sum(2);
    for (int e = 0; e < 2; ++e) {
      for (int j = 0; j < 5; ++j) {
        // Closed gates block receiving: only open receivers have a row (each
        // open receiver has itself as a sender here).
        EXPECT_NEAR(rows[e][j].item<float>(), senders[e][j].item<float>(), 1e-5)
            << e << " " << j;
        for (int i = 0; i < 5; ++i) {
          if (senders[e][i].item<float>() == 0)
            EXPECT_EQ(w[e][j][i].item<float>(), 0.f);
        }
      }
    }
  }
}

// Both gated modules commute with a permutation of the agents.
TEST(GatedComm, PermutationEquivariant) {
  torch::manual_seed(5);
  CommOptions o;
  o.hidden = 6;
  o.key_dim = 3;
  o.value_dim = 4;
  for (const char* kind : {"ic3net", "ic3net_tarmac"}) {
    o.kind = kind;
    o.rounds = 2;
    auto comm = std::dynamic_pointer_cast<GatedCommModule>(make_comm(o));
    ASSERT_TRUE(comm) << kind;
    torch::Tensor h = torch::randn({1, 4, 6});
    torch::Tensor alive = torch::tensor({{1.f, 1.f, 0.f, 1.f}});
    torch::Tensor open = torch::tensor({{1.f, 0.f, 1.f, 1.f}});
    torch::Tensor perm = torch::tensor({2, 0, 3, 1}, torch::kInt64);
    CommOutput a = comm->forward_gated(h, alive, open);
    CommOutput b = comm->forward_gated(h.index_select(1, perm),
                                       alive.index_select(1, perm),
                                       open.index_select(1, perm));
    EXPECT_TRUE(
        torch::allclose(b.message, a.message.index_select(1, perm), 1e-5, 1e-6))
        << kind;
    for (size_t r = 0; r < a.weights.size(); ++r) {
      torch::Tensor pa =
          a.weights[r].index_select(1, perm).index_select(2, perm);
      EXPECT_TRUE(torch::allclose(b.weights[r], pa, 1e-5, 1e-6)) << kind;
    }
  }
}

TEST(GatedComm, MakeCommAndUngatedForwardOpensEveryGate) {
  CommOptions o;
  o.hidden = 4;
  o.kind = "ic3net";
  auto comm = std::dynamic_pointer_cast<GatedCommModule>(make_comm(o));
  ASSERT_TRUE(comm);
  torch::Tensor h = torch::randn({1, 3, 4});
  torch::Tensor alive = torch::tensor({{1.f, 0.f, 1.f}});
  EXPECT_TRUE(torch::equal(comm->forward(h, alive).message,
                           comm->forward_gated(h, alive, alive).message));
  EXPECT_TRUE(is_gated_comm("ic3net_tarmac"));
  EXPECT_FALSE(is_gated_comm("tarmac"));
  o.kind = "ic3net_mean";
  EXPECT_THROW(make_comm(o), InputError);
}

Config pp_config(const std::string& comm,
                 const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides = {
      "env.name=predator_prey", "model.comm=" + comm, "model.hidden=16",
      "model.key_dim=4",        "model.value_dim=8",  "model.critic_hidden=8"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  Config c;
  c.apply_overrides(overrides);
  return c;
}

// Episodes of `policy` on a batch of `envs` easy Predator-Prey environments.
Rollout run_pp(Policy& policy, const Config& config, int envs, bool greedy,
               bool with_grad, const StepObserver& observer = nullptr) {
  auto env = make_env("predator_prey", config.env(), envs);
  std::vector<Rng> rngs;
  for (int e = 0; e < envs; ++e) {
    env->reset(e, 1000 + e);
    rngs.emplace_back(77 + e);
  }
  return collect_rollout(policy, *env, rngs, greedy, with_grad, 0, observer);
}

TEST(Ic3NetPolicy, GateHeadOnlyForGatedKinds) {
  torch::manual_seed(1);
  Policy plain = testing_util::MakePolicy(pp_config("tarmac"));
  EXPECT_FALSE(plain->gated());
  for (const auto& p : plain->named_parameters())
    EXPECT_EQ(p.key().find("gate_head"), std::string::npos);
  Policy gated = testing_util::MakePolicy(pp_config("ic3net_tarmac"));
  EXPECT_TRUE(gated->gated());
  Rollout r = run_pp(plain, pp_config("tarmac"), 2, false, false);
  EXPECT_TRUE(r.gate.empty());
}

// Forcing the gate bias shows that a closed gate silences every message and an
// open one lets them all through.
TEST(Ic3NetPolicy, ForcedGatesDriveTheMessages) {
  const Config config = pp_config("ic3net_tarmac");
  torch::manual_seed(2);
  Policy policy = testing_util::MakePolicy(config);
  for (float sign : {1.f, -1.f}) {
    // sign 1: silent much likelier; sign -1: communicate.
    set_linear(*policy, "gate_head", torch::zeros({2, 16}),
               torch::tensor({50.f * sign, -50.f * sign}));
    int steps_seen = 0;
    Rollout r =
        run_pp(policy, config, 3, /*greedy=*/false, /*with_grad=*/false,
               [&](int t, const PolicyStep& out, const std::vector<int32_t>&,
                   const BatchedEnv&) {
                 ASSERT_EQ(out.comm_weights.size(), 1u);
                 const torch::Tensor rows = out.comm_weights[0].sum(2);
                 if (sign > 0) {
                   EXPECT_EQ(rows.abs().sum().item<float>(), 0.f);
                 } else {
                   // Every acting receiver's row sums to 1; at t = 0 all 9 act.
                   EXPECT_TRUE(torch::allclose(rows, rows.round(), 1e-5, 1e-5));
                   if (t == 0) EXPECT_NEAR(rows.sum().item<float>(), 9.f, 1e-4);
                 }
                 ++steps_seen;
               });
    ASSERT_GT(steps_seen, 0);
    float open = 0, acted = 0;
    for (size_t k = 0; k < r.gate.size(); ++k) {
      open += r.gate[k];
      acted += r.alive[k];
    }
    EXPECT_EQ(open, sign > 0 ? 0.f : acted);
  }
}

TEST(Ic3NetPolicy, GateLogProbCarriesGradientToTheGateHead) {
  const Config config = pp_config("ic3net");
  torch::manual_seed(4);
  Policy policy = testing_util::MakePolicy(config);
  Rollout r = run_pp(policy, config, 2, false, /*with_grad=*/true);
  torch::Tensor logp = torch::stack(r.log_prob);
  torch::Tensor alive =
      torch::from_blob(r.alive.data(), logp.sizes(), torch::kFloat32).clone();
  torch::Tensor gate_bias, gate_weight;
  for (auto& p : policy->named_parameters()) {
    if (p.key() == "gate_head.bias") gate_bias = p.value();
    if (p.key() == "gate_head.weight") gate_weight = p.value();
  }
  ASSERT_TRUE(gate_bias.defined());
  auto g =
      torch::autograd::grad({(logp * alive).sum()}, {gate_bias, gate_weight});
  // d/db log softmax(b)[g] = onehot(g) - p: the two components cancel, and
  // the component of "communicate" is (#open) - sum p_open.
  EXPECT_GT(g[0].abs().sum().item<float>(), 1e-3);
  EXPECT_NEAR(g[0][0].item<float>(), -g[0][1].item<float>(), 1e-4);
  EXPECT_GT(g[1].abs().sum().item<float>(), 1e-3);
  // The entropy includes the gate's: with uniform gates it exceeds the action
  // entropy bound log(5) by up to log(2).
  set_linear(*policy, "gate_head", torch::zeros({2, 16}), torch::zeros({2}));
  set_linear(*policy, "action_head", torch::zeros({5, 16}), torch::zeros({5}));
  Rollout u = run_pp(policy, config, 1, false, false);
  EXPECT_NEAR(u.entropy[0][0][0].item<float>(), std::log(5.0) + std::log(2.0),
              1e-5);
  EXPECT_NEAR(u.log_prob[0][0][0].item<float>(), -std::log(5.0) - std::log(2.0),
              1e-5);
}

// The warm-up holds every gate open whatever the gate head says, leaves the
// gate out of log_prob and entropy, and keeps the action sampling stream.
TEST(Ic3NetPolicy, WarmupHoldsGatesOpenAndUntrained) {
  const Config config = pp_config("ic3net_tarmac");
  torch::manual_seed(3);
  Policy policy = testing_util::MakePolicy(config);
  // Uniform gates and actions: a gate term would add log 2 to the entropy and
  // subtract it from the log-density.
  set_linear(*policy, "gate_head", torch::zeros({2, 16}), torch::zeros({2}));
  set_linear(*policy, "action_head", torch::zeros({5, 16}), torch::zeros({5}));
  auto env = make_env("predator_prey", config.env(), 2);
  std::vector<Rng> rngs;
  for (int e = 0; e < 2; ++e) {
    env->reset(e, 1000 + e);
    rngs.emplace_back(77 + e);
  }
  const Rollout held = collect_rollout(policy, *env, rngs, false, false, 0,
                                       nullptr, /*gates_open=*/true);
  float open = 0, acted = 0;
  for (size_t k = 0; k < held.gate.size(); ++k) {
    open += held.gate[k];
    acted += held.alive[k];
  }
  EXPECT_GT(acted, 0.f);
  EXPECT_EQ(open, acted);
  for (size_t t = 0; t < held.entropy.size(); ++t) {
    const torch::Tensor log5 = torch::full_like(held.entropy[t], std::log(5.0));
    EXPECT_TRUE(torch::allclose(held.entropy[t], log5, 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(held.log_prob[t], -log5, 1e-5, 1e-5));
  }
  // Sampled gates (half of them closed) give the same actions: the actions
  // do not depend on the messages here, so the gate draws were still taken.
  const Rollout sampled = run_pp(policy, config, 2, false, false);
  float sampled_open = 0;
  for (float g : sampled.gate) sampled_open += g;
  EXPECT_LT(sampled_open, acted);
  EXPECT_EQ(held.actions, sampled.actions);
}

TEST(Ic3NetPolicy, RolloutIsDeterministic) {
  const Config config = pp_config("ic3net_tarmac", {"model.rounds=2"});
  torch::manual_seed(6);
  Policy policy = testing_util::MakePolicy(config);
  Rollout a = run_pp(policy, config, 3, false, false);
  Rollout b = run_pp(policy, config, 3, false, false);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.gate, b.gate);
  EXPECT_EQ(a.reward, b.reward);
}

TEST(Ic3NetLoss, MixReturns) {
  // T = 1, E = 1, N = 3; agent 2 did not act.
  std::vector<float> ret = {1.f, 2.f, 6.f};
  const std::vector<float> alive = {1.f, 1.f, 0.f};
  ic3net_mix_returns(ret, alive, 1, 1, 3, 0.0);
  EXPECT_EQ(ret, (std::vector<float>{1.f, 2.f, 6.f}));
  ic3net_mix_returns(ret, alive, 1, 1, 3, 0.5);
  EXPECT_FLOAT_EQ(ret[0], 1.25f);
  EXPECT_FLOAT_EQ(ret[1], 1.75f);
  EXPECT_FLOAT_EQ(ret[2], 6.f);
  ic3net_mix_returns(ret, alive, 1, 1, 3, 1.0);
  EXPECT_FLOAT_EQ(ret[0], 1.5f);
  EXPECT_FLOAT_EQ(ret[1], 1.5f);
}

TEST(Ic3NetLoss, HandComputedTerms) {
  torch::Tensor logp = torch::tensor({{{-1.f, -2.f}}});
  torch::Tensor ent = torch::tensor({{{0.5f, 0.25f}}});
  torch::Tensor base = torch::tensor({{{1.f, 0.f}}});
  torch::Tensor ret = torch::tensor({{{3.f, 9.f}}});
  torch::Tensor adv = torch::tensor({{{2.f, 4.f}}});
  torch::Tensor alive = torch::tensor({{{1.f, 0.f}}});
  Ic3NetLoss l = ic3net_loss(logp, ent, base, ret, adv, alive, 2.0, 0.01, 0.1);
  EXPECT_FLOAT_EQ(l.policy.item<float>(), 1.f);     // -(-1 * 2) / 2
  EXPECT_FLOAT_EQ(l.value.item<float>(), 2.f);      // (1 - 3)^2 / 2
  EXPECT_FLOAT_EQ(l.entropy.item<float>(), 0.25f);  // 0.5 / 2
  EXPECT_FLOAT_EQ(l.total.item<float>(), 1.f + 0.02f - 0.025f);
}

// A few IC3Net updates on Predator-Prey: a gate_open column, finite losses,
// and the same numbers with 1 or 2 threads.
TEST(Ic3NetTrainer, UpdatesAreDeterministicAcrossThreads) {
  testing_util::ScratchDir dir;
  std::vector<UpdateStats> runs;
  std::vector<std::vector<float>> weights;
  for (int threads : {1, 2}) {
    Config config =
        pp_config("ic3net_tarmac",
                  {"train.algo=ic3net", "train.num_envs=4", "train.shards=2",
                   "train.threads=" + std::to_string(threads), "train.gamma=1",
                   "train.value_coef=0.01", "train.max_grad_norm=0",
                   "train.bptt=10", "eval.episodes=0", "train.updates=3"});
    Trainer trainer(config, dir.Sub("t" + std::to_string(threads)), false,
                    false);
    UpdateStats st;
    for (int u = 0; u < 3; ++u) st = trainer.train_update(u);
    EXPECT_TRUE(std::isfinite(st.policy_loss));
    EXPECT_TRUE(std::isfinite(st.value_loss));
    EXPECT_GT(st.agent_steps, 0);
    EXPECT_GE(st.gate_open, 0);
    EXPECT_LE(st.gate_open, st.agent_steps);
    runs.push_back(st);
    std::vector<float> w;
    bool has_own_value = false;
    for (const auto& p : trainer.policy()->named_parameters()) {
      has_own_value = has_own_value || p.key() == "own_value_head.weight";
      const torch::Tensor t = p.value().detach().contiguous().reshape({-1});
      w.insert(w.end(), t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
    }
    EXPECT_TRUE(has_own_value);
    weights.push_back(w);
  }
  EXPECT_EQ(runs[0].policy_loss, runs[1].policy_loss);
  EXPECT_EQ(runs[0].value_loss, runs[1].value_loss);
  EXPECT_EQ(runs[0].gate_open, runs[1].gate_open);
  EXPECT_GT(runs[0].grad_norm, 0);  // logged without clipping too
  EXPECT_EQ(runs[0].grad_norm, runs[1].grad_norm);
  EXPECT_EQ(weights[0], weights[1]);
}

// The norm logged without clipping is the one clipping measures: with a
// threshold the first update does not reach, both runs take the same step
// and log the same norm (up to float summation order).
TEST(Ic3NetTrainer, GradNormWithoutClippingIsTheClippedNorm) {
  testing_util::ScratchDir dir;
  std::vector<double> norms;
  std::vector<torch::Tensor> heads;
  for (const char* clip :
       {"train.max_grad_norm=0", "train.max_grad_norm=1e6"}) {
    const Config config =
        pp_config("ic3net_tarmac", {"train.algo=ic3net", "train.num_envs=4",
                                    "train.shards=2", "train.threads=1", clip,
                                    "eval.episodes=0", "train.updates=1"});
    Trainer trainer(config, dir.Sub("run" + std::to_string(norms.size())),
                    false, false);
    norms.push_back(trainer.train_update(0).grad_norm);
    for (const auto& p : trainer.policy()->named_parameters())
      if (p.key() == "action_head.weight")
        heads.push_back(p.value().detach().clone());
  }
  ASSERT_EQ(heads.size(), 2u);
  EXPECT_GT(norms[0], 0);
  EXPECT_NEAR(norms[0], norms[1], 1e-5 * norms[1]);
  EXPECT_TRUE(torch::equal(heads[0], heads[1]));
}

TEST(Ic3NetTrainer, GateWarmupNeedsAGatedKind) {
  const std::vector<std::string> warm = {"train.gate_warmup=10"};
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { Trainer::check_split(pp_config("tarmac", warm), 1); },
      "train.gate_warmup"));
  Trainer::check_split(pp_config("ic3net_tarmac", warm), 1);  // accepted
}

// With a one-update warm-up the gate head is left alone by update 0 and
// trained by update 1, while the other weights change at both.
TEST(Ic3NetTrainer, GateWarmupFreezesTheGateHeadForItsUpdates) {
  testing_util::ScratchDir dir;
  const Config config =
      pp_config("ic3net_tarmac",
                {"train.algo=ic3net", "train.num_envs=4", "train.shards=2",
                 "train.threads=1", "train.max_grad_norm=0", "eval.episodes=0",
                 "train.updates=2", "train.gate_warmup=1"});
  Trainer trainer(config, dir.Sub("run"), false, false);
  auto snapshot = [&](const std::string& name) {
    for (const auto& p : trainer.policy()->named_parameters())
      if (p.key() == name) return p.value().detach().clone();
    ADD_FAILURE() << "no parameter " << name;
    return torch::Tensor();
  };
  const torch::Tensor gate0 = snapshot("gate_head.weight");
  const torch::Tensor action0 = snapshot("action_head.weight");
  const UpdateStats first = trainer.train_update(0);
  EXPECT_EQ(first.gate_open, first.agent_steps);
  const torch::Tensor gate1 = snapshot("gate_head.weight");
  EXPECT_TRUE(torch::equal(gate0, gate1));
  EXPECT_FALSE(torch::equal(action0, snapshot("action_head.weight")));
  const UpdateStats second = trainer.train_update(1);
  EXPECT_LT(second.gate_open, second.agent_steps);
  EXPECT_FALSE(torch::equal(gate1, snapshot("gate_head.weight")));
}

TEST(Ic3NetTrainer, RunLogsGateOpen) {
  testing_util::ScratchDir dir;
  Config config = pp_config(
      "ic3net",
      {"train.algo=ic3net", "train.num_envs=2", "train.shards=1",
       "train.updates=2", "train.log_interval=1", "train.checkpoint_interval=2",
       "eval.episodes=4", "eval.num_envs=2"});
  Trainer trainer(config, dir.Sub("run"), false, false);
  ASSERT_TRUE(trainer.run());
  const std::string csv = testing_util::ReadFile(dir.Sub("run/metrics.csv"));
  EXPECT_TRUE(
      testing_util::Contains(csv.substr(0, csv.find('\n')), "gate_open"));
  EXPECT_TRUE(testing_util::Contains(csv, "env_steps_taken"));
  const std::string eval =
      testing_util::ReadFile(dir.Sub("run/final_eval.json"));
  EXPECT_TRUE(testing_util::Contains(eval, "\"gate_open\""));
  EXPECT_TRUE(testing_util::Contains(eval, "\"steps_taken\""));
}

}  // namespace
}  // namespace tarmac
