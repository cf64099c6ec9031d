#include <string>

#include "tarmac/envs/predator_prey.h"
#include "tarmac/eval/replay_env.h"

namespace tarmac {
namespace {

class PredatorPreyReplayAdapter : public ReplayEnvAdapter {
 public:
  std::vector<std::string> action_names(const BatchedEnv&) const override {
    return {"up", "right", "down", "left", "stay"};
  }

  void map_size(const BatchedEnv& env, int* rows, int* cols) const override {
    *rows = *cols = pp(env).dim();
  }

  nlohmann::json scene(const BatchedEnv& env) const override {
    const PredatorPreyEnv& p = pp(env);
    return {{"dim", p.dim()},
            {"vision", p.vision()},
            {"predators", p.num_predators()},
            {"prey_comm", p.prey_comm()}};
  }

  // The prey never moves, so its cell at reset is its cell all episode.
  nlohmann::json episode_scene(const BatchedEnv& env, int e) const override {
    nlohmann::json j = scene(env);
    int row = -1, col = -1;
    pp(env).prey_position(e, &row, &col);
    j["prey"] = {row, col};
    return j;
  }

  nlohmann::json observation_summary(const BatchedEnv& env, int e,
                                     int i) const override {
    const PredatorPreyEnv& p = pp(env);
    if (i >= p.num_predators()) return {{"prey", true}};
    return {{"frozen", p.frozen(e, i)}};
  }

  std::string goal(const BatchedEnv& env, int, int i) const override {
    return i >= pp(env).num_predators() ? "prey" : "";
  }

 private:
  static const PredatorPreyEnv& pp(const BatchedEnv& env) {
    return dynamic_cast<const PredatorPreyEnv&>(env);
  }
};

}  // namespace

std::unique_ptr<ReplayEnvAdapter> make_predator_prey_replay_adapter() {
  return std::make_unique<PredatorPreyReplayAdapter>();
}

}  // namespace tarmac
