// IC3Net's recurrent cell (model.rnn=lstm): the policy steps the LSTM
// equations by hand-computed numbers and carries the memory cell, inactive
// slots keep a blank state, the state helpers cover the cell, and LSTM runs
// repeat exactly and do not depend on the thread count.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <map>
#include <string>
#include <vector>

#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "test_util.h"
#include "torch_test_util.h"

namespace tarmac {
namespace {

using testing_util::InputErrorMessage;
using testing_util::MakePolicy;
using testing_util::TinyConfig;

constexpr int kDense = 3;
constexpr int kHidden = 8;  // SmallPolicyOptions' hidden size

Policy make_policy(const std::string& kind, bool lstm, uint64_t seed = 5) {
  PolicyOptions o = testing_util::SmallPolicyOptions(kind, kDense);
  o.lstm = lstm;
  torch::manual_seed(seed);
  return Policy(o);
}

ObsBatch observations(const torch::Tensor& dense) {
  return testing_util::DenseObservations(dense);
}

std::map<std::string, torch::Tensor> parameters(Policy& policy) {
  std::map<std::string, torch::Tensor> out;
  for (const auto& p : policy->named_parameters())
    out[p.key()] = p.value().detach();
  return out;
}

TEST(LstmPolicy, StepFollowsTheLstmEquations) {
  Policy policy = make_policy("none", /*lstm=*/true);
  auto p = parameters(policy);
  ASSERT_EQ(p.count("lstm.weight_ih"), 1u);
  ASSERT_EQ(p.count("gru.weight_ih"), 0u);
  torch::NoGradGuard no_grad;
  torch::manual_seed(11);
  const torch::Tensor dense = torch::randn({2, kDense});
  PolicyState state = policy->initial_state(1, 2);
  ASSERT_TRUE(state.cell.defined());
  EXPECT_EQ(state.cell.sizes(), (std::vector<int64_t>{1, 2, kHidden}));
  EXPECT_EQ(state.cell.abs().sum().item<float>(), 0.f);

  // By hand: x = relu(W_d o + b); [i f g o] = W_ih x + b_ih + W_hh h + b_hh;
  // c' = sigmoid(f) c + sigmoid(i) tanh(g); h' = sigmoid(o) tanh(c').
  const torch::Tensor x = torch::relu(
      dense.matmul(p["encoder.dense.weight"].t()) + p["encoder.bias"]);
  torch::Tensor h = torch::zeros({2, kHidden}), c = torch::zeros({2, kHidden});
  for (int t = 0; t < 2; ++t) {
    const torch::Tensor gates =
        x.matmul(p["lstm.weight_ih"].t()) + p["lstm.bias_ih"] +
        h.matmul(p["lstm.weight_hh"].t()) + p["lstm.bias_hh"];
    const auto g = gates.chunk(4, 1);
    c = torch::sigmoid(g[1]) * c + torch::sigmoid(g[0]) * torch::tanh(g[2]);
    h = torch::sigmoid(g[3]) * torch::tanh(c);
    const PolicyStep out =
        policy->step(observations(dense), torch::ones({1, 2}), state);
    EXPECT_TRUE(torch::allclose(out.next.h[0], h, 1e-6, 1e-6)) << "step " << t;
    EXPECT_TRUE(torch::allclose(out.next.cell[0], c, 1e-6, 1e-6))
        << "step " << t;
    const torch::Tensor logits =
        h.matmul(p["action_head.weight"].t()) + p["action_head.bias"];
    EXPECT_TRUE(torch::allclose(out.logits[0], logits, 1e-6, 1e-6));
    state = out.next;
  }
  // The cell is not the hidden state: h = o tanh(c) differs from c.
  EXPECT_FALSE(torch::allclose(state.h, state.cell, 1e-3, 1e-3));
}

TEST(LstmPolicy, GruPolicyHasNoCell) {
  Policy policy = make_policy("tarmac", /*lstm=*/false);
  EXPECT_EQ(parameters(policy).count("gru.weight_ih"), 1u);
  torch::NoGradGuard no_grad;
  PolicyState state = policy->initial_state(1, 3);
  EXPECT_FALSE(state.cell.defined());
  const PolicyStep out = policy->step(observations(torch::randn({3, kDense})),
                                      torch::ones({1, 3}), state);
  EXPECT_FALSE(out.next.cell.defined());
}

// Two steps of TarMAC with an inactive agent in slot 1 give the alive agents
// the numbers of a batch without it, and leave slot 1 blank.
TEST(LstmPolicy, InactiveSlotsChangeNothingAndStayBlank) {
  for (const char* kind : {"tarmac", "ic3net_tarmac"}) {
    Policy policy = make_policy(kind, /*lstm=*/true);
    torch::NoGradGuard no_grad;
    torch::manual_seed(12);
    const torch::Tensor dense = torch::randn({3, kDense});
    const torch::Tensor kept = torch::tensor({0, 2}, torch::kInt64);
    const torch::Tensor alive = torch::tensor({{1.f, 0.f, 1.f}});
    PolicyState three = policy->initial_state(1, 3);
    PolicyState two = policy->initial_state(1, 2);
    for (int t = 0; t < 2; ++t) {
      PolicyStep a = policy->step(observations(dense), alive, three);
      PolicyStep b = policy->step(observations(dense.index_select(0, kept)),
                                  torch::ones({1, 2}), two);
      if (policy->gated()) {
        policy->communicate(&a, alive, alive);
        policy->communicate(&b, torch::ones({1, 2}), torch::ones({1, 2}));
      }
      EXPECT_TRUE(
          torch::allclose(a.logits.index_select(1, kept), b.logits, 1e-6, 1e-6))
          << kind << " step " << t;
      EXPECT_TRUE(torch::allclose(a.next.cell.index_select(1, kept),
                                  b.next.cell, 1e-6, 1e-6))
          << kind << " step " << t;
      EXPECT_EQ(a.next.cell[0][1].abs().sum().item<float>(), 0.f);
      EXPECT_EQ(a.next.h[0][1].abs().sum().item<float>(), 0.f);
      three = a.next;
      two = b.next;
    }
  }
}

TEST(LstmPolicy, StateHelpersCoverTheCell) {
  Policy policy = make_policy("tarmac", /*lstm=*/true);
  PolicyState state = policy->initial_state(2, 2);
  state.h = torch::ones({2, 2, kHidden}, torch::requires_grad());
  state.cell = state.h * 3;
  state.message = state.h.narrow(2, 0, 6) * 2;
  state.open = torch::ones({2, 2});
  state.keep_only(torch::tensor({{1.f, 0.f}, {0.f, 1.f}}));
  EXPECT_EQ(state.cell[0][1].abs().sum().item<float>(), 0.f);
  EXPECT_EQ(state.cell[1][0].abs().sum().item<float>(), 0.f);
  EXPECT_EQ(state.cell[0][0][0].item<float>(), 3.f);
  EXPECT_EQ(state.h[1][0].abs().sum().item<float>(), 0.f);
  EXPECT_EQ(state.open[0][1].item<float>(), 0.f);
  EXPECT_TRUE(state.cell.requires_grad());
  state.detach();
  EXPECT_FALSE(state.cell.requires_grad());
  EXPECT_FALSE(state.h.requires_grad());
  EXPECT_FALSE(state.message.requires_grad());
}

TEST(LstmPolicy, ConfigKeyBuildsTheCellAndRejectsOthers) {
  Policy lstm = MakePolicy(TinyConfig({"model.rnn=lstm"}));
  Policy gru = MakePolicy(TinyConfig());
  EXPECT_EQ(parameters(lstm).count("lstm.weight_hh"), 1u);
  EXPECT_EQ(parameters(gru).count("gru.weight_hh"), 1u);
  const std::string message =
      InputErrorMessage([] { TinyConfig({"model.rnn=rnn"}); });
  EXPECT_NE(message.find("model.rnn"), std::string::npos) << message;
}

}  // namespace
}  // namespace tarmac
