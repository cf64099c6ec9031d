// Communication modules. Each takes the agents' hidden states h^t [E, N, H] and
// the alive mask [E, N] and returns the aggregated incoming message c^{t+1} [E,
// N, C] that every agent reads at the next step, together with the mixing
// weights it used (one [E, N_recv, N_send] matrix per round) so that
// interpretation tools can read who listens to whom. Inactive agents neither
// send nor receive: their rows and columns of the weights are zero and their
// incoming message is zero.
#ifndef TARMAC_MODELS_COMM_H_
#define TARMAC_MODELS_COMM_H_

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

namespace tarmac {

// Result of one communication step.
struct CommOutput {
  torch::Tensor message;  // [E, N, message_dim()]
  std::vector<torch::Tensor>
      weights;  // per round: [E, N_recv, N_send], rows sum to 1 (alive)
};

// Hyper-parameters of a communication module.
struct CommOptions {
  // none | mean | commnet | tarmac | ic3net | ic3net_tarmac (gated, see
  // gated_comm.h)
  std::string kind = "tarmac";
  int hidden = 128;    // H, size of the agents' hidden states
  int key_dim = 16;    // d_k, signature and query size (TarMAC)
  int value_dim = 32;  // d_v, message value size (mean, TarMAC)
  int rounds = 1;  // R, communication rounds per step (TarMAC, ic3net_tarmac)
  // Gated kinds: a closed gate also stops the agent receiving (IC3Net, whose
  // silent agents "act as dead for comm purposes"); false: it only stops
  // sending.
  bool gate_blocks_receiving = true;
};

// Interface of all communication modules.
class CommModule : public torch::nn::Module {
 public:
  // Aggregated incoming messages for every agent; `alive` is a float mask [E,
  // N] of 0/1.
  virtual CommOutput forward(const torch::Tensor& h,
                             const torch::Tensor& alive) = 0;
  // Size C of the aggregated message (0 for no communication).
  virtual int message_dim() const = 0;
  // Floating-point operations per agent per step for N agents per environment.
  virtual double flops_per_agent(int n) const = 0;
};

// No communication: c is empty.
class NoComm : public CommModule {
 public:
  CommOutput forward(const torch::Tensor& h,
                     const torch::Tensor& alive) override;
  int message_dim() const override { return 0; }
  double flops_per_agent(int) const override { return 0; }
};

// "No attention" baseline: every alive receiver gets the mean of the alive
// agents' message values v_i = W_v h_i (self included), so all receivers in an
// environment get the same message.
class MeanComm : public CommModule {
 public:
  MeanComm(int hidden, int value_dim);
  CommOutput forward(const torch::Tensor& h,
                     const torch::Tensor& alive) override;
  int message_dim() const override { return value_dim_; }
  double flops_per_agent(int n) const override;

 private:
  int hidden_, value_dim_;
  torch::nn::Linear value_{nullptr};
};

// CommNet (Sukhbaatar et al. 2016): c_j = W_c * mean_{i != j, alive} h_i.
class CommNetComm : public CommModule {
 public:
  explicit CommNetComm(int hidden);
  CommOutput forward(const torch::Tensor& h,
                     const torch::Tensor& alive) override;
  int message_dim() const override { return hidden_; }
  double flops_per_agent(int n) const override;

 private:
  int hidden_;
  torch::nn::Linear map_{nullptr};
};

// TarMAC targeted communication (paper equations 1-4). Each agent emits a
// signature k_i, a query q_i and a value v_i from one merged linear head;
// alpha_j = softmax_i(q_j . k_i / sqrt(d_k)) over alive senders, self included
// (eq. 2); c_j = sum_i alpha_ji v_i (eq. 3). With R > 1 rounds, h'_j = tanh(W
// [c_j || h_j]) (eq. 4) and the heads are applied again to h'; the last round's
// c is the message read at the next step.
class TarmacComm : public CommModule {
 public:
  TarmacComm(int hidden, int key_dim, int value_dim, int rounds);
  CommOutput forward(const torch::Tensor& h,
                     const torch::Tensor& alive) override;
  int message_dim() const override { return value_dim_; }
  double flops_per_agent(int n) const override;

 private:
  int hidden_, key_dim_, value_dim_, rounds_;
  torch::nn::Linear kqv_{nullptr};  // h -> [k (d_k) | q (d_k) | v (d_v)]
  torch::nn::Linear next_state_{
      nullptr};  // [c || h] -> h' (eq. 4), only when rounds > 1
};

// Builds the module named by `options.kind` (the gated kinds through
// make_gated_comm); throws InputError for an unknown kind.
std::shared_ptr<CommModule> make_comm(const CommOptions& options);

}  // namespace tarmac

#endif  // TARMAC_MODELS_COMM_H_
