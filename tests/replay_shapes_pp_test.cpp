// Replays and frames of SHAPES and Predator-Prey: recorded episodes against
// the environments (per-episode image, prey cell, sampled gates), the JSON
// round trip, hand-built frames checked pixel by pixel (attention arrows,
// closed gates, frozen predators, the prey), the Figure 2 strip, and
// train -> replay -> render -> analyze end to end.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "image_test_util.h"
#include "tarmac/envs/predator_prey.h"
#include "tarmac/envs/registry.h"
#include "tarmac/envs/shapes.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/eval/interpret_strip.h"
#include "tarmac/eval/replay.h"
#include "tarmac/eval/replay_env.h"
#include "tarmac/eval/replay_recorder.h"
#include "tarmac/viz/agent_glyphs.h"
#include "tarmac/viz/replay_frame.h"
#include "test_util.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;
using testing_util::CommandResult;
using testing_util::CountColor;
using testing_util::CountInMap;
using testing_util::ReadFile;
using testing_util::RunCli;
using testing_util::ScratchDir;
using testing_util::ShellQuote;

Config LoadConfig(const std::string& relative) {
  return Config::load(std::string(testing_util::kSourceDir) + "/" + relative,
                      {"model.hidden=16", "model.key_dim=4",
                       "model.value_dim=8", "train.num_envs=2"});
}

std::vector<Replay> Record(const Config& config, int episodes) {
  torch::manual_seed(3);
  Policy policy = testing_util::MakePolicy(config);
  ReplayRecordOptions options;
  options.episodes = episodes;
  options.seed = 9;
  options.num_envs = 2;
  std::vector<Replay> out;
  record_replays(policy, config, options,
                 [&](const Replay& r) { out.push_back(r); });
  return out;
}

// The header of a replay of `env_name` whose scene is episode 0 of env `env`.
ReplayHeader HeaderOf(const std::string& env_name, const Params& params,
                      const BatchedEnv& env, const std::string& comm) {
  auto adapter = make_replay_env_adapter(env_name);
  ReplayHeader h;
  h.env_name = env_name;
  adapter->map_size(env, &h.rows, &h.cols);
  for (const ParamDef& def : params.defs())
    h.env_params[def.name] = params.raw(def.name);
  h.max_agents = env.spec().max_agents;
  h.max_steps = env.spec().max_steps;
  h.action_names = adapter->action_names(env);
  h.scene = adapter->episode_scene(env, 0);
  h.comm = comm;
  h.rounds = 1;
  h.checkpoint = "hand-built";
  return h;
}

ReplayAgent AgentAt(int row, int col, int num_actions) {
  ReplayAgent a;
  a.alive = true;
  a.row = row;
  a.col = col;
  a.action = num_actions - 1;  // stay
  a.probs.assign(num_actions, 1.0 / num_actions);
  return a;
}

// One step with the given agents (all alive) and one attention round.
Replay OneStep(const ReplayHeader& h, std::vector<ReplayAgent> agents,
               std::vector<std::vector<double>> attention) {
  Replay r;
  r.header = h;
  ReplayStep s;
  s.agents = std::move(agents);
  for (int i = 0; i < static_cast<int>(s.agents.size()); ++i) {
    s.attention_ids.push_back(i);
  }
  s.n_active = static_cast<int>(s.agents.size());
  s.attention.push_back(std::move(attention));
  r.steps.push_back(s);
  r.footer.steps = 1;
  r.footer.success = false;
  for (const ReplayAgent& a : s.agents)
    r.footer.final_positions.emplace_back(a.row, a.col);
  return r;
}

