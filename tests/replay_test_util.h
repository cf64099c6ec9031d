// Hand-built replays for the replay, render and interpretation tests: a
// Traffic Junction header with the real map of a preset, and steps from agent
// lists and attention matrices.
#ifndef TARMAC_TESTS_REPLAY_TEST_UTIL_H_
#define TARMAC_TESTS_REPLAY_TEST_UTIL_H_

#include <string>
#include <utility>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/eval/replay.h"
#include "tarmac/eval/replay_env.h"

namespace tarmac::testing_util {

// Header of a Traffic Junction replay of preset `difficulty` (map and scene
// from the environment itself) for a TarMAC model with `rounds` rounds.
inline ReplayHeader TjHeader(const std::string& difficulty, int rounds = 1) {
  Params params = env_params("traffic_junction");
  params.set("difficulty", difficulty);
  auto env = make_env("traffic_junction", params, 1);
  auto adapter = make_replay_env_adapter("traffic_junction");
  ReplayHeader h;
  h.env_name = "traffic_junction";
  for (const ParamDef& def : params.defs()) {
    h.env_params[def.name] = params.raw(def.name);
  }
  adapter->map_size(*env, &h.rows, &h.cols);
  h.max_agents = env->spec().max_agents;
  h.max_steps = env->spec().max_steps;
  h.action_names = adapter->action_names(*env);
  h.scene = adapter->scene(*env);
  h.comm = rounds > 0 ? "tarmac" : "none";
  h.rounds = rounds;
  h.checkpoint = "hand-built";
  h.seed = 3;
  return h;
}

// An alive agent at (row, col) that took `action` with P(brake) = p_brake.
inline ReplayAgent Alive(int row, int col, int action, double p_brake,
                         const std::string& goal = "S") {
  ReplayAgent a;
  a.alive = true;
  a.row = row;
  a.col = col;
  a.action = action;
  a.probs = {1 - p_brake, p_brake};
  a.reward = -0.01;
  a.goal = goal;
  return a;
}

// Step t of a replay with `max_agents` slots: `alive` lists (slot, agent) in
// ascending slot order and `attention` the one round's [receiver][sender]
// weights over those slots (empty for no communication).
inline ReplayStep Step(int t, int max_agents,
                       const std::vector<std::pair<int, ReplayAgent>>& alive,
                       std::vector<std::vector<double>> attention) {
  ReplayStep s;
  s.t = t;
  s.agents.resize(max_agents);
  for (const auto& [slot, agent] : alive) {
    s.agents[slot] = agent;
    s.attention_ids.push_back(slot);
    s.reward += agent.reward;
  }
  s.n_active = static_cast<int>(alive.size());
  s.collisions = 0;
  if (!attention.empty()) s.attention.push_back(std::move(attention));
  return s;
}

// Completes `replay`'s footer from its steps (no agent left at the end).
inline void Finish(Replay* replay, bool success) {
  replay->footer.steps = static_cast<int>(replay->steps.size());
  replay->footer.success = success;
  replay->footer.total_reward = 0;
  for (const ReplayStep& s : replay->steps) {
    replay->footer.total_reward += s.reward;
  }
  replay->footer.metrics = {{"success", success ? 1.0 : 0.0}};
  replay->footer.final_positions.assign(replay->header.max_agents, {-1, -1});
}

}  // namespace tarmac::testing_util

#endif  // TARMAC_TESTS_REPLAY_TEST_UTIL_H_
