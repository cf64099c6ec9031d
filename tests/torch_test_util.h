// Helpers for tests of LibTorch modules.
#ifndef TARMAC_TESTS_TORCH_TEST_UTIL_H_
#define TARMAC_TESTS_TORCH_TEST_UTIL_H_

#include <torch/torch.h>

#include <string>

#include "tarmac/envs/env.h"
#include "tarmac/models/policy.h"

namespace tarmac {
namespace testing_util {

// Overwrites the weight and bias of the linear layer of `m` registered as
// `prefix` (e.g. "kqv") with the given values, for hand-computed examples.
inline void set_linear(torch::nn::Module& m, const std::string& prefix,
                       const torch::Tensor& weight, const torch::Tensor& bias) {
  torch::NoGradGuard g;
  for (auto& p : m.named_parameters()) {
    if (p.key() == prefix + ".weight") p.value().copy_(weight);
    if (p.key() == prefix + ".bias") p.value().copy_(bias);
  }
}

// Options of a small policy for hand-built batches: `dense_dim` dense
// observation values and one sparse slot, 4 actions, hidden size 8, signature
// 4, message value 6, one round of `kind`.
inline PolicyOptions SmallPolicyOptions(const std::string& kind,
                                        int dense_dim) {
  PolicyOptions o;
  o.dense_dim = dense_dim;
  o.sparse_dim = 1;
  o.sparse_slots = 1;
  o.num_actions = 4;
  o.critic_hidden = 8;
  o.comm.kind = kind;
  o.comm.hidden = 8;
  o.comm.key_dim = 4;
  o.comm.value_dim = 6;
  return o;
}

// One environment of `dense.size(0)` agents with the given dense observations
// (the sparse slot has weight 0).
inline ObsBatch DenseObservations(const torch::Tensor& dense) {
  const int64_t m = dense.size(0);
  return {dense, torch::zeros({m, 1}, torch::kInt64), torch::zeros({m, 1})};
}

}  // namespace testing_util
}  // namespace tarmac

#endif  // TARMAC_TESTS_TORCH_TEST_UTIL_H_
