#include "tarmac/models/gated_comm.h"

#include "tarmac/models/tarmac_attention.h"
#include "tarmac/util/params.h"

namespace tarmac {

bool is_gated_comm(const std::string& kind) {
  return kind == "ic3net" || kind == "ic3net_tarmac";
}

Ic3NetComm::Ic3NetComm(int hidden, bool blocks_receiving)
    : GatedCommModule(blocks_receiving), hidden_(hidden) {
  map_ = register_module("map", torch::nn::Linear(hidden, hidden));
}

CommOutput Ic3NetComm::forward_gated(const torch::Tensor& h,
                                     const torch::Tensor& alive,
                                     const torch::Tensor& open) {
  const int64_t n = alive.size(1);
  torch::Tensor senders = alive * open;
  torch::Tensor allowed = receivers(alive, open).unsqueeze(2) *
                          senders.unsqueeze(1) *
                          (1 - torch::eye(n, alive.options())).unsqueeze(0);
  torch::Tensor w = allowed / allowed.sum(2, true).clamp_min(1);
  torch::Tensor has_sender = (w.sum(2, true) > 0).to(h.dtype());
  return {map_->forward(torch::bmm(w, h)) * has_sender, {w}};
}

double Ic3NetComm::flops_per_agent(int n) const {
  return 2.0 * n * hidden_ + 2.0 * hidden_ * hidden_;
}

Ic3NetTarmacComm::Ic3NetTarmacComm(int hidden, int key_dim, int value_dim,
                                   int rounds, bool blocks_receiving)
    : GatedCommModule(blocks_receiving),
      hidden_(hidden),
      key_dim_(key_dim),
      value_dim_(value_dim),
      rounds_(rounds) {
  register_tarmac_heads(this, hidden, key_dim, value_dim, rounds, &kqv_,
                        &next_state_);
}

CommOutput Ic3NetTarmacComm::forward_gated(const torch::Tensor& h,
                                           const torch::Tensor& alive,
                                           const torch::Tensor& open) {
  return tarmac_attention(kqv_, next_state_, key_dim_, value_dim_, rounds_, h,
                          receivers(alive, open), alive * open);
}

double Ic3NetTarmacComm::flops_per_agent(int n) const {
  return tarmac_flops_per_agent(hidden_, key_dim_, value_dim_, rounds_, n);
}

std::shared_ptr<CommModule> make_gated_comm(const CommOptions& o) {
  if (o.kind == "ic3net")
    return std::make_shared<Ic3NetComm>(o.hidden, o.gate_blocks_receiving);
  if (o.kind == "ic3net_tarmac") {
    return std::make_shared<Ic3NetTarmacComm>(
        o.hidden, o.key_dim, o.value_dim, o.rounds, o.gate_blocks_receiving);
  }
  throw InputError("communication module '" + o.kind + "' has no gate");
}

}  // namespace tarmac
