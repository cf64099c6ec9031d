// What a replay records that only the environment knows: its action names,
// the map to draw (header "scene"), and a small per-agent observation summary
// and goal. One adapter per environment, looked up by registry name, keeps the
// environments themselves free of JSON and of replay concerns.
#ifndef TARMAC_EVAL_REPLAY_ENV_H_
#define TARMAC_EVAL_REPLAY_ENV_H_

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarmac/envs/env.h"

namespace tarmac {

// Replay hooks of one environment type.
class ReplayEnvAdapter {
 public:
  virtual ~ReplayEnvAdapter() = default;

  // Names of the actions, by index (Traffic Junction: "gas", "brake").
  virtual std::vector<std::string> action_names(
      const BatchedEnv& env) const = 0;
  // Size of the map in grid cells, the frame of agent_position().
  virtual void map_size(const BatchedEnv& env, int* rows, int* cols) const = 0;
  // Static map data for drawing (docs/replay_format.md lists it per
  // environment).
  virtual nlohmann::json scene(const BatchedEnv& env) const = 0;
  // Small summary of what alive agent i of env e observes (null for none).
  virtual nlohmann::json observation_summary(const BatchedEnv& env, int e,
                                             int i) const = 0;
  // Short description of alive agent i's goal ("" for none).
  virtual std::string goal(const BatchedEnv& env, int e, int i) const = 0;
};

// The adapter of environment `env_name`; throws InputError when replays are
// not supported for it.
std::unique_ptr<ReplayEnvAdapter> make_replay_env_adapter(
    const std::string& env_name);

// The Traffic Junction adapter: scene rows of cell codes ('.' off-road, 'J'
// junction, 'N'/'E'/'S'/'W' the lane direction) plus the entry cells;
// observation {"route", "route_pos"}; goal the route's turns ("S" straight,
// else e.g. "RL": right, then left).
std::unique_ptr<ReplayEnvAdapter> make_traffic_junction_replay_adapter();

}  // namespace tarmac

#endif  // TARMAC_EVAL_REPLAY_ENV_H_
