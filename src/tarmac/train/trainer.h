// Batched synchronous multi-agent actor-critic (paper section 4): every update
// runs one episode in each of B parallel environments, computes per-agent
// discounted returns, and takes one RMSProp step on policy-gradient, entropy
// and centralized-critic losses, all masked to the agents that acted. All
// randomness of update u derives from (seed, u), so a resumed run repeats an
// uninterrupted one exactly. The batch is cut into `train.shards` fixed slices
// whose gradients are computed separately and summed in slice order;
// `train.threads` only decides how many slices run at once, so results do not
// depend on it. Distributed, each rank computes a contiguous block of the
// slices; every rank gathers every slice's sums and gradients (one flat bucket
// per update) and adds them in slice order, so that a run gives the same
// numbers whatever the number of ranks. Rank 0 alone writes the run directory.
// With train.algo=ic3net the loss is IC3Net's REINFORCE with a per-agent
// baseline instead (train/ic3net_loss.h documents the correspondence with
// IC3Net's trainer.py); everything else (rollout, shards, exchange) is shared.
#ifndef TARMAC_TRAIN_TRAINER_H_
#define TARMAC_TRAIN_TRAINER_H_

#include <torch/torch.h>

#include <atomic>
#include <memory>
#include <string>

#include "tarmac/envs/env.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "tarmac/train/distributed.h"
#include "tarmac/train/metrics_log.h"

namespace tarmac {

// Statistics of one update.
struct UpdateStats {
  double episodes = 0, success = 0, reward = 0, length = 0;
  double entropy = 0, policy_loss = 0, value_loss = 0;
  double grad_norm = 0;  // L2 norm of the whole gradient, before clipping
  double agent_steps = 0, env_steps = 0;
  double gate_open = 0;  // open IC3Net gates summed over alive agent-steps
  std::vector<double>
      env_metrics;    // sums over episodes, in episode_metric_names() order
  bool stop = false;  // some rank asked to stop after this update
};

// How one process takes part in a run.
struct RunOptions {
  // Continue from out_dir/checkpoint.pt and the config stored in it (only rank
  // 0 reads it; the other ranks receive everything from rank 0).
  bool resume = false;
  // With `resume`: the run's train.updates becomes this (0: unchanged), to
  // extend a finished run or change where an unfinished one stops. Refused
  // when a linear schedule (train.lr_final, or train.entropy_coef_final without
  // train.entropy_coef_updates) depends on train.updates; otherwise the run
  // continues exactly like one configured with this many updates from the
  // start. A finished run's final_eval.json and checkpoint.pt are kept as
  // final_eval.update<K>.json and checkpoint.update<K>.pt.
  int64_t resume_updates = 0;
  bool progress = true;  // a line per log interval on stderr (rank 0 only)
  int threads = 0;       // shard workers of this process; 0: train.threads
  std::shared_ptr<Communicator> comm;  // the ranks; null: this process alone
};

class Trainer {
 public:
  // Prepares a run in `out_dir` (created if needed). With `resume`, continues
  // from out_dir/checkpoint.pt and the config stored in it; otherwise `config`
  // is used and any previous run in out_dir is replaced. `progress` prints a
  // line per log interval to stderr.
  Trainer(const Config& config, const std::string& out_dir, bool resume,
          bool progress = true);

  // Prepares this process's part of a run. Rank 0 behaves as above and sends
  // the config, position and weights to the other ranks, which take them
  // instead of a checkpoint; a rank given a config of its own (not resuming)
  // must have the same as rank 0's but for train.threads. Throws InputError
  // for a bad config or split, PeerLostError when a rank is lost.
  Trainer(const Config& config, const std::string& out_dir,
          const RunOptions& options);

  // Throws InputError unless train.num_envs splits into train.shards equal
  // slices and the slices split evenly over `world_size` ranks, or if
  // train.gae_lambda < 1 is set with train.algo ic3net (which ignores it).
  static void check_split(const Config& config, int world_size);

