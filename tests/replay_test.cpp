// Replays: the JSON-lines schema round trip and its error messages, a
// recorded episode checked step by step against the environment and the
// model, determinism, and the replay / render / analyze commands end to end.
#include "tarmac/eval/replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "replay_test_util.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/eval/replay_recorder.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/rollout.h"
#include "test_util.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;
using testing_util::Alive;
using testing_util::CommandResult;
using testing_util::Contains;
using testing_util::Finish;
using testing_util::ReadFile;
using testing_util::RunCli;
using testing_util::ScratchDir;
using testing_util::ShellQuote;
using testing_util::Step;
using testing_util::ThrowsInputError;
using testing_util::TinyConfig;
using testing_util::TjHeader;
using testing_util::WriteFile;

Replay HandBuiltReplay() {
  Replay r;
  r.header = TjHeader("easy");
  ReplayAgent a = Alive(0, 3, 0, 0.123456, "S");
  a.spawned = true;
  a.observation = {{"route", 0}, {"route_pos", 0}};
  ReplayAgent b = Alive(3, 0, 1, 0.9, "S");
  b.reward = -10.01;
  r.steps.push_back(Step(0, 5, {{1, a}}, {{1.0}}));
  r.steps.push_back(Step(1, 5, {{1, Alive(1, 3, 0, 0.2)}, {4, b}},
                         {{0.7, 0.3}, {0.123449, 0.876551}}));
  r.steps[1].collisions = 2;
  Finish(&r, false);
  r.footer.final_positions[1] = {2, 3};
  return r;
}

TEST(Replay, JsonLinesRoundTripKeepsEveryField) {
  const Replay r = HandBuiltReplay();
  const std::string text = replay_to_jsonl(r);
  const Replay back = replay_from_jsonl(text, "mem");
  EXPECT_EQ(replay_to_jsonl(back), text);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.header.scene, r.header.scene);
  EXPECT_EQ(back.header.action_names,
            (std::vector<std::string>{"gas", "brake"}));
  EXPECT_EQ(back.header.rows, 7);
  const ReplayAgent& a = back.steps[0].agents[1];
  EXPECT_TRUE(a.alive);
  EXPECT_TRUE(a.spawned);
  EXPECT_EQ(a.row, 0);
  EXPECT_EQ(a.col, 3);
  EXPECT_DOUBLE_EQ(a.probs[1], 0.1235);  // rounded to 4 decimals
  EXPECT_EQ(a.observation["route"], 0);
  EXPECT_FALSE(a.gate.has_value());
  EXPECT_FALSE(back.steps[0].agents[0].alive);
  EXPECT_EQ(back.steps[0].agents[0].row, -1);
  EXPECT_EQ(back.steps[1].attention_ids, (std::vector<int>{1, 4}));
  EXPECT_DOUBLE_EQ(back.steps[1].attention[0][1][0], 0.1234);
  EXPECT_DOUBLE_EQ(back.steps[1].agents[4].reward, -10.01);
  EXPECT_EQ(back.steps[1].collisions, 2);
  EXPECT_EQ(back.footer.success, false);
  EXPECT_EQ(back.footer.final_positions[1], (std::pair<int, int>{2, 3}));
  // One header, two steps and a footer, each one JSON object per line.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);
}

