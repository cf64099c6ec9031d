#include "tarmac/eval/replay_recorder.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/eval/replay_env.h"
#include "tarmac/train/rollout.h"

namespace tarmac {
namespace {

// The state of an env's agent slots at a decision point.
struct SlotsState {
  bool done = false;
  std::vector<ReplayAgent> agents;
};

// Replays of one batch of episodes being recorded.
class BatchRecorder {
 public:
  BatchRecorder(const BatchedEnv& env, const ReplayEnvAdapter& adapter,
                std::vector<Replay>* replays)
      : env_(env), adapter_(adapter), replays_(*replays) {
    const std::vector<std::string> names = env.episode_metric_names();
    const auto it = std::find(names.begin(), names.end(), "collisions");
    if (it != names.end()) collisions_metric_ = it - names.begin();
    metrics_.resize(names.size());
    last_collisions_.assign(env.spec().num_envs, 0);
    for (int e = 0; e < env.spec().num_envs; ++e) slots_.push_back(capture(e));
  }

  // StepObserver body: completes step t from the state captured before it.
  void on_step(int t, const PolicyStep& out,
               const std::vector<int32_t>& actions) {
    const EnvSpec& s = env_.spec();
    const torch::Tensor probs = torch::softmax(out.logits, 2).contiguous();
    std::vector<torch::Tensor> weights;
    for (const auto& w : out.comm_weights) weights.push_back(w.contiguous());
    // IC3Net gate: the probability of speaking; the sampled gate shows in
    // the last matrix of weights (a silent sender's column is zero; same-step
    // rounds before it are gated by the previous step's gates).
    const torch::Tensor gate_probs =
        out.gate_logits.defined()
            ? torch::softmax(out.gate_logits, 2).contiguous()
            : torch::Tensor();
    for (int e = 0; e < s.num_envs; ++e) {
      if (slots_[e].done) continue;
      ReplayStep step;
      step.t = t;
      step.agents = std::move(slots_[e].agents);
      for (int i = 0; i < s.max_agents; ++i) {
        const size_t k = static_cast<size_t>(e) * s.max_agents + i;
        ReplayAgent& a = step.agents[i];
        if (!a.alive) continue;
        // As in training: only agents that acted at t are paid for it.
        step.reward += env_.reward()[k];
        ++step.n_active;
        step.attention_ids.push_back(i);
        a.action = actions[k];
        const float* p = probs.data_ptr<float>() + k * s.num_actions;
        a.probs.assign(p, p + s.num_actions);
        a.reward = env_.reward()[k];
        if (gate_probs.defined())
          a.gate = gate_probs.data_ptr<float>()[2 * k + 1];
      }
      for (const torch::Tensor& w : weights) {
        step.attention.push_back(attention_rows(w, e, step.attention_ids));
      }
      if (collisions_metric_ >= 0) {
        env_.episode_metrics(e, metrics_.data());
        const int total = static_cast<int>(metrics_[collisions_metric_]);
        step.collisions = total - last_collisions_[e];
        last_collisions_[e] = total;
      }
      replays_[e].steps.push_back(std::move(step));
      slots_[e] = capture(e);
    }
  }

  // Positions after the last step, for the footer.
  std::vector<std::pair<int, int>> final_positions(int e) const {
    std::vector<std::pair<int, int>> out;
    for (const ReplayAgent& a : slots_[e].agents)
      out.emplace_back(a.row, a.col);
    return out;
  }

 private:
  // Slot states of env e as the policy will see them at the next step; a
  // finished env records no more steps, but its state gives the footer's final
  // positions.
  SlotsState capture(int e) const {
    const EnvSpec& s = env_.spec();
    SlotsState state;
    state.done = env_.done()[e] != 0;
    state.agents.resize(s.max_agents);
    for (int i = 0; i < s.max_agents; ++i) {
      const size_t k = static_cast<size_t>(e) * s.max_agents + i;
      ReplayAgent& a = state.agents[i];
      a.alive = env_.alive()[k] != 0;
      if (!a.alive) continue;
      a.spawned = env_.spawned()[k] != 0;
      env_.agent_position(e, i, &a.row, &a.col);
      a.observation = adapter_.observation_summary(env_, e, i);
      a.goal = adapter_.goal(env_, e, i);
    }
    return state;
  }

