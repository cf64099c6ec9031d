// The attention computation of TarMAC, shared by the plain and the gated
// (IC3Net) modules.
#ifndef TARMAC_MODELS_TARMAC_ATTENTION_H_
#define TARMAC_MODELS_TARMAC_ATTENTION_H_

#include <torch/torch.h>

#include "tarmac/models/comm.h"

namespace tarmac {

// TarMAC attention (eqs. 2-4) over `rounds` rounds with the merged signature /
// query / value head `kqv` and, for rounds > 1, the state update `next_state`:
// receiver j (receivers[j] = 1) attends over the senders i with senders[i] =
// 1, itself included when it sends; the other rows and columns of the weights
// are zero. `receivers` and `senders` are float 0/1 masks [E, N]. TarmacComm
// passes senders = receivers = alive; ic3net_tarmac passes alive * open gates.
CommOutput tarmac_attention(torch::nn::Linear kqv, torch::nn::Linear next_state,
                            int key_dim, int value_dim, int rounds,
                            const torch::Tensor& h,
                            const torch::Tensor& receivers,
                            const torch::Tensor& senders);

// Registers on `module` the heads that tarmac_attention() uses: "kqv", h ->
// [k (d_k) | q (d_k) | v (d_v)], and for rounds > 1 "next_state", [c || h] ->
// h' (eq. 4).
void register_tarmac_heads(torch::nn::Module* module, int hidden, int key_dim,
                           int value_dim, int rounds, torch::nn::Linear* kqv,
                           torch::nn::Linear* next_state);

// Floating-point operations of tarmac_attention() per agent per step, with n
// agents per environment.
double tarmac_flops_per_agent(int hidden, int key_dim, int value_dim,
                              int rounds, int n);

}  // namespace tarmac

#endif  // TARMAC_MODELS_TARMAC_ATTENTION_H_
