#include "tarmac/train/ic3net_loss.h"

namespace tarmac {

void ic3net_mix_returns(std::vector<float>& returns,
                        const std::vector<float>& alive, int steps,
                        int num_envs, int agents, double mean_ratio) {
  if (mean_ratio == 0) return;
  for (int t = 0; t < steps; ++t) {
    for (int e = 0; e < num_envs; ++e) {
      const size_t base = (static_cast<size_t>(t) * num_envs + e) * agents;
      double sum = 0, count = 0;
      for (int i = 0; i < agents; ++i) {
        sum += alive[base + i] * returns[base + i];
        count += alive[base + i];
      }
      if (count == 0) continue;
      const double mean = sum / count;
      for (int i = 0; i < agents; ++i) {
        if (alive[base + i] == 0) continue;
        returns[base + i] = static_cast<float>(
            mean_ratio * mean + (1 - mean_ratio) * returns[base + i]);
      }
    }
  }
}

Ic3NetLoss ic3net_loss(const torch::Tensor& log_prob,
                       const torch::Tensor& entropy,
                       const torch::Tensor& baseline, const torch::Tensor& ret,
                       const torch::Tensor& advantage,
                       const torch::Tensor& alive, double steps,
                       double value_coef, double entropy_coef) {
  Ic3NetLoss l;
  l.policy = -(log_prob * advantage * alive).sum() / steps;
  l.value = ((baseline - ret).pow(2) * alive).sum() / steps;
  l.entropy = (entropy * alive).sum() / steps;
  l.total = l.policy + value_coef * l.value - entropy_coef * l.entropy;
  return l;
}

}  // namespace tarmac
