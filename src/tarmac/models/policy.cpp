#include "tarmac/models/policy.h"

#include <stdexcept>

#include "tarmac/models/gated_comm.h"

namespace tarmac {

MessageAblation parse_message_ablation(const std::string& name) {
  if (name == "none") return MessageAblation::kNone;
  if (name == "zero") return MessageAblation::kZero;
  if (name == "shuffle") return MessageAblation::kShuffle;
  throw std::invalid_argument("unknown message ablation '" + name +
                              "' (expected none, zero or shuffle)");
}

PolicyImpl::PolicyImpl(const PolicyOptions& options) : options_(options) {
  const int hidden = options.comm.hidden;
  if (options.image.enabled()) {
    image_encoder_ = register_module(
        "image_encoder", ImageEncoder(options.image, options.dense_dim,
                                      options.sparse_dim, hidden));
  } else {
    encoder_ = register_module(
        "encoder",
        SparseEncoder(options.dense_dim, options.sparse_dim, hidden));
  }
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
  if (is_gated_comm(options.comm.kind)) {
    gate_head_ = register_module("gate_head", torch::nn::Linear(hidden, 2));
  }
  if (options.own_value) {
    own_value_head_ =
        register_module("own_value_head", torch::nn::Linear(hidden, 1));
  }
}

torch::Tensor PolicyImpl::encode(const ObsBatch& obs) {
  return image_encoder_ ? image_encoder_->forward(obs) : encoder_->forward(obs);
}

PolicyState PolicyImpl::initial_state(int num_envs, int max_agents) const {
  auto opts = torch::TensorOptions().dtype(torch::kFloat32);
  return {torch::zeros({num_envs, max_agents, options_.comm.hidden}, opts),
          torch::zeros({num_envs, max_agents, comm_->message_dim()}, opts)};
}

namespace {

// GRU input [enc(o) || c]; `message` is undefined when there is no
// communication.
torch::Tensor gru_input(const torch::Tensor& x, const torch::Tensor& message) {
  return message.defined() ? torch::cat({x, message}, 1) : x;
}

}  // namespace

PolicyStep PolicyImpl::step(const ObsBatch& obs, const torch::Tensor& alive,
                            const PolicyState& state) {
  const int64_t e = alive.size(0), n = alive.size(1),
                hidden = options_.comm.hidden;
  torch::Tensor message = comm_->message_dim() > 0
                              ? state.message.reshape({e * n, -1})
                              : torch::Tensor();
  torch::Tensor h_prev = state.h.reshape({e * n, hidden});
  torch::Tensor rows = alive.reshape({e * n}).nonzero().squeeze(1);
  torch::Tensor h;
  if (rows.size(0) == e * n) {
    h = gru_->forward(gru_input(encode(obs), message), h_prev);
  } else {
    // Only alive agents are encoded and stepped: in Traffic Junction most slots
    // are empty most of the time, and the GRU is most of the actor's cost.
    // Empty slots get the zero state directly.
    ObsBatch packed{obs.dense.index_select(0, rows),
                    obs.sparse_index.index_select(0, rows),
                    obs.sparse_weight.index_select(0, rows)};
    torch::Tensor x = encode(packed);
    torch::Tensor packed_message =
        message.defined() ? message.index_select(0, rows) : message;
    torch::Tensor h_rows = gru_->forward(gru_input(x, packed_message),
                                         h_prev.index_select(0, rows));
    h = torch::zeros({e * n, hidden}, h_rows.options())
            .index_copy(0, rows, h_rows);
  }
  PolicyStep out;
  out.logits = action_head_->forward(h).reshape({e, n, -1});
  out.next.h = h.reshape({e, n, hidden});
  if (gated()) {
    out.gate_logits = gate_head_->forward(h).reshape({e, n, 2});
    return out;
  }
  CommOutput comm = comm_->forward(out.next.h, alive);
  out.next.message = ablate(comm.message);
  out.comm_weights = std::move(comm.weights);
  return out;
}

void PolicyImpl::communicate(PolicyStep* out, const torch::Tensor& alive,
                             const torch::Tensor& open) {
  if (!gated()) {
    throw std::logic_error("communicate() needs a gated communication module");
  }
  CommOutput comm = static_cast<GatedCommModule&>(*comm_).forward_gated(
      out->next.h, alive, open);
  out->next.message = ablate(comm.message);
  out->comm_weights = std::move(comm.weights);
}

torch::Tensor PolicyImpl::ablate(const torch::Tensor& message) const {
  if (ablation_ == MessageAblation::kNone || !message.defined()) return message;
  if (ablation_ == MessageAblation::kZero || message.size(0) < 2)
    return torch::zeros_like(message);
  return torch::roll(message, -1, 0);  // row e gets row e + 1
}

torch::Tensor PolicyImpl::own_value(const torch::Tensor& h) {
  if (own_value_head_.is_empty()) {
    throw std::logic_error("own_value() needs PolicyOptions::own_value");
  }
  return own_value_head_->forward(h).squeeze(-1);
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
  // The critic runs on alive agent-steps only; other entries are 0 and masked
  // out of every loss.
  const int64_t width = input.size(3);
  torch::Tensor rows = alive.reshape({-1}).nonzero().squeeze(1);
  torch::Tensor v = critic_out_
                        ->forward(torch::relu(critic_in_->forward(
                            input.reshape({-1, width}).index_select(0, rows))))
                        .squeeze(1);
  return torch::zeros({alive.numel()}, v.options())
      .index_copy(0, rows, v)
      .reshape(alive.sizes());
}

double PolicyImpl::actor_flops_per_agent(int n) const {
  const double hidden = options_.comm.hidden;
  const double in = hidden + comm_->message_dim();
  const double gru = 2.0 * 3 * hidden * (in + hidden) + 12.0 * hidden;
  const double head = 2.0 * hidden * (options_.num_actions + (gated() ? 2 : 0));
  const double encoder =
      image_encoder_ ? image_encoder_->flops_per_row(options_.sparse_slots)
                     : encoder_->flops_per_row(options_.sparse_slots);
  return encoder + gru + head + comm_->flops_per_agent(n);
}

double PolicyImpl::critic_flops_per_agent() const {
  const double in = 2.0 * options_.comm.hidden + options_.num_actions;
  return 2.0 * in * options_.critic_hidden + 2.0 * options_.critic_hidden;
}

}  // namespace tarmac
