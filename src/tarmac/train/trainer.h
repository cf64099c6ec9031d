// Batched synchronous multi-agent actor-critic (paper section 4): every update
// runs one episode in each of B parallel environments, computes per-agent
// discounted returns, and takes one RMSProp step on policy-gradient, entropy
// and centralized-critic losses, all masked to the agents that acted. All
// randomness of update u derives from (seed, u), so a resumed run repeats an
// uninterrupted one exactly. The batch is cut into `train.shards` fixed slices
// whose gradients are computed separately and summed in slice order;
// `train.threads` only decides how many slices run at once, so results do not
// depend on it.
#ifndef TARMAC_TRAIN_TRAINER_H_
#define TARMAC_TRAIN_TRAINER_H_

#include <torch/torch.h>

#include <atomic>
#include <memory>
#include <string>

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
  std::vector<double>
      env_metrics;  // sums over episodes, in episode_metric_names() order
};

class Trainer {
 public:
  // Prepares a run in `out_dir` (created if needed). With `resume`, continues
  // from out_dir/checkpoint.pt and the config stored in it; otherwise `config`
  // is used and any previous run in out_dir is replaced. `progress` prints a
  // line per log interval to stderr.
  Trainer(const Config& config, const std::string& out_dir, bool resume,
          bool progress = true);

  // Trains until train.updates updates are done, then runs the final evaluation
  // if configured. When `stop` becomes true the current update finishes and
  // training returns false; the last checkpoint (always on a log boundary) is
  // where --resume continues. Returns true when training completed.
  bool run(const std::atomic<bool>* stop = nullptr);

  // One update on the episodes of update number `update` (exposed for tests and
  // benchmarks).
  UpdateStats train_update(int64_t update);

  // Entropy coefficient at `update`: train.entropy_coef, annealed linearly to
  // train.entropy_coef_final over the run when that is set.
  double entropy_coef(int64_t update) const;

  Policy& policy() { return policy_; }
  const Config& config() const { return config_; }

 private:
  void save(int64_t update);

  // A fixed slice of the batch: its environments, and what its rollout left for
  // the backward pass.
  struct Shard {
    std::unique_ptr<BatchedEnv> env;
    int env_offset =
        0;  // global index of its first environment (seeds depend on it)
    torch::Tensor log_prob, entropy, value, advantage, ret, alive;
    double count = 0, adv_sum = 0, adv_sq_sum = 0;
    std::vector<torch::Tensor> grads;
    UpdateStats stats;
  };
  // Rollout, returns and critic of shard `index` for update `update`.
  void shard_forward(int index, int64_t update);
  // Loss of shard `index` with batch-wide normalisers, and its parameter
  // gradients.
  void shard_backward(int index, double count, double adv_mean, double adv_std,
                      double entropy_coef);

  Config config_;
  std::string out_dir_;
  bool progress_;
  std::vector<Shard> shards_;
  std::vector<torch::Tensor> params_;
  Policy policy_{nullptr};
  std::unique_ptr<torch::optim::RMSprop> optimizer_;
  int64_t start_update_ = 0;
  int64_t env_steps_ = 0;
  bool resume_ = false;
};

}  // namespace tarmac

#endif  // TARMAC_TRAIN_TRAINER_H_
