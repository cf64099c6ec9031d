// Figure 4 numbers from hand-built replays: attention received and attended
// counts per step, per-cell means, shifted Spearman correlations, and the
// JSON and errors of the analysis.
#include "tarmac/eval/interpret.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "replay_test_util.h"
#include "tarmac/eval/interpret_output.h"
#include "tarmac/eval/stats.h"
#include "test_util.h"

namespace tarmac {
namespace {

using testing_util::Alive;
using testing_util::Finish;
using testing_util::Step;
using testing_util::ThrowsInputError;
using testing_util::TjHeader;

// Receivers are rows: w[j][i] is what j gives to i.
const std::vector<std::vector<double>> kThree = {
    {0.5, 0.3, 0.2}, {0.6, 0.2, 0.2}, {0.1, 0.1, 0.8}};

ReplayStep ThreeCars(int t) {
  return Step(t, 5,
              {{0, Alive(0, 3, 0, 0.2)},
               {2, Alive(1, 3, 1, 0.6)},
               {4, Alive(3, 0, 0, 0.1)}},
              kThree);
}

ReplayStep OneCar(int t) {
  return Step(t, 5, {{1, Alive(3, 0, 0, 0.4)}}, {{1}});
}

TEST(Interpret, AttentionReceivedAveragesOverTheOtherReceivers) {
  const std::vector<double> received = attention_received(ThreeCars(0), 0);
  ASSERT_EQ(received.size(), 3u);
  EXPECT_NEAR(received[0], (0.6 + 0.1) / 2, 1e-12);
  EXPECT_NEAR(received[1], (0.3 + 0.1) / 2, 1e-12);
  EXPECT_NEAR(received[2], (0.2 + 0.2) / 2, 1e-12);
  EXPECT_TRUE(std::isnan(attention_received(OneCar(0), 0)[0]));
}

TEST(Interpret, AttendedCountsDistinctSendersAboveTheThresholdWithoutSelf) {
  EXPECT_EQ(attended_count(ThreeCars(0), 0, 0.1), 3);
  // At 0.25 sender 2 gets 0.2 from both others (its 0.8 self-weight does not
  // count).
  EXPECT_EQ(attended_count(ThreeCars(0), 0, 0.25), 2);
  EXPECT_EQ(attended_count(ThreeCars(0), 0, 0.6), 0);
  EXPECT_EQ(attended_count(OneCar(0), 0, 0.1), 0);
}

Replay Episode(const std::vector<bool>& three) {
  Replay r;
  r.header = TjHeader("easy");
  for (size_t t = 0; t < three.size(); ++t) {
    r.steps.push_back(three[t] ? ThreeCars(t) : OneCar(t));
  }
  Finish(&r, true);
  return r;
}

TEST(Interpret, CellMeansAndShiftedSpearmanOverEpisodes) {
  Interpretation data(InterpretOptions{});
  data.add(Episode({false, true, true, false}), "a");
  data.add(Episode({true, false, true}), "b");
  EXPECT_EQ(data.episodes(), 2);
  EXPECT_EQ(data.round(), 0);
  EXPECT_EQ(data.brake_action(), 1);
  // (3, 0): the lone car (P(brake) 0.4) 3 times, car 4 of ThreeCars (0.1) 4
  // times.
  EXPECT_EQ(data.brake().count[3 * 7 + 0], 7);
  EXPECT_NEAR(data.brake().mean(3, 0), (3 * 0.4 + 4 * 0.1) / 7, 1e-12);
  EXPECT_NEAR(data.brake().mean(1, 3), 0.6, 1e-12);
  EXPECT_TRUE(std::isnan(data.brake().mean(0, 0)));
  // A lone car receives no attention; car 4 of ThreeCars receives 0.2.
  EXPECT_EQ(data.attention().count[3 * 7 + 0], 4);
  EXPECT_NEAR(data.attention().mean(3, 0), 0.2, 1e-12);
  EXPECT_NEAR(data.attention().mean(0, 3), 0.35, 1e-12);

  EXPECT_EQ(data.active()[0], (std::vector<int>{1, 3, 3, 1}));
  EXPECT_EQ(data.attended()[1], (std::vector<int>{3, 0, 3}));
  // Shift 1: (active(t), attended(t + 1)) pairs (1,3) (3,3) (3,0) and (3,0)
  // (1,3).
  EXPECT_EQ(data.shifted_pairs(1), 5);
  EXPECT_NEAR(data.shifted_spearman(1),
              spearman({1, 3, 3, 3, 1}, {3, 3, 0, 0, 3}), 1e-12);
  EXPECT_NEAR(data.shifted_spearman(0), 1.0, 1e-12);  // attended = 0 or 3
  // With at least 2 active: (3,3) and (3,0) of episode a, (3,0) of b.
  EXPECT_EQ(data.shifted_pairs(1, 2), 3);
  EXPECT_TRUE(std::isnan(data.shifted_spearman(1, 2)));  // active always 3
  EXPECT_EQ(data.shifted_pairs(4), 0);
  EXPECT_TRUE(std::isnan(data.shifted_spearman(4)));

  std::vector<double> se;
  const std::vector<double> curve =
      Interpretation::mean_curve(data.active(), &se);
  EXPECT_EQ(curve, (std::vector<double>{2, 2, 3, 1}));
  EXPECT_NEAR(se[0], 1.0, 1e-12);  // sd of {1, 3} is sqrt(2), / sqrt(2)
  EXPECT_EQ(se[3], 0.0);

  const nlohmann::json j =
      nlohmann::json::parse(interpretation_json(data, "active_vs_attended"));
  EXPECT_EQ(j["spearman"][1]["pairs"], 5);
  EXPECT_EQ(j["spearman"][4]["pooled"], nullptr);
  EXPECT_EQ(j["paper_spearman"]["shift_3"], 0.53);
  const nlohmann::json brake =
      nlohmann::json::parse(interpretation_json(data, "brake_heatmap"));
  EXPECT_EQ(brake["count"][3][0], 7);
  EXPECT_EQ(brake["mean"][0][0], nullptr);
  EXPECT_EQ(brake["agent_steps"], 8 + 7);  // all alive agent-steps
}

TEST(Interpret, MixedSettingsAndMissingRoundsAreRefused) {
  Interpretation data(InterpretOptions{});
  data.add(Episode({true}), "a");
  Replay hard = Episode({true});
  hard.header = TjHeader("hard");
  EXPECT_TRUE(ThrowsInputError([&] { data.add(hard, "b.jsonl"); }, "b.jsonl"));
  InterpretOptions second;
  second.round = 1;
  Interpretation data2(second);
  EXPECT_TRUE(ThrowsInputError([&] { data2.add(Episode({true}), "c.jsonl"); },
                               "c.jsonl: no communication round 1"));
  EXPECT_TRUE(ThrowsInputError([&] { interpretation_json(data, "fig4d"); },
                               "unknown figure 'fig4d'"));
}

}  // namespace
}  // namespace tarmac
