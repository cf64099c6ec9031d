// The agent policy of paper section 4: observation encoder, 1-layer GRU (hidden
// 128; or IC3Net's LSTM), action head, and a communication module; parameters
// are shared by all agents. Plus the centralized critic, used only in training.
#ifndef TARMAC_MODELS_POLICY_H_
#define TARMAC_MODELS_POLICY_H_

#include <torch/torch.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/models/comm.h"
#include "tarmac/models/encoder.h"
#include "tarmac/models/image_encoder.h"

namespace tarmac {

// Architecture of a policy.
struct PolicyOptions {
  int dense_dim = 0;
  int sparse_dim = 0;
  int sparse_slots = 0;
  int num_actions = 2;
  int critic_hidden = 128;
  // Enabled: the observation starts with an image encoded by convolutions
  // (models/image_encoder.h); otherwise the linear SparseEncoder.
  ImageEncoderOptions image;
  CommOptions comm;
  // IC3Net's baseline: a value head on each agent's own hidden state
  // (own_value()), used by train.algo=ic3net.
  bool own_value = false;
  // With comm.rounds = R > 1: false (the paper's eq. 4) computes all R rounds
  // at the end of step t from h^t, read at t + 1. True (IC3Net's comm passes):
  // round 1 is the message of step t - 1; each later round r is computed from
  // the GRU state after round r - 1 by its own single-round module and the GRU
  // steps again on the same observation, so rounds 2..R hear this step's
  // observations. Gated kinds gate those rounds with the gates of t - 1.
  bool same_step_rounds = false;
  // The recurrent cell: false, the paper's GRU (section 4); true, IC3Net's
  // LSTM (IC3Net/IC3Net comm.py, which the paper keeps for IC3Net + TarMAC),
  // whose memory cell is carried in PolicyState::cell.
  bool lstm = false;
};

// Ablation of the messages an agent reads, to measure what communication
// contributes to a trained policy (`tarmac eval --ablate-messages`).
enum class MessageAblation {
  kNone,     // messages as computed (training always uses this)
  kZero,     // every aggregated message c^{t+1} is replaced by zeros
  kShuffle,  // environment e reads the messages of environment e + 1 (mod E)
             // of the batch, slot by slot: messages keep their statistics but
             // carry another episode's information; zeros when E = 1
};

// Parses "none", "zero" or "shuffle"; throws std::invalid_argument naming the
// accepted values otherwise.
MessageAblation parse_message_ablation(const std::string& name);

// Recurrent state carried between steps: hidden states and the message each
// agent will read.
struct PolicyState {
  torch::Tensor h;        // [E, N, H]
  torch::Tensor message;  // [E, N, C]
  // [E, N] 0/1: the gates applied at the previous step (zero at the start;
  // the alive mask for ungated policies), which gate same-step rounds.
  torch::Tensor open;
  // [E, N, H] the LSTM's memory cell; undefined with the GRU.
  torch::Tensor cell;

  // Cuts the gradient through the state (truncated BPTT).
  void detach();
  // Multiplies every agent's state by `keep` [E, N] (0 blanks a slot, for an
  // agent that enters it).
  void keep_only(const torch::Tensor& keep);
};

// What one step of the policy produces.
struct PolicyStep {
  torch::Tensor logits;  // [E, N, A] action logits
  PolicyState next;      // h^t and c^{t+1}
  // Per round [E, N, N]. With same_step_rounds: the R - 1 rounds heard within
  // step t, then the one of the messages read at t + 1.
  std::vector<torch::Tensor> comm_weights;
  // [E, N, 2] logits of the IC3Net gate (0 silent, 1 communicate); undefined
  // without a gated communication module.
  torch::Tensor gate_logits;
};

class PolicyImpl : public torch::nn::Module {
 public:
  explicit PolicyImpl(const PolicyOptions& options);

  // Zero state for `num_envs` x `max_agents` agents.
  PolicyState initial_state(int num_envs, int max_agents) const;

