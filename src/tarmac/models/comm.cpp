#include "tarmac/models/comm.h"

#include <cmath>

#include "tarmac/models/gated_comm.h"
#include "tarmac/models/tarmac_attention.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

// Mixing matrix [E, N, N] with weight 1/count over the allowed senders of each
// alive receiver.
torch::Tensor uniform_weights(const torch::Tensor& alive, bool exclude_self) {
  const int64_t n = alive.size(1);
  torch::Tensor allowed =
      alive.unsqueeze(1) * alive.unsqueeze(2);  // recv x send, both alive
  if (exclude_self)
    allowed = allowed * (1 - torch::eye(n, alive.options())).unsqueeze(0);
  torch::Tensor count = allowed.sum(2, /*keepdim=*/true).clamp_min(1);
  return allowed / count;
}

}  // namespace

CommOutput NoComm::forward(const torch::Tensor& h, const torch::Tensor& alive) {
  return {torch::zeros({h.size(0), h.size(1), 0}, h.options()), {}};
}

MeanComm::MeanComm(int hidden, int value_dim)
    : hidden_(hidden), value_dim_(value_dim) {
  value_ = register_module("value", torch::nn::Linear(hidden, value_dim));
}

CommOutput MeanComm::forward(const torch::Tensor& h,
                             const torch::Tensor& alive) {
  torch::Tensor w = uniform_weights(alive, /*exclude_self=*/false);
  return {torch::bmm(w, value_->forward(h)), {w}};
}

double MeanComm::flops_per_agent(int n) const {
  return 2.0 * hidden_ * value_dim_ + 2.0 * n * value_dim_;
}

CommNetComm::CommNetComm(int hidden) : hidden_(hidden) {
  map_ = register_module("map", torch::nn::Linear(hidden, hidden));
}

CommOutput CommNetComm::forward(const torch::Tensor& h,
                                const torch::Tensor& alive) {
  torch::Tensor w = uniform_weights(alive, /*exclude_self=*/true);
  // Mixing first, then the linear map: W mean(h) == mean(W h) without the bias
  // for empty rows.
  torch::Tensor mixed = torch::bmm(w, h);
  torch::Tensor has_sender = (w.sum(2, true) > 0).to(h.dtype());
  return {map_->forward(mixed) * has_sender, {w}};
}

double CommNetComm::flops_per_agent(int n) const {
  return 2.0 * n * hidden_ + 2.0 * hidden_ * hidden_;
}

TarmacComm::TarmacComm(int hidden, int key_dim, int value_dim, int rounds)
    : hidden_(hidden),
      key_dim_(key_dim),
      value_dim_(value_dim),
      rounds_(rounds) {
  register_tarmac_heads(this, hidden, key_dim, value_dim, rounds, &kqv_,
                        &next_state_);
}

CommOutput tarmac_attention(torch::nn::Linear kqv, torch::nn::Linear next_state,
                            int key_dim, int value_dim, int rounds,
                            const torch::Tensor& h,
                            const torch::Tensor& receivers,
                            const torch::Tensor& senders) {
  CommOutput out;
  const double scale = 1.0 / std::sqrt(static_cast<double>(key_dim));
  // -1e9 rather than -inf keeps rows without any sender finite; the pair mask
  // then zeroes them.
  torch::Tensor sender_mask = senders.unsqueeze(1);                // [E, 1, N]
  torch::Tensor pair_mask = receivers.unsqueeze(2) * sender_mask;  // [E, N, N]
  torch::Tensor blocked = (sender_mask == 0);
  torch::Tensor state = h;
  torch::Tensor c;
  for (int r = 0; r < rounds; ++r) {
    if (r > 0)
      state = torch::tanh(next_state->forward(torch::cat({c, state}, 2)));
    torch::Tensor heads = kqv->forward(state);
    torch::Tensor k = heads.narrow(2, 0, key_dim);
    torch::Tensor q = heads.narrow(2, key_dim, key_dim);
    torch::Tensor v = heads.narrow(2, 2 * key_dim, value_dim);
    torch::Tensor scores =
        torch::bmm(q, k.transpose(1, 2)) * scale;  // [E, recv, send]
    torch::Tensor alpha =
        torch::softmax(scores.masked_fill(blocked, -1e9), 2) * pair_mask;
    c = torch::bmm(alpha, v);
    out.weights.push_back(alpha);
  }
  out.message = c;
  return out;
}

CommOutput TarmacComm::forward(const torch::Tensor& h,
                               const torch::Tensor& alive) {
  return tarmac_attention(kqv_, next_state_, key_dim_, value_dim_, rounds_, h,
                          alive, alive);
}

void register_tarmac_heads(torch::nn::Module* module, int hidden, int key_dim,
                           int value_dim, int rounds, torch::nn::Linear* kqv,
                           torch::nn::Linear* next_state) {
  *kqv = module->register_module(
      "kqv", torch::nn::Linear(hidden, 2 * key_dim + value_dim));
  if (rounds > 1) {
    *next_state = module->register_module(
        "next_state", torch::nn::Linear(value_dim + hidden, hidden));
  }
}

double tarmac_flops_per_agent(int hidden, int key_dim, int value_dim,
                              int rounds, int n) {
  const double heads = 2.0 * hidden * (2 * key_dim + value_dim);
  const double attend = 2.0 * n * key_dim + 2.0 * n * value_dim + 5.0 * n;
  const double next = 2.0 * (value_dim + hidden) * hidden;
  return rounds * (heads + attend) + (rounds - 1) * next;
}

double TarmacComm::flops_per_agent(int n) const {
  return tarmac_flops_per_agent(hidden_, key_dim_, value_dim_, rounds_, n);
}

std::shared_ptr<CommModule> make_comm(const CommOptions& o) {
  if (o.kind == "none") return std::make_shared<NoComm>();
  if (o.kind == "mean")
    return std::make_shared<MeanComm>(o.hidden, o.value_dim);
  if (o.kind == "commnet") return std::make_shared<CommNetComm>(o.hidden);
  if (o.kind == "tarmac") {
    return std::make_shared<TarmacComm>(o.hidden, o.key_dim, o.value_dim,
                                        o.rounds);
  }
  if (is_gated_comm(o.kind)) return make_gated_comm(o);
  throw InputError("unknown communication module '" + o.kind +
                   "' (known: none mean commnet tarmac ic3net "
                   "ic3net_tarmac)");
}

}  // namespace tarmac
