#include "tarmac/train/advantage.h"

namespace tarmac {

std::vector<float> gae_advantages(const std::vector<float>& reward,
                                  const std::vector<float>& continues,
                                  const std::vector<float>& alive,
                                  const std::vector<float>& value, int t_count,
                                  size_t agents, float gamma, float lambda) {
  std::vector<float> adv(static_cast<size_t>(t_count) * agents, 0.f);
  for (int t = t_count - 1; t >= 0; --t) {
    for (size_t k = 0; k < agents; ++k) {
      const size_t idx = t * agents + k;
      if (alive[idx] == 0.f) continue;
      const bool last = t + 1 >= t_count;
      const float c = last ? 0.f : continues[idx];
      const float next_value = last ? 0.f : value[idx + agents];
      const float next_adv = last ? 0.f : adv[idx + agents];
      const float delta = reward[idx] + gamma * c * next_value - value[idx];
      adv[idx] = delta + gamma * lambda * c * next_adv;
    }
  }
  return adv;
}

std::vector<float> team_returns(const std::vector<float>& reward,
                                const std::vector<float>& alive, int t_count,
                                int num_envs, int agents, float gamma) {
  const size_t width = static_cast<size_t>(num_envs) * agents;
  std::vector<float> out(t_count * width, 0.f);
  // A finished episode records no rewards, so the running sum needs no cut.
  std::vector<float> g(num_envs, 0.f);
  for (int t = t_count - 1; t >= 0; --t) {
    for (int e = 0; e < num_envs; ++e) {
      const size_t base = t * width + static_cast<size_t>(e) * agents;
      float team = 0.f;
      for (int i = 0; i < agents; ++i)
        team += alive[base + i] * reward[base + i];
      g[e] = team + gamma * g[e];
      for (int i = 0; i < agents; ++i) {
        if (alive[base + i] != 0.f) out[base + i] = g[e];
      }
    }
  }
  return out;
}

}  // namespace tarmac
