// Generalised advantage estimation and team returns on hand-computed
// sequences.
#include "tarmac/train/advantage.h"

#include <gtest/gtest.h>

#include "tarmac/train/config.h"
#include "tarmac/train/trainer.h"
#include "test_util.h"

namespace tarmac {
namespace {

// Two agent slots over 3 steps. Slot 0: rewards 1, 0, 2, values 0.5, 1, 1,
// in the episode throughout. Slot 1: acts at step 0 and leaves (continues 0),
// absent at steps 1 and 2.
struct Case {
  std::vector<float> reward = {1, 3, 0, 0, 2, 0};
  std::vector<float> continues = {1, 0, 1, 0, 0, 0};
  std::vector<float> alive = {1, 1, 1, 0, 1, 0};
  std::vector<float> value = {0.5f, 1, 1, 0, 1, 0};
};

TEST(Gae, MatchesHandComputedValues) {
  const Case c;
  // gamma 0.9, lambda 0.5. Slot 0: A2 = 2 - 1 = 1; A1 = (0 + 0.9 - 1) +
  // 0.45 * 1 = 0.35; A0 = (1 + 0.9 - 0.5) + 0.45 * 0.35 = 1.5575. Slot 1:
  // A0 = 3 - 1 (it leaves, nothing is bootstrapped).
  const std::vector<float> a =
      gae_advantages(c.reward, c.continues, c.alive, c.value, 3, 2, 0.9f, 0.5f);
  EXPECT_NEAR(a[4], 1.f, 1e-6);
  EXPECT_NEAR(a[2], 0.35f, 1e-6);
  EXPECT_NEAR(a[0], 1.5575f, 1e-6);
  EXPECT_NEAR(a[1], 2.f, 1e-6);
  EXPECT_EQ(a[3], 0.f);
  EXPECT_EQ(a[5], 0.f);
}

TEST(Gae, LambdaOneIsReturnMinusValue) {
  const Case c;
  const std::vector<float> a =
      gae_advantages(c.reward, c.continues, c.alive, c.value, 3, 2, 0.9f, 1.f);
  // G0 = 1 + 0.9 * 0 + 0.81 * 2 = 2.62, G1 = 1.8, G2 = 2.
  EXPECT_NEAR(a[0], 2.62f - 0.5f, 1e-6);
  EXPECT_NEAR(a[2], 1.8f - 1.f, 1e-6);
  EXPECT_NEAR(a[4], 2.f - 1.f, 1e-6);
  // lambda 0: one-step TD errors.
  const std::vector<float> td =
      gae_advantages(c.reward, c.continues, c.alive, c.value, 3, 2, 0.9f, 0.f);
  EXPECT_NEAR(td[0], 1.f + 0.9f * 1.f - 0.5f, 1e-6);
  EXPECT_NEAR(td[2], 0.9f - 1.f, 1e-6);
}

TEST(Gae, RejectedWithIc3NetTraining) {
  const std::string path = std::string(testing_util::kSourceDir) +
                           "/configs/pp/easy_ic3net_tarmac.yaml";
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] {
        Trainer::check_split(Config::load(path, {"train.gae_lambda=0.9"}), 1);
      },
      "train.gae_lambda"));
  Trainer::check_split(Config::load(path), 1);  // the default is accepted
}

TEST(TeamReturns, SumTheTeamsRewardsWhoeverLeaves) {
  // The Case above as one environment of two slots: team rewards 1 + 3 = 4,
  // 0, 2. G2 = 2, G1 = 0 + 0.9 * 2 = 1.8, G0 = 4 + 0.9 * 1.8 = 5.62. Slot 1
  // leaves after step 0 but its return still counts what the team earns
  // later; absent slots get 0.
  const Case c;
  const std::vector<float> g = team_returns(c.reward, c.alive, 3, 1, 2, 0.9f);
  EXPECT_NEAR(g[0], 5.62f, 1e-5);
  EXPECT_NEAR(g[1], 5.62f, 1e-5);
  EXPECT_NEAR(g[2], 1.8f, 1e-6);
  EXPECT_EQ(g[3], 0.f);
  EXPECT_NEAR(g[4], 2.f, 1e-6);
  EXPECT_EQ(g[5], 0.f);
}

TEST(TeamReturns, EnvironmentsStaySeparateAndAbsentRewardsDoNotCount) {
  // Two environments of one slot over 2 steps; in environment 1 the slot is
  // absent at step 1, so the reward recorded there is ignored.
  const std::vector<float> reward = {1, 10, 2, 5};
  const std::vector<float> alive = {1, 1, 1, 0};
  const std::vector<float> g = team_returns(reward, alive, 2, 2, 1, 0.5f);
  EXPECT_NEAR(g[0], 1 + 0.5f * 2, 1e-6);
  EXPECT_NEAR(g[1], 10.f, 1e-6);
  EXPECT_NEAR(g[2], 2.f, 1e-6);
  EXPECT_EQ(g[3], 0.f);
}

TEST(TeamReturns, RejectedWithIc3NetTrainingOrGae) {
  const std::string dir = std::string(testing_util::kSourceDir) + "/configs/";
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] {
        Trainer::check_split(Config::load(dir + "pp/easy_ic3net_tarmac.yaml",
                                          {"train.team_reward=true"}),
                             1);
      },
      "train.team_reward: only train.algo a2c"));
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] {
        Trainer::check_split(
            Config::load(dir + "tj/hard_tarmac2.yaml",
                         {"train.team_reward=true", "train.gae_lambda=0.95"}),
            1);
      },
      "train.team_reward needs train.gae_lambda 1"));
  Trainer::check_split(
      Config::load(dir + "tj/hard_tarmac2.yaml", {"train.team_reward=true"}),
      1);
}

}  // namespace
}  // namespace tarmac
