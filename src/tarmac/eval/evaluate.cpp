#include "tarmac/eval/evaluate.h"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "tarmac/envs/registry.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/rollout.h"
#include "tarmac/util/parallel.h"
#include "tarmac/util/rng.h"

namespace tarmac {

uint64_t eval_episode_seed(uint64_t seed, uint64_t index) {
  // The salt separates evaluation streams from training streams
  // derive_seed(seed, update).
  return derive_seed(derive_seed(seed, 0xE7A1'0000'0000'0000ULL), index);
}

std::vector<Rng> start_eval_episodes(BatchedEnv& env, uint64_t seed,
                                     int first_episode) {
  // Evaluate at the final curriculum stage, not at its easy start.
  env.set_epoch(std::numeric_limits<int>::max());
  std::vector<Rng> rngs;
  for (int e = 0; e < env.spec().num_envs; ++e) {
    const uint64_t s = eval_episode_seed(seed, first_episode + e);
    env.reset(e, derive_seed(s, 0));
    rngs.emplace_back(derive_seed(s, 1));
  }
  return rngs;
}

Policy load_checkpoint_policy(const std::string& checkpoint, Config* config) {
  const CheckpointMeta meta = read_checkpoint_meta(checkpoint);
  *config = Config::from_yaml(meta.config_yaml, checkpoint);
  auto probe = make_env(config->env_name(), config->env(), 1);
  Policy policy(config->policy_options(probe->spec()));
  load_checkpoint(checkpoint, policy, nullptr);
  return policy;
}

EvalResult evaluate(Policy& policy, const Config& config, int episodes,
                    uint64_t seed, bool greedy, int num_envs, int threads) {
  struct Batch {
    std::vector<double> metric_sums;
    double reward = 0, length = 0;
    double gate_open = 0, agent_steps = 0;  // IC3Net gate, alive agent-steps
  };
  const int batches = (episodes + num_envs - 1) / num_envs;
  std::vector<Batch> out(batches);
  std::vector<std::string> names;
  {
    auto probe = make_env(config.env_name(), config.env(), 1);
    names = probe->episode_metric_names();
  }
  parallel_for(batches, threads, [&](int b) {
    at::set_num_threads(1);
    torch::NoGradGuard no_grad;
    const int start = b * num_envs;
    const int batch = std::min(num_envs, episodes - start);
    auto env = make_env(config.env_name(), config.env(), batch);
    std::vector<Rng> rngs = start_eval_episodes(*env, seed, start);
    Rollout r =
        collect_rollout(policy, *env, rngs, greedy, /*with_grad=*/false);
    Batch& res = out[b];
    res.metric_sums.assign(names.size(), 0.0);
    std::vector<float> m(names.size());
    for (int e = 0; e < batch; ++e) {
      env->episode_metrics(e, m.data());
      for (size_t j = 0; j < m.size(); ++j) res.metric_sums[j] += m[j];
      res.reward += r.episode_reward[e];
      res.length += env->steps(e);
    }
    for (size_t k = 0; k < r.gate.size(); ++k) {
      res.gate_open += r.gate[k];
      res.agent_steps += r.alive[k];
    }
  });
  EvalResult result;
  result.episodes = std::max(0, episodes);
  std::vector<double> sums(names.size(), 0.0);
  double gate_open = 0, agent_steps = 0;
  for (const Batch& b :
       out) {  // batch order, so the sums do not depend on the thread count
    for (size_t j = 0; j < sums.size(); ++j) sums[j] += b.metric_sums[j];
    result.mean_reward += b.reward;
    result.mean_episode_length += b.length;
    gate_open += b.gate_open;
    agent_steps += b.agent_steps;
  }
  if (result.episodes > 0) {
    result.mean_reward /= result.episodes;
    result.mean_episode_length /= result.episodes;
    for (size_t j = 0; j < names.size(); ++j)
      result.env_metrics[names[j]] = sums[j] / result.episodes;
    auto it = result.env_metrics.find("success");
    if (it != result.env_metrics.end()) result.success_rate = it->second;
    // Gated policies: the fraction of alive agent-steps that spoke.
    if (policy->gated() && agent_steps > 0)
      result.env_metrics["gate_open"] = gate_open / agent_steps;
  }
  return result;
}

std::string eval_result_json(const EvalResult& r) {
  nlohmann::ordered_json j;
  j["episodes"] = r.episodes;
  j["success_rate"] = r.success_rate;
  j["mean_reward"] = r.mean_reward;
  j["mean_episode_length"] = r.mean_episode_length;
  for (const auto& kv : r.env_metrics) {
    if (kv.first != "success") j[kv.first] = kv.second;
  }
  return j.dump();
}

}  // namespace tarmac
