#include "tarmac/eval/evaluate.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "tarmac/envs/registry.h"
#include "tarmac/train/rollout.h"
#include "tarmac/util/rng.h"

namespace tarmac {

uint64_t eval_episode_seed(uint64_t seed, uint64_t index) {
  // The salt separates evaluation streams from training streams derive_seed(seed, update).
  return derive_seed(derive_seed(seed, 0xE7A1'0000'0000'0000ULL), index);
}

EvalResult evaluate(Policy& policy, const Config& config, int episodes, uint64_t seed,
                    bool greedy, int num_envs) {
  EvalResult result;
  policy->eval();
  std::vector<std::string> names;
  std::vector<double> sums;
  int success_index = -1;
  for (int start = 0; start < episodes; start += num_envs) {
    const int batch = std::min(num_envs, episodes - start);
    auto env = make_env(config.env_name(), config.env(), batch);
    if (names.empty()) {
      names = env->episode_metric_names();
      sums.assign(names.size(), 0.0);
      auto it = std::find(names.begin(), names.end(), "success");
      if (it != names.end()) success_index = static_cast<int>(it - names.begin());
    }
    std::vector<Rng> rngs;
    for (int e = 0; e < batch; ++e) {
      const uint64_t s = eval_episode_seed(seed, start + e);
      env->reset(e, derive_seed(s, 0));
      rngs.emplace_back(derive_seed(s, 1));
    }
    Rollout r = collect_rollout(policy, *env, rngs, greedy, /*with_grad=*/false);
    std::vector<float> m(names.size());
    for (int e = 0; e < batch; ++e) {
      env->episode_metrics(e, m.data());
      for (size_t j = 0; j < m.size(); ++j) sums[j] += m[j];
      result.mean_reward += r.episode_reward[e];
      result.mean_episode_length += env->steps(e);
    }
    result.episodes += batch;
  }
  policy->train();
  if (result.episodes > 0) {
    result.mean_reward /= result.episodes;
    result.mean_episode_length /= result.episodes;
    for (size_t j = 0; j < names.size(); ++j) result.env_metrics[names[j]] = sums[j] / result.episodes;
    if (success_index >= 0) result.success_rate = result.env_metrics["success"];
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
