// Decentralized evaluation: every agent acts from its own observations and the
// messages it receives (the critic is not used), on episode seeds disjoint from
// the training seeds.
#ifndef TARMAC_EVAL_EVALUATE_H_
#define TARMAC_EVAL_EVALUATE_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "tarmac/util/rng.h"

namespace tarmac {

// Averages over the evaluated episodes.
struct EvalResult {
  int episodes = 0;
  double success_rate = 0;
  double mean_reward = 0;          // sum over agents and steps, per episode
  double mean_episode_length = 0;  // steps
  std::map<std::string, double>
      env_metrics;  // mean of every per-episode metric of the env (plus
                    // "gate_open", the fraction of alive agent-steps with an
                    // open IC3Net gate, for gated policies)
};

// Seed of evaluation episode `index` under evaluation seed `seed` (environment
// and action draws are derived from it); never equal to a training episode's
// seed in practice.
uint64_t eval_episode_seed(uint64_t seed, uint64_t index);

// Moves `env` to the final curriculum stage, resets its slot e to evaluation
// episode first_episode + e under `seed`, and returns the action samplers of
// those episodes, one per slot: how evaluate() and replays start episodes, so
// replay episode k is evaluation episode k.
std::vector<Rng> start_eval_episodes(BatchedEnv& env, uint64_t seed,
                                     int first_episode);

// The policy stored in `checkpoint`, built from the config the checkpoint
// carries (copied to `config`); throws InputError naming the file when it is
// missing, corrupt or mismatched.
Policy load_checkpoint_policy(const std::string& checkpoint, Config* config);

// Runs `episodes` episodes of the config's environment with `policy`,
// `num_envs` at a time, up to `threads` batches at once. Episode k depends only
// on (seed, k), so results do not depend on num_envs or threads.
EvalResult evaluate(Policy& policy, const Config& config, int episodes,
                    uint64_t seed, bool greedy, int num_envs, int threads = 2);

// The result as one JSON object (success_rate, mean_reward,
// mean_episode_length, episodes, ...).
std::string eval_result_json(const EvalResult& r);

}  // namespace tarmac

#endif  // TARMAC_EVAL_EVALUATE_H_
