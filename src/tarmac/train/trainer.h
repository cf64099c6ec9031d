// Batched synchronous multi-agent actor-critic (paper section 4): every update runs one episode in
// each of B parallel environments, computes per-agent discounted returns, and takes one RMSProp
// step on policy-gradient, entropy and centralized-critic losses, all masked to the agents that
// acted. All randomness of update u derives from (seed, u), so a resumed run repeats an
// uninterrupted one exactly.
#ifndef TARMAC_TRAIN_TRAINER_H_
#define TARMAC_TRAIN_TRAINER_H_

#include <atomic>
#include <memory>
#include <string>

#include <torch/torch.h>

#include "tarmac/envs/env.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "tarmac/train/metrics_log.h"

namespace tarmac {

// Statistics of one update.
struct UpdateStats {
  double episodes = 0, success = 0, reward = 0, length = 0;
  double entropy = 0, policy_loss = 0, value_loss = 0, grad_norm = 0;
  double agent_steps = 0, env_steps = 0;
  std::vector<double> env_metrics;  // sums over episodes, in episode_metric_names() order
};

class Trainer {
 public:
  // Prepares a run in `out_dir` (created if needed). With `resume`, continues from
  // out_dir/checkpoint.pt and the config stored in it; otherwise `config` is used and any previous
  // run in out_dir is replaced. `progress` prints a line per log interval to stderr.
  Trainer(const Config& config, const std::string& out_dir, bool resume, bool progress = true);

  // Trains until train.updates updates are done (or `stop` becomes true, after which the current
  // update finishes and a checkpoint is written), then runs the final evaluation if configured.
  // Returns true when training completed.
  bool run(const std::atomic<bool>* stop = nullptr);

  // One update on the episodes of update number `update` (exposed for tests and benchmarks).
  UpdateStats train_update(int64_t update);

  Policy& policy() { return policy_; }
  const Config& config() const { return config_; }

 private:
  void save(int64_t update);

  Config config_;
  std::string out_dir_;
  bool progress_;
  std::unique_ptr<BatchedEnv> env_;
  Policy policy_{nullptr};
  std::unique_ptr<torch::optim::RMSprop> optimizer_;
  int64_t start_update_ = 0;
  int64_t env_steps_ = 0;
  bool resume_ = false;
};

}  // namespace tarmac

#endif  // TARMAC_TRAIN_TRAINER_H_
