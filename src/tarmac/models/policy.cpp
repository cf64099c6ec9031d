#include "tarmac/models/policy.h"

namespace tarmac {

PolicyImpl::PolicyImpl(const PolicyOptions& options) : options_(options) {
  const int hidden = options.comm.hidden;
  encoder_ = register_module(
      "encoder", SparseEncoder(options.dense_dim, options.sparse_dim, hidden));
  comm_ = register_module("comm", make_comm(options.comm));
  gru_ = register_module("gru", torch::nn::GRUCell(torch::nn::GRUCellOptions(
                                    hidden + comm_->message_dim(), hidden)));
  action_head_ = register_module(
      "action_head", torch::nn::Linear(hidden, options.num_actions));
  const int critic_in = 2 * hidden + options.num_actions;
  critic_in_ = register_module(
      "critic_in", torch::nn::Linear(critic_in, options.critic_hidden));
  critic_out_ = register_module("critic_out",
                                torch::nn::Linear(options.critic_hidden, 1));
}

PolicyState PolicyImpl::initial_state(int num_envs, int max_agents) const {
  auto opts = torch::TensorOptions().dtype(torch::kFloat32);
  return {torch::zeros({num_envs, max_agents, options_.comm.hidden}, opts),
          torch::zeros({num_envs, max_agents, comm_->message_dim()}, opts)};
}

PolicyStep PolicyImpl::step(const ObsBatch& obs, const torch::Tensor& alive,
                            const PolicyState& state) {
  const int64_t e = alive.size(0), n = alive.size(1),
                hidden = options_.comm.hidden;
  torch::Tensor x = encoder_->forward(obs);  // [E*N, H]
  torch::Tensor input =
      comm_->message_dim() > 0
          ? torch::cat({x, state.message.reshape({e * n, -1})}, 1)
          : x;
  torch::Tensor mask = alive.reshape({e * n, 1});
  torch::Tensor h =
      gru_->forward(input, state.h.reshape({e * n, hidden})) * mask;
  PolicyStep out;
  out.logits = action_head_->forward(h).reshape({e, n, -1});
  out.next.h = h.reshape({e, n, hidden});
  CommOutput comm = comm_->forward(out.next.h, alive);
  out.next.message = comm.message;
  out.comm_weights = std::move(comm.weights);
  return out;
}

torch::Tensor PolicyImpl::value(const torch::Tensor& h,
                                const torch::Tensor& actions,
                                const torch::Tensor& alive) {
  torch::Tensor onehot =
      torch::one_hot(actions, options_.num_actions).to(h.dtype());
  torch::Tensor own =
      torch::cat({h, onehot}, 3) * alive.unsqueeze(3);  // [T, E, N, H + A]
  torch::Tensor count = (alive.sum(2, true) - alive).clamp_min(1).unsqueeze(3);
  torch::Tensor others = (own.sum(2, true) - own) / count;  // mean over j != i
  torch::Tensor input = torch::cat({h, others}, 3);
  return critic_out_->forward(torch::relu(critic_in_->forward(input)))
      .squeeze(3);
}

double PolicyImpl::actor_flops_per_agent(int n) const {
  const double hidden = options_.comm.hidden;
  const double in = hidden + comm_->message_dim();
  const double gru = 2.0 * 3 * hidden * (in + hidden) + 12.0 * hidden;
  const double head = 2.0 * hidden * options_.num_actions;
  return encoder_->flops_per_row(options_.sparse_slots) + gru + head +
         comm_->flops_per_agent(n);
}

double PolicyImpl::critic_flops_per_agent() const {
  const double in = 2.0 * options_.comm.hidden + options_.num_actions;
  return 2.0 * in * options_.critic_hidden + 2.0 * options_.critic_hidden;
}

}  // namespace tarmac