  static std::vector<std::vector<double>> attention_rows(
      const torch::Tensor& w, int e, const std::vector<int>& ids) {
    const int64_t n = w.size(1);
    const float* base = w.data_ptr<float>() + e * n * n;
    std::vector<std::vector<double>> rows;
    for (int recv : ids) {
      std::vector<double> row;
      for (int send : ids) row.push_back(base[recv * n + send]);
      rows.push_back(std::move(row));
    }
    return rows;
  }

  const BatchedEnv& env_;
  const ReplayEnvAdapter& adapter_;
  std::vector<Replay>& replays_;
  std::vector<SlotsState> slots_;
  std::ptrdiff_t collisions_metric_ = -1;
  std::vector<float> metrics_;
  std::vector<int> last_collisions_;
};

ReplayHeader make_header(const BatchedEnv& env, const ReplayEnvAdapter& adapter,
                         const Config& config, const PolicyOptions& policy,
                         const ReplayRecordOptions& options) {
  ReplayHeader h;
  h.env_name = config.env_name();
  for (const ParamDef& def : config.env().defs()) {
    h.env_params[def.name] = config.env().raw(def.name);
  }
  adapter.map_size(env, &h.rows, &h.cols);
  h.max_agents = env.spec().max_agents;
  h.max_steps = env.spec().max_steps;
  h.action_names = adapter.action_names(env);
  h.scene = adapter.scene(env);
  h.comm = policy.comm.kind;
  h.rounds = comm_weight_rounds(policy);
  if (policy.same_step_rounds && h.rounds > 1) h.round_timing = "same_step";
  h.checkpoint = options.checkpoint;
  h.seed = options.seed;
  h.greedy = options.greedy;
  return h;
}

}  // namespace

int comm_weight_rounds(const PolicyOptions& policy) {
  const CommOptions& comm = policy.comm;
  if (comm.kind == "none") return 0;
  const bool rounds = policy.same_step_rounds || comm.kind == "tarmac" ||
                      comm.kind == "ic3net_tarmac";
  return rounds ? comm.rounds : 1;
}

void record_replays(Policy& policy, const Config& config,
                    const ReplayRecordOptions& options,
                    const std::function<void(const Replay&)>& sink) {
  torch::NoGradGuard no_grad;
  const std::unique_ptr<ReplayEnvAdapter> adapter =
      make_replay_env_adapter(config.env_name());
  const int num_envs = std::max(1, options.num_envs);
  for (int start = 0; start < options.episodes; start += num_envs) {
    const int batch = std::min(num_envs, options.episodes - start);
    auto env = make_env(config.env_name(), config.env(), batch);
    std::vector<Rng> rngs = start_eval_episodes(*env, options.seed, start);
    std::vector<Replay> replays(batch);
    for (int e = 0; e < batch; ++e) {
      replays[e].header =
          make_header(*env, *adapter, config, policy->options(), options);
      replays[e].header.episode = start + e;
      replays[e].header.scene = adapter->episode_scene(*env, e);
      adapter->episode_map_size(*env, e, &replays[e].header.rows,
                                &replays[e].header.cols);
    }
    BatchRecorder recorder(*env, *adapter, &replays);
    const Rollout rollout = collect_rollout(
        policy, *env, rngs, options.greedy, /*with_grad=*/false, /*bptt=*/0,
        [&](int t, const PolicyStep& out, const std::vector<int32_t>& actions,
            const BatchedEnv&) { recorder.on_step(t, out, actions); });
    const std::vector<std::string> names = env->episode_metric_names();
    std::vector<float> metrics(names.size());
    for (int e = 0; e < batch; ++e) {
      ReplayFooter& f = replays[e].footer;
      f.steps = static_cast<int>(replays[e].steps.size());
      f.total_reward = rollout.episode_reward[e];
      env->episode_metrics(e, metrics.data());
      for (size_t j = 0; j < names.size(); ++j)
        f.metrics[names[j]] = metrics[j];
      const auto success = f.metrics.find("success");
      if (success != f.metrics.end()) f.success = success->second > 0.5;
      f.final_positions = recorder.final_positions(e);
      // The sampled gates ([T][E][N]) are known only once the rollout is done.
      if (!rollout.gate.empty()) {
        const size_t n = env->spec().max_agents;
        for (ReplayStep& step : replays[e].steps) {
          for (size_t i = 0; i < n; ++i) {
            ReplayAgent& a = step.agents[i];
            if (!a.alive) continue;
            a.gate_open =
                rollout
                    .gate[(static_cast<size_t>(step.t) * batch + e) * n + i] >
                0.5f;
          }
        }
      }
      sink(replays[e]);
    }
  }
}

}  // namespace tarmac