TEST(ShapesReplay, EachEpisodeStoresItsOwnImageAndGoals) {
  const Config config = LoadConfig("configs/shapes/s30_red_tarmac.yaml");
  const std::vector<Replay> replays = Record(config, 3);
  ASSERT_EQ(replays.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const Replay& r = replays[k];
    EXPECT_EQ(
        r.header.action_names,
        (std::vector<std::string>{"up", "down", "left", "right", "stay"}));
    EXPECT_EQ(r.header.rows, 30);
    EXPECT_EQ(r.header.scene["goals"],
              nlohmann::json({"red", "red", "red", "red"}));
    // The stored image is evaluation episode k's, pixel for pixel.
    auto env = make_env("shapes", config.env(), 1);
    start_eval_episodes(*env, 9, k);
    const ShapesImage& image = dynamic_cast<ShapesEnv&>(*env).image(0);
    const auto rows = r.header.scene["image"].get<std::vector<std::string>>();
    ASSERT_EQ(rows.size(), 30u);
    for (int y = 0; y < 30; ++y) {
      for (int x = 0; x < 30; ++x) {
        const int red = std::stoi(rows[y].substr(6 * x, 2), nullptr, 16);
        EXPECT_EQ(red, std::lround(image.pixel(y, x, 0) * 255)) << y << x;
      }
    }
    EXPECT_EQ(r.header.scene["shapes"].size(), image.shapes().size());
    EXPECT_EQ(r.steps.size(), 30u);
    EXPECT_EQ(r.steps[0].agents[2].goal, "red");
    // Round trip: parsing and writing again changes nothing.
    const std::string text = replay_to_jsonl(r);
    EXPECT_EQ(replay_to_jsonl(replay_from_jsonl(text, "mem")), text);
  }
  EXPECT_NE(replays[0].header.scene["image"], replays[1].header.scene["image"]);
  EXPECT_NE(replays[1].header.scene["image"], replays[2].header.scene["image"]);
}

TEST(PredatorPreyReplay, RecordsPreyFrozenAndSampledGates) {
  const Config config = LoadConfig("configs/pp/easy_ic3net_tarmac.yaml");
  const std::vector<Replay> replays = Record(config, 2);
  ASSERT_EQ(replays.size(), 2u);
  int closed = 0;
  for (int k = 0; k < 2; ++k) {
    const Replay& r = replays[k];
    auto env = make_env("predator_prey", config.env(), 1);
    start_eval_episodes(*env, 9, k);
    int prey_row, prey_col;
    dynamic_cast<PredatorPreyEnv&>(*env).prey_position(0, &prey_row, &prey_col);
    EXPECT_EQ(r.header.scene["prey"], nlohmann::json({prey_row, prey_col}));
    EXPECT_EQ(r.header.comm, "ic3net_tarmac");
    for (const ReplayStep& s : r.steps) {
      for (size_t b = 0; b < s.attention_ids.size(); ++b) {
        const ReplayAgent& sender = s.agents[s.attention_ids[b]];
        ASSERT_TRUE(sender.gate_open.has_value());
        ASSERT_TRUE(sender.gate.has_value());
        // A predator is frozen exactly when it decides on the prey's cell.
        EXPECT_EQ(sender.observation["frozen"].get<bool>(),
                  sender.row == prey_row && sender.col == prey_col);
        if (*sender.gate_open) continue;
        ++closed;
        // A closed gate sends nothing: its column is zero for everyone.
        for (const auto& row : s.attention[0]) EXPECT_EQ(row[b], 0.0);
      }
    }
    const std::string text = replay_to_jsonl(r);
    const Replay back = replay_from_jsonl(text, "mem");
    EXPECT_EQ(replay_to_jsonl(back), text);
    EXPECT_EQ(back.steps[0].agents[0].gate_open,
              r.steps[0].agents[0].gate_open);
  }
  // An untrained gate is near 50/50, so some gates were closed.
  EXPECT_GT(closed, 0);
}

TEST(ShapesRender, ImageUpscaledAndArrowForFullAttention) {
  Params params = env_params("shapes");
  params.set("num_agents", "2");
  auto env = make_env("shapes", params, 1);
  const ReplayHeader h = HeaderOf("shapes", params, *env, "tarmac");
  const ShapesImage& image = dynamic_cast<ShapesEnv&>(*env).image(0);
  // Receiver 0 attends fully to sender 1; agent 1 only to itself.
  Replay full =
      OneStep(h, {AgentAt(2, 2, 5), AgentAt(27, 27, 5)}, {{0, 1}, {0, 1}});
  full.steps[0].agents[0].goal = "red";
  viz::FrameOptions options;
  options.cell = 16;
  const viz::ReplayRenderer renderer(full, options);
  EXPECT_EQ(renderer.frame_count(), 2);
  const viz::GridFrame& g = renderer.grid();
  EXPECT_EQ(g.width(), 30 * 16);
  EXPECT_EQ(g.height(), 30 * 16);
  const viz::Image frame = renderer.frame(0);
  EXPECT_EQ(frame.width(), renderer.width());
  EXPECT_EQ(frame.height(), renderer.height());
  // A shape pixel away from agents and arrows shows the image's colour.
  const Shape& sh = image.shapes().at(0);
  const int py = static_cast<int>(sh.center_y),
            px = static_cast<int>(sh.center_x);
  ASSERT_GE(image.label(py, px), 0);
  const viz::Image clean =
      viz::ReplayRenderer(
          OneStep(h, {AgentAt(0, 0, 5), AgentAt(0, 1, 5)}, {{1, 0}, {0, 1}}),
          options)
          .frame(0);
  const viz::Color c = clean.pixel(g.x0 + px * 16 + 3, g.y0 + py * 16 + 3);
  EXPECT_EQ(c.r, std::lround(image.pixel(py, px, 0) * 255));
  EXPECT_EQ(c.g, std::lround(image.pixel(py, px, 1) * 255));
  EXPECT_EQ(c.b, std::lround(image.pixel(py, px, 2) * 255));
  EXPECT_EQ(CountInMap(clean, g, viz::kAttentionColor), 0);
  // The full-weight arrow is drawn in the pure attention colour.
  EXPECT_GT(CountInMap(frame, g, viz::kAttentionColor), 100);
}

