// Generalised advantage estimation (Schulman et al., 2016) over the per-agent
// step layout of a rollout: index t * agents + k for step t and agent slot k.
#ifndef TARMAC_TRAIN_ADVANTAGE_H_
#define TARMAC_TRAIN_ADVANTAGE_H_

#include <cstddef>
#include <vector>

namespace tarmac {

// A_t = delta_t + gamma * lambda * c_t * A_{t+1} with
// delta_t = r_t + gamma * c_t * V_{t+1} - V_t, where c_t (`continues`) is 1 if
// the agent is still in the episode at t + 1 and 0 otherwise; nothing follows
// the last step. lambda = 1 gives the discounted return minus V_t. Slots with
// alive 0 get 0. All vectors have t_count * agents entries.
std::vector<float> gae_advantages(const std::vector<float>& reward,
                                  const std::vector<float>& continues,
                                  const std::vector<float>& alive,
                                  const std::vector<float>& value, int t_count,
                                  size_t agents, float gamma, float lambda);

// The team's discounted return (train.team_reward), the paper's global reward
// (section 3: "the agent team receives a global reward"; CommNet's Traffic
// Junction reward is the sum over cars): with R_t = sum over the agents that
// acted at t of their rewards, G_t = R_t + gamma * G_{t+1} per environment,
// running to the end of the episode whoever leaves or joins on the way. Every
// agent alive at t gets G_t; other slots get 0. Layout [T][E][N], as the
// rollout's.
std::vector<float> team_returns(const std::vector<float>& reward,
                                const std::vector<float>& alive, int t_count,
                                int num_envs, int agents, float gamma);

}  // namespace tarmac

#endif  // TARMAC_TRAIN_ADVANTAGE_H_