  // Trains until train.updates updates are done, then runs the final evaluation
  // if configured (rank 0 only; the other ranks return once training is done).
  // When `stop` becomes true on any rank, every rank finishes the current
  // update and training returns false; the last checkpoint (always on a log
  // boundary) is where --resume continues. Returns true when training
  // completed.
  bool run(const std::atomic<bool>* stop = nullptr);

  // One update on the episodes of update number `update` (exposed for tests and
  // benchmarks); every rank must call it with the same `update`.
  // `stop_requested` is this rank's wish to stop after it, returned agreed by
  // all ranks in UpdateStats::stop.
  UpdateStats train_update(int64_t update, bool stop_requested = false);

  // Entropy coefficient at `update`: train.entropy_coef, annealed linearly to
  // train.entropy_coef_final when that is set, over train.entropy_coef_updates
  // updates (then constant) or, when that is 0, over the run.
  double entropy_coef(int64_t update) const;

  // Learning rate at `update`: train.lr, annealed linearly to train.lr_final
  // over the run when that is set.
  double learning_rate(int64_t update) const;

  // Length of one slice's row in each exchange of an update: its float64 sums
  // and episode statistics, and its float32 gradient bucket (flattened
  // gradients, then losses).
  int64_t sums_row_size() const;
  int64_t bucket_row_size() const;

  Policy& policy() { return policy_; }
  const Config& config() const { return config_; }

 private:
  void save(int64_t update);

  // Builds this rank's shards, the policy and the optimizer from config_.
  void build();
  // Rank 0: reads or starts the run and prepares out_dir_. Returns the
  // checkpoint bytes the other ranks start from (empty when alone).
  std::string start_root(int threads);
  // Other ranks: takes config, position and weights from rank 0's `state`;
  // `own` is this rank's config, compared with rank 0's unless resuming.
  void start_peer(const std::string& state, const Config& own, int threads);
  // A fresh run with train.init_from: loads the weights (and optimizer state,
  // if any) of checkpoint `source` into the built policy; throws InputError
  // when `source` is `own_checkpoint`, which the fresh run would delete.
  void start_from_weights(const std::string& source,
                          const std::string& own_checkpoint);
  // Sets train.updates in config_ to resume_updates_ for a run resumed at
  // `at_update` (see RunOptions::resume_updates); throws InputError, before any
  // file is touched, when that is refused.
  void check_updates_change(int64_t at_update);
  // Once the checkpoint has loaded: keeps a finished run's checkpoint and
  // evaluation under its old length `old_updates`, and rewrites config.yaml
  // and checkpoint.pt with the new train.updates.
  void record_updates_change(int64_t old_updates);

  // A fixed slice of the batch: its environments, and what its rollout left for
  // the backward pass.
  struct Shard {
    std::unique_ptr<BatchedEnv> env;
    int env_offset =
        0;  // global index of its first environment (seeds depend on it)
    torch::Tensor log_prob, entropy, value, advantage, ret, alive;
  };
  // Rollout, returns and critic of local shard `index` for update `update`;
  // writes its sums and episode statistics into row `index` of `sums`.
  void shard_forward(int index, int64_t update, torch::Tensor& sums);
  // Loss of local shard `index` with batch-wide normalisers; writes its
  // flattened parameter gradients and losses into row `index` of `grads`.
  // `steps` is the batch's environment steps (train.algo=ic3net's
  // normaliser).
  void shard_backward(int index, double count, double steps, double adv_mean,
                      double adv_std, double entropy_coef,
                      torch::Tensor& grads);

  Config config_;
  std::string out_dir_;
  bool progress_;
  std::shared_ptr<Communicator> comm_;
  std::vector<Shard> shards_;  // this rank's, in global order
  std::vector<torch::Tensor> params_;
  int64_t param_count_ = 0;  // elements of all parameters: the bucket size
  Policy policy_{nullptr};
  std::unique_ptr<torch::optim::RMSprop> optimizer_;
  int64_t start_update_ = 0;
  int64_t env_steps_ = 0;
  bool resume_ = false;
  int64_t resume_updates_ = 0;  // RunOptions::resume_updates
};

}  // namespace tarmac

#endif  // TARMAC_TRAIN_TRAINER_H_
