// Helpers for tests of LibTorch modules.
#ifndef TARMAC_TESTS_TORCH_TEST_UTIL_H_
#define TARMAC_TESTS_TORCH_TEST_UTIL_H_

#include <torch/torch.h>

#include <string>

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

}  // namespace testing_util
}  // namespace tarmac

#endif  // TARMAC_TESTS_TORCH_TEST_UTIL_H_