TEST(PredatorPreyRender, ClosedGateDrawsNoArrowAndMarksShow) {
  Params params = env_params("predator_prey");
  auto env = make_env("predator_prey", params, 1);
  const ReplayHeader h =
      HeaderOf("predator_prey", params, *env, "ic3net_tarmac");
  ASSERT_EQ(h.max_agents, 3);
  const int prey_row = h.scene["prey"][0], prey_col = h.scene["prey"][1];
  // Three predators in a free row, away from the prey.
  const int row = prey_row == 0 ? 4 : 0;
  std::vector<ReplayAgent> agents = {AgentAt(row, 0, 5), AgentAt(row, 2, 5),
                                     AgentAt(row, 4, 5)};
  for (ReplayAgent& a : agents) {
    a.gate = 0.5;
    a.gate_open = true;
    a.observation = {{"frozen", false}};
  }
  agents[1].gate_open = false;
  // Receiver 0 attends fully to the closed sender 1.
  const std::vector<std::vector<double>> attention = {
      {0, 1, 0}, {0, 1, 0}, {0, 0, 1}};
  viz::FrameOptions options;
  // The renderer keeps a reference to its replay.
  const Replay closed_replay = OneStep(h, agents, attention);
  const viz::ReplayRenderer closed_r(closed_replay, options);
  const viz::GridFrame& g = closed_r.grid();
  EXPECT_EQ(g.width(), 5 * 64);
  const viz::Image closed = closed_r.frame(0);
  EXPECT_EQ(CountInMap(closed, g, viz::kAttentionColor), 0);
  // The prey diamond fills its cell's centre.
  const viz::Point p = g.center(prey_row, prey_col);
  EXPECT_EQ(closed.pixel(static_cast<int>(p.x), static_cast<int>(p.y)),
            (viz::Color{230, 120, 20, 255}));
  // Open gate dots: two green dots, no frozen frame yet.
  const viz::Color kOpen{30, 170, 60, 255}, kFrozen{40, 120, 230, 255};
  EXPECT_GT(CountInMap(closed, g, kOpen), 0);
  EXPECT_EQ(CountInMap(closed, g, kFrozen), 0);

  agents[1].gate_open = true;
  agents[2].observation = {{"frozen", true}};
  const Replay open_replay = OneStep(h, agents, attention);
  const viz::ReplayRenderer open_r(open_replay, options);
  const viz::Image open = open_r.frame(0);
  EXPECT_GT(CountInMap(open, g, viz::kAttentionColor), 50);
  EXPECT_GT(CountInMap(open, g, kFrozen), 50);
  EXPECT_GT(CountInMap(open, g, kOpen), CountInMap(closed, g, kOpen));
}

