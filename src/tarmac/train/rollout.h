// Runs a policy in a batched environment for one episode per environment slot,
// collecting what training and evaluation need. Shared by the trainer, the
// evaluator and the replay recorder.
#ifndef TARMAC_TRAIN_ROLLOUT_H_
#define TARMAC_TRAIN_ROLLOUT_H_

#include <torch/torch.h>

#include <functional>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/models/policy.h"
#include "tarmac/util/rng.h"

namespace tarmac {

// Everything recorded over the steps of one batch of episodes (T = steps
// actually run).
struct Rollout {
  int steps = 0;  // T
  std::vector<torch::Tensor>
      log_prob;  // T x [E, N]: log pi(a_t | h_t) (with graph if training)
  std::vector<torch::Tensor> entropy;  // T x [E, N]
  std::vector<torch::Tensor> hidden;   // T x [E, N, H]
  std::vector<int64_t> actions;        // [T][E][N]
  std::vector<float> alive;            // [T][E][N]: agent acted at t
  std::vector<float>
      reward;  // [T][E][N]: reward of the step, for agents that acted
  std::vector<float> continues;  // [T][E][N]: same agent still acting at t + 1
  std::vector<float>
      episode_reward;  // [E]: sum of `reward` over the episode's steps
  // [T][E][N]: IC3Net gate action (1: communicate) of agents that acted, 0
  // otherwise; empty without a gated policy. log_prob and entropy then
  // include the gate's (IC3Net's multi-head log-density and entropy).
  std::vector<float> gate;
};

// Called after each step with the step index, the policy output, the sampled
// actions ([E][N]) and the environment after the step; used to record replays.
using StepObserver = std::function<void(int t, const PolicyStep& out,
                                        const std::vector<int32_t>& actions,
                                        const BatchedEnv& env)>;

// Copies the environment's current observation buffers into tensors.
ObsBatch observation_tensors(const BatchedEnv& env);

// Runs every environment of `env` (already reset) until all are done or
// max_steps is reached. Actions are sampled from the policy with
// `action_rngs[e]` for environment e (or taken greedily), in agent order, so
// results do not depend on how the batch is split. With a gated policy each
// agent then draws its gate from the same generator right after its action,
// and the messages are sent only by the agents whose gate is open. With
// `with_grad` the autograd graph is kept for a backward pass; `bptt` > 0 cuts
// it every `bptt` steps. With `gates_open` every alive agent's gate is held
// open (the draw is still taken, so the sampling stream is unchanged) and the
// gate adds nothing to log_prob or entropy: the gate warm-up of training.
Rollout collect_rollout(Policy& policy, BatchedEnv& env,
                        std::vector<Rng>& action_rngs, bool greedy,
                        bool with_grad, int bptt = 0,
                        const StepObserver& observer = nullptr,
                        bool gates_open = false);

}  // namespace tarmac

#endif  // TARMAC_TRAIN_ROLLOUT_H_