  // One decentralized step: h^t = GRU([enc(o^t) || c^t], h^{t-1}) for alive
  // agents (or the LSTM with its memory cell; zero for inactive ones, so an
  // agent that enters starts from a blank state), action logits from h^t, and
  // the messages sent at t aggregated into c^{t+1}. With same_step_rounds the
  // GRU then steps R - 1 more times on the same observation, each with the
  // messages of the state before it. `alive` is a float 0/1 mask [E, N]. With a
  // gated module (gated()) the step also returns gate_logits but leaves
  // next.message empty (and comm_weights without the last round): the caller
  // samples the gates and then calls communicate().
  PolicyStep step(const ObsBatch& obs, const torch::Tensor& alive,
                  const PolicyState& state);

  // Applies `ablation` to every message the following steps produce
  // (evaluation only; the default kNone leaves the policy unchanged).
  void set_message_ablation(MessageAblation ablation) { ablation_ = ablation; }

  // True when the communication module is IC3Net-gated (models/gated_comm.h).
  bool gated() const { return !gate_head_.is_empty(); }

  // Gated modules: fills out->next.message (and appends to out->comm_weights)
  // with the messages of step t sent only by the agents whose gate is `open`
  // ([E, N] float 0/1, chosen from out->gate_logits), and keeps `open` in
  // out->next.open; `alive` as in step().
  void communicate(PolicyStep* out, const torch::Tensor& alive,
                   const torch::Tensor& open);

  // IC3Net baseline b_i = w . h_i + b on each agent's own hidden state (only
  // with options.own_value); h [..., H], returns [...].
  torch::Tensor own_value(const torch::Tensor& h);

  // Centralized critic: V_i from agent i's hidden state and the mean, over the
  // other alive agents of the same environment, of their hidden states and
  // one-hot actions. Agent i's own action is left out so that V_i is a valid
  // baseline for i's policy gradient. h [T, E, N, H], actions [T, E, N] int64,
  // alive [T, E, N] float; returns [T, E, N].
  torch::Tensor value(const torch::Tensor& h, const torch::Tensor& actions,
                      const torch::Tensor& alive);

  const PolicyOptions& options() const { return options_; }
  // Floating-point operations of one agent-step of the actor, with N agents per
  // environment.
  double actor_flops_per_agent(int n) const;
  // Floating-point operations of the critic per agent-step.
  double critic_flops_per_agent() const;

 private:
  // Either encoder; the other stays null.
  torch::Tensor encode(const ObsBatch& obs);

  // The aggregated messages [E, N, C] after the configured ablation.
  torch::Tensor ablate(const torch::Tensor& message) const;

  // One step of the recurrent cell on rows of `input`: the new hidden state
  // and, for the LSTM, the new memory cell (`cell` and the result's second
  // tensor are undefined with the GRU).
  std::pair<torch::Tensor, torch::Tensor> recur(const torch::Tensor& input,
                                                const torch::Tensor& h,
                                                const torch::Tensor& cell);

  // Same-step round r >= 2 (index r - 2) on hidden states h [E, N, H]: the
  // ablated message and its weights, gated by `open` for gated kinds.
  CommOutput same_step_round(int index, const torch::Tensor& h,
                             const torch::Tensor& alive,
                             const torch::Tensor& open);

  PolicyOptions options_;
  MessageAblation ablation_ = MessageAblation::kNone;
  SparseEncoder encoder_{nullptr};
  ImageEncoder image_encoder_{nullptr};
  // Exactly one of the two cells is registered (as "gru" or "lstm").
  torch::nn::GRUCell gru_{nullptr};
  torch::nn::LSTMCell lstm_{nullptr};
  std::shared_ptr<CommModule> comm_;
  torch::nn::Linear action_head_{nullptr};
  torch::nn::Linear critic_in_{nullptr};
  torch::nn::Linear critic_out_{nullptr};
  // Registered after everything else and only when used, so that models
  // without them initialise exactly as before.
  torch::nn::Linear gate_head_{nullptr};
  torch::nn::Linear own_value_head_{nullptr};
  // Same-step rounds 2..R, one single-round module each.
  std::vector<std::shared_ptr<CommModule>> round_comms_;
};
TORCH_MODULE(Policy);

}  // namespace tarmac

#endif  // TARMAC_MODELS_POLICY_H_
