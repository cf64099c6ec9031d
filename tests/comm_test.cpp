// Communication modules on small hand-computed cases.
#include "tarmac/models/comm.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "tarmac/util/params.h"
#include "torch_test_util.h"

namespace tarmac {
namespace {

using testing_util::set_linear;

TEST(TarmacComm, HandComputedAttention) {
  // hidden 2, d_k 1, d_v 1: k = h0, q = h1, v = h0 + h1.
  TarmacComm comm(2, 1, 1, 1);
  set_linear(comm, "kqv", torch::tensor({{1.f, 0.f}, {0.f, 1.f}, {1.f, 1.f}}),
             torch::zeros({3}));
  torch::Tensor h = torch::tensor({{{1.f, 2.f}, {3.f, -1.f}}});  // [1, 2, 2]
  torch::Tensor alive = torch::ones({1, 2});
  CommOutput out = comm.forward(h, alive);
  // Receiver 0 has q = 2; keys are 1 and 3 -> scores 2 and 6 (scale 1/sqrt(1)).
  const double a01 = std::exp(6.0) / (std::exp(2.0) + std::exp(6.0));
  // Receiver 1 has q = -1 -> scores -1 and -3.
  const double a10 = std::exp(-1.0) / (std::exp(-1.0) + std::exp(-3.0));
  torch::Tensor w = out.weights[0];
  EXPECT_NEAR(w[0][0][1].item<double>(), a01, 1e-6);
  EXPECT_NEAR(w[0][1][0].item<double>(), a10, 1e-6);
  // Values are 3 and 2.
  EXPECT_NEAR(out.message[0][0][0].item<double>(), (1 - a01) * 3 + a01 * 2,
              1e-5);
  EXPECT_NEAR(out.message[0][1][0].item<double>(), a10 * 3 + (1 - a10) * 2,
              1e-5);
}

TEST(TarmacComm, ScalesByRootKeyDim) {
  TarmacComm comm(2, 2, 1, 1);
  // k = (h0, h0), q = (h1, h1): q.k = 2 h0 h1, scaled by 1/sqrt(2).
  set_linear(comm, "kqv",
             torch::tensor(
                 {{1.f, 0.f}, {1.f, 0.f}, {0.f, 1.f}, {0.f, 1.f}, {1.f, 0.f}}),
             torch::zeros({5}));
  torch::Tensor h = torch::tensor({{{1.f, 1.f}, {0.f, 1.f}}});
  CommOutput out = comm.forward(h, torch::ones({1, 2}));
  const double s00 = 2.0 / std::sqrt(2.0), s01 = 0.0;
  const double a00 = std::exp(s00) / (std::exp(s00) + std::exp(s01));
  EXPECT_NEAR(out.weights[0][0][0][0].item<double>(), a00, 1e-6);
}

TEST(TarmacComm, MasksInactiveAgentsAndRowsSumToOne) {
  torch::manual_seed(0);
  TarmacComm comm(8, 4, 3, 2);
  torch::Tensor h = torch::randn({3, 4, 8});
  torch::Tensor alive = torch::tensor(
      {{1.f, 1.f, 0.f, 1.f}, {0.f, 0.f, 0.f, 0.f}, {1.f, 0.f, 0.f, 0.f}});
  CommOutput out = comm.forward(h, alive);
  ASSERT_EQ(out.weights.size(), 2u);
  for (const auto& w : out.weights) {
    EXPECT_FALSE(torch::isnan(w).any().item<bool>());
    torch::Tensor rows = w.sum(2);
    for (int e = 0; e < 3; ++e) {
      for (int j = 0; j < 4; ++j) {
        const double expected =
            alive[e][j].item<double>();  // alive rows sum to 1, dead to 0
        EXPECT_NEAR(rows[e][j].item<double>(), expected, 1e-6) << e << "," << j;
        for (int i = 0; i < 4; ++i) {
          if (alive[e][i].item<float>() == 0)
            EXPECT_EQ(w[e][j][i].item<float>(), 0.f);
        }
      }
    }
  }
  // Dead receivers get a zero message; an agent alone attends only to itself.
  EXPECT_EQ(out.message[0][2].abs().sum().item<float>(), 0.f);
  EXPECT_EQ(out.message[1].abs().sum().item<float>(), 0.f);
  EXPECT_NEAR(out.weights[0][2][0][0].item<double>(), 1.0, 1e-6);
}

TEST(TarmacComm, InactiveSendersDoNotChangeMessages) {
  torch::manual_seed(1);
  TarmacComm comm(8, 4, 3, 1);
  torch::Tensor h = torch::randn({1, 3, 8});
  torch::Tensor alive = torch::tensor({{1.f, 0.f, 1.f}});
  CommOutput a = comm.forward(h, alive);
  torch::Tensor h2 = h.clone();
  h2[0][1] = torch::randn({8}) * 10;  // whatever the dead agent's state is
  CommOutput b = comm.forward(h2, alive);
  EXPECT_TRUE(torch::allclose(a.message, b.message));
}

TEST(TarmacComm, PermutationEquivariant) {
  torch::manual_seed(2);
  for (int rounds : {1, 2, 3}) {
    TarmacComm comm(8, 4, 5, rounds);
    torch::Tensor h = torch::randn({2, 5, 8});
    torch::Tensor alive =
        torch::tensor({{1.f, 1.f, 0.f, 1.f, 1.f}, {1.f, 1.f, 1.f, 1.f, 1.f}});
    torch::Tensor perm = torch::tensor({3, 0, 4, 1, 2}, torch::kInt64);
    CommOutput a = comm.forward(h, alive);
    CommOutput b =
        comm.forward(h.index_select(1, perm), alive.index_select(1, perm));
    EXPECT_TRUE(torch::allclose(a.message.index_select(1, perm), b.message,
                                1e-5, 1e-6));
    for (int r = 0; r < rounds; ++r) {
      torch::Tensor wp =
          a.weights[r].index_select(1, perm).index_select(2, perm);
      EXPECT_TRUE(torch::allclose(wp, b.weights[r], 1e-5, 1e-6));
    }
  }
}

TEST(TarmacComm, SecondRoundUsesNextStateOfEquation4) {
  torch::manual_seed(3);
  TarmacComm two(4, 2, 3, 2);
  torch::Tensor h = torch::randn({1, 3, 4});
  torch::Tensor alive = torch::ones({1, 3});
  CommOutput out = two.forward(h, alive);
  // Recompute round 2 by hand from the module's own parameters.
  auto params = two.named_parameters();
  torch::Tensor wk = params["kqv.weight"], bk = params["kqv.bias"];
  torch::Tensor wn = params["next_state.weight"],
                bn = params["next_state.bias"];
  auto attend = [&](const torch::Tensor& s) {
    torch::Tensor kqv = torch::matmul(s, wk.t()) + bk;
    torch::Tensor k = kqv.narrow(2, 0, 2), q = kqv.narrow(2, 2, 2),
                  v = kqv.narrow(2, 4, 3);
    torch::Tensor a =
        torch::softmax(torch::bmm(q, k.transpose(1, 2)) / std::sqrt(2.0), 2);
    return std::make_pair(a, torch::bmm(a, v));
  };
  auto [a1, c1] = attend(h);
  torch::Tensor h_prime =
      torch::tanh(torch::matmul(torch::cat({c1, h}, 2), wn.t()) + bn);
  auto [a2, c2] = attend(h_prime);
  EXPECT_TRUE(torch::allclose(out.weights[0], a1, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(out.weights[1], a2, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(out.message, c2, 1e-5, 1e-6));
}

TEST(MeanComm, AveragesAliveValuesSelfIncluded) {
  MeanComm comm(2, 1);
  set_linear(comm, "value", torch::tensor({{1.f, 0.f}}),
             torch::zeros({1}));  // v = h0
  torch::Tensor h = torch::tensor({{{2.f, 0.f}, {4.f, 0.f}, {100.f, 0.f}}});
  torch::Tensor alive = torch::tensor({{1.f, 1.f, 0.f}});
  CommOutput out = comm.forward(h, alive);
  EXPECT_NEAR(out.message[0][0][0].item<double>(), 3.0, 1e-6);
  EXPECT_NEAR(out.message[0][1][0].item<double>(), 3.0, 1e-6);
  EXPECT_EQ(out.message[0][2][0].item<float>(), 0.f);
  EXPECT_NEAR(out.weights[0][0][0][1].item<double>(), 0.5, 1e-6);
}

TEST(CommNetComm, AveragesOtherAgentsThroughLinearMap) {
  CommNetComm comm(2);
  set_linear(comm, "map", torch::tensor({{2.f, 0.f}, {0.f, 1.f}}),
             torch::tensor({1.f, 0.f}));
  torch::Tensor h =
      torch::tensor({{{1.f, 1.f}, {3.f, 5.f}, {5.f, 9.f}, {7.f, 7.f}}});
  torch::Tensor alive = torch::tensor({{1.f, 1.f, 1.f, 0.f}});
  CommOutput out = comm.forward(h, alive);
  // Agent 0 hears the mean of agents 1 and 2: (4, 7) -> (2*4 + 1, 7).
  EXPECT_NEAR(out.message[0][0][0].item<double>(), 9.0, 1e-5);
  EXPECT_NEAR(out.message[0][0][1].item<double>(), 7.0, 1e-5);
  // Agent 2 hears agents 0 and 1: (2, 3) -> (5, 3).
  EXPECT_NEAR(out.message[0][2][0].item<double>(), 5.0, 1e-5);
  EXPECT_EQ(out.weights[0][0][1][1].item<float>(), 0.f);  // no self
  EXPECT_EQ(out.message[0][3].abs().sum().item<float>(), 0.f);
}

TEST(CommModules, FactoryRejectsUnknownKind) {
  CommOptions o;
  o.kind = "telepathy";
  EXPECT_THROW(make_comm(o), InputError);
  for (const char* kind : {"none", "mean", "commnet", "tarmac"}) {
    o.kind = kind;
    EXPECT_NE(make_comm(o), nullptr);
  }
}

}  // namespace
}  // namespace tarmac