TEST(Replay, MalformedFilesNameTheFileAndLine) {
  const std::string text = replay_to_jsonl(HandBuiltReplay());
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  auto join = [](const std::vector<std::string>& ls) {
    std::string out;
    for (const auto& l : ls) out += l + "\n";
    return out;
  };
  std::vector<std::string> broken = lines;
  broken[2] = "{\"t\": 1, ";
  EXPECT_TRUE(ThrowsInputError(
      [&] { replay_from_jsonl(join(broken), "ep.jsonl"); }, "ep.jsonl:3:"));
  broken = lines;
  broken[1].replace(broken[1].find("\"n_active\""), 10, "\"n_activ\"");
  EXPECT_TRUE(ThrowsInputError(
      [&] { replay_from_jsonl(join(broken), "ep.jsonl"); }, "ep.jsonl:2:"));
  broken = lines;
  broken[0].replace(broken[0].find("\"version\":1"), 11, "\"version\":9");
  EXPECT_TRUE(
      ThrowsInputError([&] { replay_from_jsonl(join(broken), "ep.jsonl"); },
                       "ep.jsonl:1: schema version 9"));
  broken = lines;
  broken.pop_back();
  EXPECT_TRUE(ThrowsInputError(
      [&] { replay_from_jsonl(join(broken), "ep.jsonl"); }, "no footer"));
  EXPECT_TRUE(ThrowsInputError([&] { read_replay_file("/nonexistent.jsonl"); },
                               "/nonexistent.jsonl"));
}

// A freshly initialised tiny policy (TarMAC, 2 rounds) and its config.
struct TinyModel {
  Config config = TinyConfig();
  Policy policy = [this] {
    torch::manual_seed(11);
    return testing_util::MakePolicy(config);
  }();
};

std::vector<Replay> Record(TinyModel& m, int episodes, uint64_t seed,
                           int num_envs) {
  ReplayRecordOptions options;
  options.episodes = episodes;
  options.seed = seed;
  options.num_envs = num_envs;
  std::vector<Replay> out;
  record_replays(m.policy, m.config, options,
                 [&](const Replay& r) { out.push_back(r); });
  return out;
}

TEST(Replay, RecordedEpisodeMatchesTheEnvironmentAndTheModel) {
  TinyModel m;
  torch::NoGradGuard no_grad;
  const std::vector<Replay> replays = Record(m, 3, 5, 2);
  ASSERT_EQ(replays.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const Replay& r = replays[k];
    EXPECT_EQ(r.header.episode, k);
    EXPECT_EQ(r.header.rounds, 2);
    // Replay episode k against evaluation episode k, stepped by hand with the
    // recorded actions.
    auto env = make_env(m.config.env_name(), m.config.env(), 1);
    start_eval_episodes(*env, 5, k);
    const int n = env->spec().max_agents;
    PolicyState state = m.policy->initial_state(1, n);
    ASSERT_EQ(static_cast<int>(r.steps.size()), env->spec().max_steps);
    for (const ReplayStep& step : r.steps) {
      std::vector<float> alive(n), fresh(n);
      std::vector<int32_t> actions(n, 0);
      for (int i = 0; i < n; ++i) {
        const ReplayAgent& a = step.agents[i];
        ASSERT_EQ(a.alive, env->alive()[i] != 0) << "t " << step.t;
        int row, col;
        env->agent_position(0, i, &row, &col);
        if (a.alive) {
          EXPECT_EQ(a.row, row);
          EXPECT_EQ(a.col, col);
          actions[i] = a.action;
        }
        alive[i] = a.alive ? 1.f : 0.f;
        fresh[i] = env->spawned()[i] ? 0.f : 1.f;
      }
      torch::Tensor keep = torch::tensor(fresh).reshape({1, n, 1});
      state.h = state.h * keep;
      state.message = state.message * keep;
      PolicyStep out =
          m.policy->step(observation_tensors(*env),
                         torch::tensor(alive).reshape({1, n}), state);
      torch::Tensor probs = torch::softmax(out.logits, 2);
      ASSERT_EQ(step.attention.size(), 2u);
      for (size_t a = 0; a < step.attention_ids.size(); ++a) {
        const int recv = step.attention_ids[a];
        EXPECT_NEAR(step.agents[recv].probs[1], probs[0][recv][1].item<float>(),
                    1e-6);
        for (size_t b = 0; b < step.attention_ids.size(); ++b) {
          const int send = step.attention_ids[b];
          for (int round = 0; round < 2; ++round) {
            EXPECT_NEAR(step.attention[round][a][b],
                        out.comm_weights[round][0][recv][send].item<float>(),
                        1e-6);
          }
        }
      }
      env->step(actions.data());
      // The step's reward is that of the agents that acted (a car entering
      // on an occupied cell is charged -10 by the environment, not by the
      // rewards training sees).
      double reward = 0;
      for (int i = 0; i < n; ++i) {
        if (step.agents[i].alive) {
          reward += env->reward()[i];
          EXPECT_FLOAT_EQ(step.agents[i].reward, env->reward()[i]);
        }
      }
      EXPECT_NEAR(step.reward, reward, 1e-5);
      state = out.next;
    }
    std::vector<float> metrics(env->episode_metric_names().size());
    env->episode_metrics(0, metrics.data());
    EXPECT_EQ(r.footer.success, metrics[0] > 0.5);
    for (int i = 0; i < n; ++i) {
      int row, col;
      env->agent_position(0, i, &row, &col);
      EXPECT_EQ(r.footer.final_positions[i], (std::pair<int, int>{row, col}));
    }
  }
  // The sampled actions are evaluate()'s: same rewards and success.
  const EvalResult eval = evaluate(m.policy, m.config, 3, 5, false, 3, 1);
  double reward = 0, success = 0;
  for (const Replay& r : replays) {
    reward += r.footer.total_reward;
    success += *r.footer.success ? 1 : 0;
  }
  EXPECT_NEAR(reward / 3, eval.mean_reward, 1e-4);
  EXPECT_DOUBLE_EQ(success / 3, eval.success_rate);
}