TEST(ShapesStrip, StepsEpisodeChoiceAndNumbers) {
  EXPECT_EQ(strip_steps(30, 5), (std::vector<int>{0, 7, 15, 22, 29}));
  EXPECT_EQ(strip_steps(3, 5), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(strip_steps(30, 1), (std::vector<int>{0}));
  Params params = env_params("shapes");
  auto env = make_env("shapes", params, 1);
  const ReplayHeader h = HeaderOf("shapes", params, *env, "tarmac");
  std::vector<ReplayAgent> agents;
  for (int i = 0; i < 4; ++i) agents.push_back(AgentAt(3 + 6 * i, 5, 5));
  Replay fail = OneStep(
      h, agents, {{0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}});
  Replay win = fail;
  win.footer.success = true;
  win.header.episode = 1;
  EXPECT_EQ(pick_strip_episode({fail, win}, 4), 1);
  EXPECT_EQ(pick_strip_episode({fail, fail}, 4), 0);
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { pick_strip_episode({fail}, 3); }, "no replay has 3 agents"));
  StripOptions options;
  const nlohmann::json j = shapes_strip_json(win, options);
  EXPECT_EQ(j["panels"].size(), 1u);
  EXPECT_EQ(j["panels"][0]["attention"][0][1], 1.0);
  EXPECT_EQ(j["panels"][0]["agents"][3]["pos"], nlohmann::json({21, 5}));
  const viz::Image strip = render_shapes_strip(win, options);
  EXPECT_GE(strip.width(), 2 * 16 + 300);
  EXPECT_GT(CountColor(strip, viz::kAttentionColor), 50);
}

TEST(ReplayCli, ShapesAndPredatorPreyTrainReplayRenderAnalyze) {
  ScratchDir scratch;
  const std::string overrides =
      " env.max_steps=6 model.hidden=16 model.key_dim=4 model.value_dim=8 "
      "train.num_envs=2 "
      "train.shards=1 train.updates=2 train.log_interval=1 "
      "train.checkpoint_interval=2 --quiet --threads 1";
  for (const std::string& env : {"shapes", "pp"}) {
    const std::string config = env == "shapes"
                                   ? "configs/shapes/s30_red_tarmac.yaml"
                                   : "configs/pp/easy_ic3net_tarmac.yaml";
    const std::string run = scratch.Sub(env + "_run");
    CommandResult r = RunCli(
        "train --config " + config + " --out " + ShellQuote(run) + overrides,
        scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string dir = scratch.Sub(env + "_replays");
    r = RunCli("replay --checkpoint " + ShellQuote(run + "/checkpoint.pt") +
                   " --episodes 2 --out " + ShellQuote(dir),
               scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string frames = scratch.Sub(env + "_frames");
    r = RunCli("render " + ShellQuote(dir + "/episode_0001.jsonl") + " --out " +
                   ShellQuote(scratch.Sub(env + ".gif")) + " --frames " +
                   ShellQuote(frames),
               scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(ReadFile(scratch.Sub(env + ".gif")).substr(0, 6), "GIF89a");
    EXPECT_TRUE(fs::exists(frames + "/frame_0006.png"));
    EXPECT_FALSE(fs::exists(frames + "/frame_0007.png"));
    if (env != "shapes") {
      const std::string out = scratch.Sub("pp_fig");
      r = RunCli("analyze " + ShellQuote(dir) +
                     " --figure pp_attention --out " + ShellQuote(out),
                 scratch);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const nlohmann::json j =
          nlohmann::json::parse(ReadFile(out + "/pp_attention.json"));
      EXPECT_EQ(j["episodes"], 2);
      EXPECT_EQ(j["round"], 0);
      EXPECT_TRUE(j["receivers"]["far"]["senders"].contains("on_prey"));
      EXPECT_TRUE(fs::exists(out + "/pp_attention.png"));
      r = RunCli("analyze " + ShellQuote(dir) + " --figure pp_atention --out " +
                     ShellQuote(out),
                 scratch);
      EXPECT_NE(r.exit_code, 0);
      EXPECT_NE(r.err.find("unknown figure 'pp_atention'"), std::string::npos)
          << r.err;
      EXPECT_NE(r.err.find("pp_attention)"), std::string::npos) << r.err;
      continue;
    }
    const std::string out = scratch.Sub("fig");
    r = RunCli("analyze " + ShellQuote(dir) + " --figure shapes_strip --out " +
                   ShellQuote(out),
               scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j =
        nlohmann::json::parse(ReadFile(out + "/shapes_strip.json"));
    EXPECT_EQ(j["panels"].size(), 5u);
    // Six steps in five panels: round(k * 5 / 4).
    EXPECT_EQ(j["panels"][3]["t"], 4);
    EXPECT_EQ(j["panels"][4]["t"], 5);
    EXPECT_TRUE(fs::exists(out + "/shapes_strip.png"));
  }
}

}  // namespace
}  // namespace tarmac
