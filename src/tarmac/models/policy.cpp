#include "tarmac/models/policy.h"

#include <stdexcept>
#include <tuple>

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
  CommOptions first_round = options.comm;
  if (options.same_step_rounds) first_round.rounds = 1;
  comm_ = register_module("comm", make_comm(first_round));
  const int recurrent_in = hidden + comm_->message_dim();
  if (options.lstm) {
    lstm_ = register_module(
        "lstm",
        torch::nn::LSTMCell(torch::nn::LSTMCellOptions(recurrent_in, hidden)));
  } else {
    gru_ = register_module("gru", torch::nn::GRUCell(torch::nn::GRUCellOptions(
                                      recurrent_in, hidden)));
  }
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
  if (options.same_step_rounds && comm_->message_dim() > 0) {
    for (int r = 2; r <= options.comm.rounds; ++r) {
      round_comms_.push_back(register_module(
          "round" + std::to_string(r) + "_comm", make_comm(first_round)));
    }
  }
}

torch::Tensor PolicyImpl::encode(const ObsBatch& obs) {
  return image_encoder_ ? image_encoder_->forward(obs) : encoder_->forward(obs);
}

void PolicyState::detach() {
  h = h.detach();
  message = message.detach();
  if (cell.defined()) cell = cell.detach();
}

void PolicyState::keep_only(const torch::Tensor& keep) {
  const torch::Tensor k3 = keep.unsqueeze(2);
  h = h * k3;
  message = message * k3;
  open = open * keep;
  if (cell.defined()) cell = cell * k3;
}

PolicyState PolicyImpl::initial_state(int num_envs, int max_agents) const {
  auto opts = torch::TensorOptions().dtype(torch::kFloat32);
  PolicyState state{
      torch::zeros({num_envs, max_agents, options_.comm.hidden}, opts),
      torch::zeros({num_envs, max_agents, comm_->message_dim()}, opts),
      torch::zeros({num_envs, max_agents}, opts)};
  if (lstm_) {
    state.cell =
        torch::zeros({num_envs, max_agents, options_.comm.hidden}, opts);
  }
  return state;
}

std::pair<torch::Tensor, torch::Tensor> PolicyImpl::recur(
    const torch::Tensor& input, const torch::Tensor& h,
    const torch::Tensor& cell) {
  if (!lstm_) return {gru_->forward(input, h), torch::Tensor()};
  auto next = lstm_->forward(input, std::make_tuple(h, cell));
  return {std::get<0>(next), std::get<1>(next)};
}

namespace {

// Input of the recurrent cell [enc(o) || c]; `message` is undefined when there
// is no communication.
torch::Tensor cell_input(const torch::Tensor& x, const torch::Tensor& message) {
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
  torch::Tensor cell_prev = state.cell.defined()
                                ? state.cell.reshape({e * n, hidden})
                                : torch::Tensor();
  torch::Tensor rows = alive.reshape({e * n}).nonzero().squeeze(1);
  // Only alive agents are encoded and stepped: in Traffic Junction most slots
  // are empty most of the time, and the GRU is most of the actor's cost.
  // Empty slots get the zero state directly.
  const bool packed = rows.size(0) != e * n;
  torch::Tensor x, h, cell;
  if (!packed) {
    x = encode(obs);
    std::tie(h, cell) = recur(cell_input(x, message), h_prev, cell_prev);
  } else {
    ObsBatch packed_obs{obs.dense.index_select(0, rows),
                        obs.sparse_index.index_select(0, rows),
                        obs.sparse_weight.index_select(0, rows)};
    x = encode(packed_obs);
    torch::Tensor packed_message =
        message.defined() ? message.index_select(0, rows) : message;
    std::tie(h, cell) = recur(
        cell_input(x, packed_message), h_prev.index_select(0, rows),
        cell_prev.defined() ? cell_prev.index_select(0, rows) : cell_prev);
  }
  const auto unpack = [&](const torch::Tensor& h_rows) {
    return packed ? torch::zeros({e * n, hidden}, h_rows.options())
                        .index_copy(0, rows, h_rows)
                  : h_rows;
  };
  PolicyStep out;
  const torch::Tensor open =
      state.open.defined() ? state.open : torch::zeros_like(alive);
  for (size_t r = 0; r < round_comms_.size(); ++r) {
    CommOutput comm = same_step_round(
        static_cast<int>(r), unpack(h).reshape({e, n, hidden}), alive, open);
    torch::Tensor c = comm.message.reshape({e * n, -1});
    if (packed) c = c.index_select(0, rows);
    std::tie(h, cell) = recur(torch::cat({x, c}, 1), h, cell);
    out.comm_weights.push_back(comm.weights.at(0));
  }
  h = unpack(h);
  if (cell.defined()) out.next.cell = unpack(cell).reshape({e, n, hidden});
  out.logits = action_head_->forward(h).reshape({e, n, -1});
  out.next.h = h.reshape({e, n, hidden});
  if (gated()) {
    out.gate_logits = gate_head_->forward(h).reshape({e, n, 2});
    return out;
  }
  CommOutput comm = comm_->forward(out.next.h, alive);
  out.next.message = ablate(comm.message);
  out.next.open = alive;
  for (auto& w : comm.weights) out.comm_weights.push_back(std::move(w));
  return out;
}

CommOutput PolicyImpl::same_step_round(int index, const torch::Tensor& h,
                                       const torch::Tensor& alive,
                                       const torch::Tensor& open) {
  CommModule& module = *round_comms_.at(index);
  CommOutput comm =
      gated()
          ? static_cast<GatedCommModule&>(module).forward_gated(h, alive, open)
          : module.forward(h, alive);
  comm.message = ablate(comm.message);
  return comm;
}

void PolicyImpl::communicate(PolicyStep* out, const torch::Tensor& alive,
                             const torch::Tensor& open) {
  if (!gated()) {
    throw std::logic_error("communicate() needs a gated communication module");
  }
  CommOutput comm = static_cast<GatedCommModule&>(*comm_).forward_gated(
      out->next.h, alive, open);
  out->next.message = ablate(comm.message);
  out->next.open = open;
  for (auto& w : comm.weights) out->comm_weights.push_back(std::move(w));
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
  // Per gate a matrix product of input and state; the LSTM has 4 gates, the
  // GRU 3.
  const double cell = lstm_ ? 2.0 * 4 * hidden * (in + hidden) + 16.0 * hidden
                            : 2.0 * 3 * hidden * (in + hidden) + 12.0 * hidden;
  const double head = 2.0 * hidden * (options_.num_actions + (gated() ? 2 : 0));
  const double encoder =
      image_encoder_ ? image_encoder_->flops_per_row(options_.sparse_slots)
                     : encoder_->flops_per_row(options_.sparse_slots);
  double rounds = comm_->flops_per_agent(n);
  for (const auto& m : round_comms_) rounds += cell + m->flops_per_agent(n);
  return encoder + cell + head + rounds;
}

double PolicyImpl::critic_flops_per_agent() const {
  const double in = 2.0 * options_.comm.hidden + options_.num_actions;
  return 2.0 * in * options_.critic_hidden + 2.0 * options_.critic_hidden;
}

}  // namespace tarmac
