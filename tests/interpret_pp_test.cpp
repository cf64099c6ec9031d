// Whom predators attend to (tarmac analyze --figure pp_attention) on
// hand-built Predator-Prey replays: relations to the prey, the row filter,
// closed gates, pooled means, standard errors over episodes, and errors.
#include "tarmac/eval/interpret_pp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "replay_test_util.h"
#include "test_util.h"

namespace tarmac {
namespace {

using testing_util::ThrowsInputError;

// Four predators on a 10x10 grid, vision 1, the prey at (5, 5).
ReplayHeader PpHeader(int rounds = 1) {
  ReplayHeader h;
  h.env_name = "predator_prey";
  h.env_params = {{"difficulty", "medium"}};
  h.rows = h.cols = 10;
  h.max_agents = 4;
  h.max_steps = 40;
  h.action_names = {"up", "right", "down", "left", "stay"};
  h.scene = {{"dim", 10},
             {"vision", 1},
             {"predators", 4},
             {"prey_comm", false},
             {"prey", {5, 5}}};
  h.comm = rounds > 0 ? "ic3net_tarmac" : "ic3net";
  h.rounds = rounds;
  return h;
}

ReplayAgent Predator(int row, int col, bool open = true) {
  ReplayAgent a;
  a.alive = true;
  a.row = row;
  a.col = col;
  a.action = 4;
  a.probs = {0, 0, 0, 0, 1};
  a.gate = open ? 0.9 : 0.1;
  a.gate_open = open;
  return a;
}

// Slot 0 on the prey, 1 in view of it, 2 and 3 far; slot 3's gate closed in
// the second step (its column is then 0).
ReplayStep First() {
  ReplayStep s;
  s.t = 0;
  s.n_active = 4;
  s.agents = {Predator(5, 5), Predator(4, 6), Predator(0, 0), Predator(9, 0)};
  s.attention_ids = {0, 1, 2, 3};
  s.attention = {{{0.1, 0.5, 0.2, 0.2},
                  {0.4, 0.3, 0.2, 0.1},
                  {0.6, 0.2, 0.1, 0.1},
                  {0.3, 0.3, 0.3, 0.1}}};
  return s;
}

ReplayStep Second() {
  ReplayStep s = First();
  s.t = 1;
  s.agents[3] = Predator(9, 0, /*open=*/false);
  s.attention = {{{0.2, 0.4, 0.4, 0.0},
                  {0.5, 0.2, 0.3, 0.0},
                  {0.7, 0.2, 0.1, 0.0},
                  {0.5, 0.25, 0.25, 0.0}}};
  return s;
}

Replay Episode(std::vector<ReplayStep> steps) {
  Replay r;
  r.header = PpHeader();
  r.steps = std::move(steps);
  r.footer.steps = static_cast<int>(r.steps.size());
  return r;
}

TEST(PpAttention, RelationToThePreyUsesTheChebyshevDistanceAndVision) {
  EXPECT_EQ(prey_relation(5, 5, 5, 5, 1), kOnPrey);
  EXPECT_EQ(prey_relation(4, 6, 5, 5, 1), kInView);
  EXPECT_EQ(prey_relation(3, 5, 5, 5, 1), kFar);
  EXPECT_EQ(prey_relation(4, 6, 5, 5, 0), kFar);
  EXPECT_EQ(prey_relation(3, 7, 5, 5, 2), kInView);
}

TEST(PpAttention, HandWorkedEpisodeGivesThePooledMeansPerSender) {
  PpAttention data(-1);
  data.add(Episode({First(), Second()}), "hand");
  EXPECT_EQ(data.episodes(), 1);
  EXPECT_EQ(data.round(), 0);
  // Step 2, row 2: the only other far predator is silent, so no choice.
  EXPECT_EQ(data.rows(kFar), 3);
  EXPECT_EQ(data.rows(kOnPrey), 2);
  EXPECT_EQ(data.rows(kInView), 2);
  EXPECT_NEAR(data.mean(kFar, kOnPrey), (0.6 + 0.3 + 0.5) / 3, 1e-12);
  EXPECT_NEAR(data.mean(kFar, kInView), (0.2 + 0.3 + 0.25) / 3, 1e-12);
  EXPECT_NEAR(data.mean(kFar, kFar), (0.1 + 0.3 + 0.25) / 3, 1e-12);
  // Step 2, row 3 has its own gate closed: its self weight does not count.
  EXPECT_NEAR(data.mean(kFar, kSelfGroup), 0.1, 1e-12);
  EXPECT_EQ(data.pairs(kFar, kSelfGroup), 2);
  EXPECT_NEAR(data.mean(kOnPrey, kSelfGroup), 0.15, 1e-12);
  EXPECT_NEAR(data.mean(kOnPrey, kInView), 0.45, 1e-12);
  EXPECT_NEAR(data.mean(kOnPrey, kFar), 0.8 / 3, 1e-12);
  EXPECT_NEAR(data.mean(kInView, kOnPrey), 0.45, 1e-12);
  EXPECT_NEAR(data.mean(kInView, kFar), 0.2, 1e-12);
  EXPECT_TRUE(std::isnan(data.mean(kFar, kPreyGroup)));
  EXPECT_TRUE(std::isnan(data.standard_error(kFar, kOnPrey)));  // 1 episode
}

TEST(PpAttention, StandardErrorIsOverPerEpisodeMeans) {
  PpAttention data(0);
  data.add(Episode({First(), Second()}), "a");
  data.add(Episode({First()}), "b");
  // On-prey self weight: episode means 0.15 and 0.1; SE of two is |d| / 2.
  EXPECT_NEAR(data.standard_error(kOnPrey, kSelfGroup), 0.025, 1e-12);
  EXPECT_NEAR(data.mean(kOnPrey, kSelfGroup), (0.1 + 0.2 + 0.1) / 3, 1e-12);
  const nlohmann::ordered_json j = data.to_json();
  EXPECT_EQ(j["episodes"], 2);
  EXPECT_EQ(j["receivers"]["on_prey"]["rows"], 3);
  EXPECT_EQ(j["receivers"]["on_prey"]["senders"]["self"]["pairs"], 3);
  EXPECT_TRUE(j["receivers"]["far"]["senders"]["prey"]["mean"].is_null());
  const viz::Image image = data.render();
  EXPECT_GT(image.width(), 0);
}

TEST(PpAttention, OtherEnvironmentsMissingRoundsAndNoAttentionAreRefused) {
  Replay tj;
  tj.header = testing_util::TjHeader("easy");
  EXPECT_TRUE(ThrowsInputError([&] { PpAttention(-1).add(tj, "tj"); },
                               "needs Predator-Prey replays"));
  EXPECT_TRUE(
      ThrowsInputError([&] { PpAttention(1).add(Episode({First()}), "x"); },
                       "communication round"));
  Replay silent = Episode({});
  silent.header = PpHeader(0);
  EXPECT_TRUE(ThrowsInputError([&] { PpAttention(-1).add(silent, "s"); },
                               "records no attention"));
  Replay other = Episode({First()});
  other.header.env_params["difficulty"] = "hard";
  PpAttention data(-1);
  data.add(Episode({First()}), "first");
  EXPECT_TRUE(ThrowsInputError([&] { data.add(other, "other"); },
                               "preset or rounds differ"));
}

}  // namespace
}  // namespace tarmac