TEST(Replay, RecordingIsDeterministicAndBatchingChangesOnlyRounding) {
  TinyModel m;
  const std::vector<Replay> a = Record(m, 4, 9, 4);
  const std::vector<Replay> again = Record(m, 4, 9, 4);
  const std::vector<Replay> b = Record(m, 4, 9, 3);
  const std::vector<Replay> c = Record(m, 4, 10, 4);
  ASSERT_EQ(a.size(), 4u);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(replay_to_jsonl(a[k]), replay_to_jsonl(again[k])) << k;
    // Another batch size sums the batched matrix products in another order:
    // the same episode, floats equal to about 1e-7.
    ASSERT_EQ(a[k].steps.size(), b[k].steps.size());
    EXPECT_EQ(a[k].footer.total_reward, b[k].footer.total_reward);
    for (size_t t = 0; t < a[k].steps.size(); ++t) {
      const ReplayStep &x = a[k].steps[t], &y = b[k].steps[t];
      ASSERT_EQ(x.attention_ids, y.attention_ids);
      for (size_t i = 0; i < x.agents.size(); ++i) {
        EXPECT_EQ(x.agents[i].action, y.agents[i].action);
        EXPECT_EQ(x.agents[i].row, y.agents[i].row);
        if (x.agents[i].alive) {
          EXPECT_NEAR(x.agents[i].probs[1], y.agents[i].probs[1], 1e-5);
        }
      }
      for (size_t r = 0; r < x.attention.size(); ++r) {
        for (size_t i = 0; i < x.attention[r].size(); ++i) {
          for (size_t j = 0; j < x.attention[r][i].size(); ++j) {
            EXPECT_NEAR(x.attention[r][i][j], y.attention[r][i][j], 1e-5);
          }
        }
      }
    }
  }
  EXPECT_NE(replay_to_jsonl(a[0]), replay_to_jsonl(c[0]));
}

// Saves the tiny policy as a checkpoint the CLI can load.
std::string SaveTinyCheckpoint(TinyModel& m, const ScratchDir& scratch) {
  const std::string path = scratch.Sub("tiny.pt");
  CheckpointMeta meta;
  meta.config_yaml = m.config.to_yaml();
  save_checkpoint(path, m.policy, nullptr, meta);
  return path;
}

