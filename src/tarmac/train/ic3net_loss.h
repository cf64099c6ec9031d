// IC3Net's training objective (train.algo=ic3net), after IC3Net's trainer.py
// (Singh et al. 2019), on top of our batched rollout. Correspondences
// (trainer.py -> here):
//
// - batch: >= batch_size steps per process, 16 processes, gradients summed
//   -> train.num_envs whole episodes per update in fixed shards, summed in
//   order.
// - ncoop_returns (individual returns, cut by episode_mask and
//   episode_mini_mask) -> per-agent discounted returns that stop where the
//   agent leaves (Rollout.continues); gamma is train.gamma (IC3Net: 1).
// - returns = mean_ratio * coop_returns[i].mean() + (1 - mean_ratio) *
//   ncoop_returns[i] -> ic3net_mix_returns() with train.mean_ratio, the mean
//   taken over the agents alive at that step (IC3Net: 0; its CommNet: 1).
// - value_head(hidden_state), per agent, backpropagated into the trunk ->
//   Policy::own_value(h), a linear head on the agent's own GRU state, not
//   detached.
// - advantages = returns - values.data -> (return - baseline).detach();
//   normalize_rewards (off by default) -> train.normalize_advantages.
// - log-density summed over the action heads (environment action and comm
//   action) -> Rollout.log_prob, log pi(a) + log pi(gate).
// - action_loss = -sum(adv * log_prob * alive_mask) -> policy term;
//   value_loss = sum((values - returns)^2 * alive_mask) -> value term (no
//   1/2); loss = action_loss + value_coeff * value_loss - entr * entropy
//   (entropy of both heads) -> the same with train.value_coef and
//   train.entropy_coef (IC3Net defaults 0.01 and 0, set in configs/pp).
// - grads /= num_steps (transitions, i.e. environment steps, of the whole
//   batch) -> every sum divided by S, the environment steps of the batch.
// - RMSprop(lrate, alpha 0.97, eps 1e-6), no gradient clipping ->
//   train.lr, train.rmsprop_alpha, train.rmsprop_eps, train.max_grad_norm 0.
//
// One difference: the entropy is summed over the alive agent-steps only
// (IC3Net sums it over every slot; in its environments all slots are alive).
#ifndef TARMAC_TRAIN_IC3NET_LOSS_H_
#define TARMAC_TRAIN_IC3NET_LOSS_H_

#include <torch/torch.h>

#include <vector>

namespace tarmac {

// Mixes per-agent returns `returns` [T][E][N] in place with their mean over
// the agents alive (`alive` [T][E][N], 0/1) at the same step of the same
// environment: R_i <- mean_ratio * mean_j R_j + (1 - mean_ratio) * R_i for
// alive agents (trainer.py's coop/ncoop mix). mean_ratio 0 leaves them as
// they are.
void ic3net_mix_returns(std::vector<float>& returns,
                        const std::vector<float>& alive, int steps,
                        int num_envs, int agents, double mean_ratio);

// The three loss terms of one batch slice and their weighted total.
struct Ic3NetLoss {
  torch::Tensor total, policy, value, entropy;
};

// IC3Net's loss terms (see the table above) for tensors of shape [T, E, N]:
// `log_prob` and `entropy` from the rollout, `baseline` from own_value(),
// `ret` the returns and `advantage` the (possibly normalised) detached
// advantages, `alive` the 0/1 mask; every sum is divided by `steps`, the
// environment steps of the whole batch (so slices add up to the batch loss).
Ic3NetLoss ic3net_loss(const torch::Tensor& log_prob,
                       const torch::Tensor& entropy,
                       const torch::Tensor& baseline, const torch::Tensor& ret,
                       const torch::Tensor& advantage,
                       const torch::Tensor& alive, double steps,
                       double value_coef, double entropy_coef);

}  // namespace tarmac

#endif  // TARMAC_TRAIN_IC3NET_LOSS_H_
