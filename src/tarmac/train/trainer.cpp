#include "tarmac/train/trainer.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tarmac/envs/registry.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/rollout.h"
#include "tarmac/util/rng.h"

namespace tarmac {
namespace {

void write_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw InputError("cannot write '" + path + "'");
    out << text;
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

Trainer::Trainer(const Config& config, const std::string& out_dir, bool resume, bool progress)
    : config_(config), out_dir_(out_dir), progress_(progress), resume_(resume) {
  const std::string ckpt = out_dir_ + "/checkpoint.pt";
  CheckpointMeta meta;
  if (resume_) {
    meta = read_checkpoint_meta(ckpt);
    config_ = Config::from_yaml(meta.config_yaml, ckpt);
  }
  if (config_.get_int("train.checkpoint_interval") % config_.get_int("train.log_interval") != 0) {
    // Checkpoints sit on log boundaries, so a resumed log holds exactly the rows of an
    // uninterrupted one.
    throw InputError("train.checkpoint_interval must be a multiple of train.log_interval");
  }
  at::set_num_threads(config_.get_int("train.threads"));
  torch::manual_seed(static_cast<uint64_t>(config_.get_int("seed")));
  env_ = make_env(config_.env_name(), config_.env(), config_.get_int("train.num_envs"));
  policy_ = Policy(config_.policy_options(env_->spec()));
  optimizer_ = std::make_unique<torch::optim::RMSprop>(
      policy_->parameters(), torch::optim::RMSpropOptions(config_.get_double("train.lr"))
                                 .alpha(config_.get_double("train.rmsprop_alpha"))
                                 .eps(config_.get_double("train.rmsprop_eps")));
  if (resume_) {
    load_checkpoint(ckpt, policy_, optimizer_.get());
    start_update_ = meta.update;
    env_steps_ = meta.env_steps;
  } else {
    std::filesystem::create_directories(out_dir_);
    write_file(out_dir_ + "/config.yaml", config_.to_yaml());
  }
}

UpdateStats Trainer::train_update(int64_t update) {
  const EnvSpec& s = env_->spec();
  const int e_count = s.num_envs, n = s.max_agents;
  const uint64_t update_seed = derive_seed(static_cast<uint64_t>(config_.get_int("seed")), update);
  env_->set_epoch(static_cast<int>(update));
  std::vector<Rng> rngs;
  for (int e = 0; e < e_count; ++e) {
    env_->reset(e, derive_seed(update_seed, 2 * static_cast<uint64_t>(e)));
    rngs.emplace_back(derive_seed(update_seed, 2 * static_cast<uint64_t>(e) + 1));
  }
  Rollout r = collect_rollout(policy_, *env_, rngs, /*greedy=*/false, /*with_grad=*/true,
                              config_.get_int("train.bptt"));
  const int t_count = r.steps;
  const size_t agents = static_cast<size_t>(e_count) * n;
  // Per-agent discounted returns; an agent's return stops where it leaves the episode.
  const float gamma = static_cast<float>(config_.get_double("train.gamma"));
  std::vector<float> returns(t_count * agents, 0.f);
  for (int t = t_count - 1; t >= 0; --t) {
    for (size_t k = 0; k < agents; ++k) {
      const size_t idx = t * agents + k;
      const float next = t + 1 < t_count ? returns[idx + agents] : 0.f;
      returns[idx] = r.reward[idx] + gamma * r.continues[idx] * next;
    }
  }
  auto as_tensor = [&](std::vector<float>& v) {
    return torch::from_blob(v.data(), {t_count, e_count, n}, torch::kFloat32).clone();
  };
  torch::Tensor ret = as_tensor(returns);
  torch::Tensor alive = as_tensor(r.alive);
  torch::Tensor actions =
      torch::from_blob(r.actions.data(), {t_count, e_count, n}, torch::kInt64).clone();
  torch::Tensor hidden = torch::stack(r.hidden);
  torch::Tensor log_prob = torch::stack(r.log_prob);
  torch::Tensor entropy = torch::stack(r.entropy);
  // A detached critic keeps large value errors from swamping the policy gradient of the trunk.
  torch::Tensor value = policy_->value(
      config_.get_bool("train.critic_detach") ? hidden.detach() : hidden, actions, alive);
  const double count = std::max(1.0, alive.sum().item<double>());
  torch::Tensor advantage = (ret - value).detach();
  if (config_.get_bool("train.normalize_advantages")) {
    torch::Tensor mean = (advantage * alive).sum() / count;
    torch::Tensor var = ((advantage - mean).pow(2) * alive).sum() / count;
    advantage = (advantage - mean) / (var.sqrt() + 1e-8);
  }
  torch::Tensor policy_loss = -(log_prob * advantage * alive).sum() / count;
  torch::Tensor value_loss = 0.5 * ((ret - value).pow(2) * alive).sum() / count;
  torch::Tensor entropy_mean = (entropy * alive).sum() / count;
  torch::Tensor loss = policy_loss + config_.get_double("train.value_coef") * value_loss -
                       config_.get_double("train.entropy_coef") * entropy_mean;
  optimizer_->zero_grad();
  loss.backward();
  double grad_norm = 0;
  const double max_norm = config_.get_double("train.max_grad_norm");
  if (max_norm > 0) {
    grad_norm = torch::nn::utils::clip_grad_norm_(policy_->parameters(), max_norm);
  }
  optimizer_->step();

  UpdateStats st;
  const auto names = env_->episode_metric_names();
  st.env_metrics.assign(names.size(), 0.0);
  std::vector<float> m(names.size());
  for (int e = 0; e < e_count; ++e) {
    env_->episode_metrics(e, m.data());
    for (size_t j = 0; j < m.size(); ++j) st.env_metrics[j] += m[j];
    st.reward += r.episode_reward[e];
    st.length += env_->steps(e);
  }
  for (size_t j = 0; j < names.size(); ++j) {
    if (names[j] == "success") st.success = st.env_metrics[j];
  }
  st.episodes = e_count;
  st.entropy = entropy_mean.item<double>();
  st.policy_loss = policy_loss.item<double>();
  st.value_loss = value_loss.item<double>();
  st.grad_norm = grad_norm;
  st.agent_steps = count;
  st.env_steps = st.length;
  return st;
}

void Trainer::save(int64_t update) {
  CheckpointMeta meta;
  meta.update = update;
  meta.env_steps = env_steps_;
  meta.config_yaml = config_.to_yaml();
  save_checkpoint(out_dir_ + "/checkpoint.pt", policy_, optimizer_.get(), meta);
}

bool Trainer::run(const std::atomic<bool>* stop) {
  const int64_t updates = config_.get_int("train.updates");
  const int64_t log_every = config_.get_int("train.log_interval");
  const int64_t ckpt_every = config_.get_int("train.checkpoint_interval");
  const auto names = env_->episode_metric_names();
  std::vector<std::string> columns = {"update", "env_steps", "episodes", "success_rate",
                                      "mean_reward", "mean_episode_length", "entropy",
                                      "policy_loss", "value_loss", "grad_norm"};
  for (const auto& nm : names) {
    if (nm != "success") columns.push_back("env_" + nm);
  }
  // Timing columns last: they are the only ones that differ between identical runs.
  columns.push_back("wall_time_s");
  columns.push_back("env_steps_per_s");
  columns.push_back("agent_steps_per_s");
  MetricsLog log(out_dir_, columns, resume_, start_update_);

  UpdateStats acc;
  acc.env_metrics.assign(names.size(), 0.0);
  int64_t acc_updates = 0;
  auto interval_start = std::chrono::steady_clock::now();
  const auto run_start = interval_start;
  int64_t update = start_update_;
  bool stopped = false;
  while (update < updates) {
    if (stop != nullptr && stop->load()) {
      stopped = true;
      break;
    }
    UpdateStats st = train_update(update);
    ++update;
    env_steps_ += static_cast<int64_t>(st.env_steps);
    acc.episodes += st.episodes;
    acc.success += st.success;
    acc.reward += st.reward;
    acc.length += st.length;
    acc.entropy += st.entropy;
    acc.policy_loss += st.policy_loss;
    acc.value_loss += st.value_loss;
    acc.grad_norm += st.grad_norm;
    acc.agent_steps += st.agent_steps;
    acc.env_steps += st.env_steps;
    for (size_t j = 0; j < names.size(); ++j) acc.env_metrics[j] += st.env_metrics[j];
    ++acc_updates;
    if (update % log_every == 0 || update == updates) {
      const auto now = std::chrono::steady_clock::now();
      const double secs = std::chrono::duration<double>(now - interval_start).count();
      const double wall = std::chrono::duration<double>(now - run_start).count();
      std::vector<double> row = {double(update), double(env_steps_), acc.episodes,
                                 acc.success / acc.episodes, acc.reward / acc.episodes,
                                 acc.length / acc.episodes, acc.entropy / acc_updates,
                                 acc.policy_loss / acc_updates, acc.value_loss / acc_updates,
                                 acc.grad_norm / acc_updates};
      for (size_t j = 0; j < names.size(); ++j) {
        if (names[j] != "success") row.push_back(acc.env_metrics[j] / acc.episodes);
      }
      row.push_back(wall);
      row.push_back(acc.env_steps / secs);
      row.push_back(acc.agent_steps / secs);
      log.write(row);
      if (progress_) {
        std::fprintf(stderr,
                     "[train] update %lld/%lld  env_steps %lld  success %.3f  reward %.2f  "
                     "entropy %.3f  %.0f env-steps/s\n",
                     static_cast<long long>(update), static_cast<long long>(updates),
                     static_cast<long long>(env_steps_), acc.success / acc.episodes,
                     acc.reward / acc.episodes, acc.entropy / acc_updates, acc.env_steps / secs);
      }
      acc = UpdateStats();
      acc.env_metrics.assign(names.size(), 0.0);
      acc_updates = 0;
      interval_start = std::chrono::steady_clock::now();
    }
    if (update % ckpt_every == 0 || update == updates) save(update);
  }
  if (stopped) {
    if (progress_) std::fprintf(stderr, "[train] stopped; resume with --resume\n");
    return false;
  }
  const int eval_episodes = config_.get_int("eval.episodes");
  if (eval_episodes > 0) {
    if (progress_) std::fprintf(stderr, "[train] final evaluation: %d episodes\n", eval_episodes);
    EvalResult res = evaluate(policy_, config_, eval_episodes,
                              static_cast<uint64_t>(config_.get_int("eval.seed")),
                              config_.get_bool("eval.greedy"), config_.get_int("eval.num_envs"));
    write_file(out_dir_ + "/final_eval.json", eval_result_json(res) + "\n");
    if (progress_) std::fprintf(stderr, "[train] final evaluation: %s\n", eval_result_json(res).c_str());
  }
  return true;
}

}  // namespace tarmac