TEST(ReplayCli, ReplayRenderAndAnalyzeEndToEnd) {
  ScratchDir scratch;
  TinyModel m;
  const std::string ckpt = SaveTinyCheckpoint(m, scratch);
  const std::string dir = scratch.Sub("replays");
  const std::string args = "replay --checkpoint " + ShellQuote(ckpt) +
                           " --episodes 3 --seed 5 --out " + ShellQuote(dir);
  CommandResult r = RunCli(args, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "episodes 3"));
  ReplayRecordOptions options;
  options.episodes = 3;
  options.seed = 5;
  options.checkpoint = ckpt;
  std::vector<Replay> expected;
  record_replays(m.policy, m.config, options,
                 [&](const Replay& rep) { expected.push_back(rep); });
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ReadFile(dir + "/" + replay_file_name(k)),
              replay_to_jsonl(expected[k]))
        << k;
  }
  // A second recording into the same directory needs --force.
  r = RunCli(args, scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--force"));
  EXPECT_EQ(RunCli(args + " --force", scratch).exit_code, 0);

  const std::string gif = scratch.Sub("ep.gif");
  r = RunCli("render " + ShellQuote(dir + "/episode_0001.jsonl") + " --out " +
                 ShellQuote(gif) + " --frames " + ShellQuote(scratch.Sub("f")),
             scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(gif).substr(0, 6), "GIF89a");
  const int frames = static_cast<int>(expected[1].steps.size()) + 1;
  EXPECT_TRUE(fs::exists(scratch.Sub("f/frame_0000.png")));
  EXPECT_TRUE(fs::exists(
      scratch.Sub("f/frame_00" + std::to_string(frames - 1) + ".png")));
  EXPECT_FALSE(
      fs::exists(scratch.Sub("f/frame_00" + std::to_string(frames) + ".png")));

  const std::string out = scratch.Sub("figures");
  r = RunCli(
      "analyze " + ShellQuote(dir) + " --figure all --out " + ShellQuote(out),
      scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "spearman"));
  for (const char* f :
       {"brake_heatmap.png", "brake_heatmap.json", "attention_heatmap.png",
        "attention_heatmap.json", "active_vs_attended.png",
        "active_vs_attended_shift.png", "active_vs_attended.json"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/active_vs_attended.json"));
  EXPECT_EQ(j["episodes"], 3);
  EXPECT_EQ(j["spearman"].size(), 6u);
  EXPECT_EQ(j["spearman"][0]["pairs"], 3 * 20);
  EXPECT_EQ(j["spearman"][3]["pairs"], 3 * 17);
  const nlohmann::json brake =
      nlohmann::json::parse(ReadFile(out + "/brake_heatmap.json"));
  int64_t agent_steps = 0;
  for (const Replay& rep : expected) {
    for (const ReplayStep& s : rep.steps) agent_steps += s.n_active;
  }
  EXPECT_EQ(brake["agent_steps"], agent_steps);
}

TEST(ReplayCli, BadInputsAreInputErrorsNamingTheCulprit) {
  ScratchDir scratch;
  CommandResult r = RunCli("replay --checkpoint /nonexistent.pt --out " +
                               ShellQuote(scratch.Sub("r")),
                           scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "/nonexistent.pt"));

  const std::string bad = scratch.Sub("episode_0000.jsonl");
  std::string text = replay_to_jsonl(HandBuiltReplay());
  text.insert(text.find('\n') + 1, "not json\n");
  WriteFile(bad, text);
  r = RunCli("render " + ShellQuote(bad) + " --out " +
                 ShellQuote(scratch.Sub("x.gif")),
             scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, bad + ":2:"));

  fs::create_directories(scratch.Sub("ok"));
  write_replay_file(scratch.Sub("ok/episode_0000.jsonl"), HandBuiltReplay());
  r = RunCli("analyze " + ShellQuote(scratch.Sub("ok")) +
                 " --figure fig9 --out " + ShellQuote(scratch.Sub("o")),
             scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "unknown figure 'fig9'"));
  r = RunCli("analyze " + ShellQuote(scratch.Sub("empty")) + " --out " +
                 ShellQuote(scratch.Sub("o")),
             scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "empty"));
}

}  // namespace
}  // namespace tarmac
