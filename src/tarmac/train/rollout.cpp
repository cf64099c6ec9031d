#include "tarmac/train/rollout.h"

#include <algorithm>
#include <cstring>

namespace tarmac {
namespace {

torch::Tensor copy_float(const float* data, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(data), shape, torch::kFloat32)
      .clone();
}

}  // namespace

ObsBatch observation_tensors(const BatchedEnv& env) {
  const EnvSpec& s = env.spec();
  const int64_t m = static_cast<int64_t>(s.num_envs) * s.max_agents;
  ObsBatch obs;
  obs.dense = copy_float(env.dense_obs(), {m, s.dense_dim});
  obs.sparse_index = torch::from_blob(const_cast<int64_t*>(env.sparse_index()),
                                      {m, s.sparse_slots}, torch::kInt64)
                         .clone();
  obs.sparse_weight = copy_float(env.sparse_weight(), {m, s.sparse_slots});
  return obs;
}

Rollout collect_rollout(Policy& policy, BatchedEnv& env,
                        std::vector<Rng>& action_rngs, bool greedy,
                        bool with_grad, int bptt, const StepObserver& observer,
                        bool gates_open) {
  const EnvSpec& s = env.spec();
  const int e_count = s.num_envs, n = s.max_agents, a_count = s.num_actions;
  const size_t agents = static_cast<size_t>(e_count) * n;
  torch::AutoGradMode grad_mode(with_grad);
  Rollout r;
  r.episode_reward.assign(e_count, 0.f);
  PolicyState state = policy->initial_state(e_count, n);
  std::vector<int32_t> actions(agents, 0), gates;
  std::vector<float> alive(agents), fresh(agents);
  for (int t = 0; t < s.max_steps; ++t) {
    bool all_done = true;
    for (int e = 0; e < e_count; ++e) all_done = all_done && env.done()[e];
    if (all_done) break;
    for (size_t k = 0; k < agents; ++k) {
      alive[k] = env.alive()[k] && !env.done()[k / n] ? 1.f : 0.f;
      fresh[k] = env.spawned()[k] ? 0.f : 1.f;
    }
    torch::Tensor alive_t =
        torch::from_blob(alive.data(), {e_count, n}, torch::kFloat32).clone();
    if (bptt > 0 && t > 0 && t % bptt == 0) state.detach();
    // A new agent in a reused slot must not inherit its predecessor's memory or
    // messages.
    if (std::find(fresh.begin(), fresh.end(), 0.f) != fresh.end()) {
      state.keep_only(
          torch::from_blob(fresh.data(), {e_count, n}, torch::kFloat32)
              .clone());
    }
    PolicyStep out = policy->step(observation_tensors(env), alive_t, state);
    torch::Tensor log_p = torch::log_softmax(out.logits, 2);
    torch::Tensor p_t = log_p.exp();
    torch::Tensor probs = p_t.detach().contiguous();
    const float* p = probs.data_ptr<float>();
    const bool gated = out.gate_logits.defined();
    torch::Tensor gate_log_p, gate_p_t, gate_probs;
    const float* gp = nullptr;
    if (gated) {
      gate_log_p = torch::log_softmax(out.gate_logits, 2);
      gate_p_t = gate_log_p.exp();
      gate_probs = gate_p_t.detach().contiguous();
      gp = gate_probs.data_ptr<float>();
      gates.assign(agents, 0);
    }
    for (int e = 0; e < e_count; ++e) {
      for (int i = 0; i < n; ++i) {
        const size_t k = static_cast<size_t>(e) * n + i;
        int32_t a = 0;
        if (alive[k] > 0) {
          const float* row = p + k * a_count;
          if (greedy) {
            a = static_cast<int32_t>(std::max_element(row, row + a_count) -
                                     row);
          } else {
            const double u = action_rngs[e].uniform();
            double acc = 0;
            a = a_count - 1;
            for (int j = 0; j < a_count; ++j) {
              acc += row[j];
              if (u < acc) {
                a = j;
                break;
              }
            }
          }
        }
        actions[k] = a;
        if (gated && alive[k] > 0) {
          // The gate takes the draw after the action: models without a gate
          // keep their sampling stream.
          const float p_silent = gp[2 * k];
          gates[k] = greedy ? (gp[2 * k + 1] > p_silent ? 1 : 0)
                            : (action_rngs[e].uniform() < p_silent ? 0 : 1);
          if (gates_open) gates[k] = 1;
        }
      }
    }
    torch::Tensor a_t =
        torch::from_blob(actions.data(), {e_count, n}, torch::kInt32)
            .to(torch::kInt64);
    torch::Tensor step_log_prob = log_p.gather(2, a_t.unsqueeze(2)).squeeze(2);
    torch::Tensor step_entropy = -(p_t * log_p).sum(2);
    if (gated) {
      torch::Tensor g_t =
          torch::from_blob(gates.data(), {e_count, n}, torch::kInt32)
              .to(torch::kInt64);
      if (!gates_open) {
        step_log_prob =
            step_log_prob + gate_log_p.gather(2, g_t.unsqueeze(2)).squeeze(2);
        step_entropy = step_entropy - (gate_p_t * gate_log_p).sum(2);
      }
      policy->communicate(&out, alive_t, g_t.to(torch::kFloat32));
      r.gate.insert(r.gate.end(), gates.begin(), gates.end());
    }
    r.log_prob.push_back(step_log_prob);
    r.entropy.push_back(step_entropy);
    r.hidden.push_back(out.next.h);
    for (size_t k = 0; k < agents; ++k) r.actions.push_back(actions[k]);
    r.alive.insert(r.alive.end(), alive.begin(), alive.end());
    env.step(actions.data());
    for (size_t k = 0; k < agents; ++k) {
      // A finished environment is left untouched by step(), so its reward
      // buffer still holds its last step's rewards: count only agents that
      // acted, as the training rewards do.
      const float rew = alive[k] > 0 ? env.reward()[k] : 0.f;
      r.episode_reward[k / n] += rew;
      r.reward.push_back(rew);
      r.continues.push_back(
          alive[k] > 0 && env.alive()[k] && !env.spawned()[k] ? 1.f : 0.f);
    }
    if (observer) observer(t, out, actions, env);
    state = out.next;
    ++r.steps;
  }
  return r;
}

}  // namespace tarmac
