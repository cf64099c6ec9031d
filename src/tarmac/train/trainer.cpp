#include "tarmac/train/trainer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tarmac/envs/registry.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/rollout.h"
#include "tarmac/util/parallel.h"
#include "tarmac/util/rng.h"
#include "tarmac/util/system_info.h"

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

Trainer::Trainer(const Config& config, const std::string& out_dir, bool resume,
                 bool progress)
    : config_(config), out_dir_(out_dir), progress_(progress), resume_(resume) {
  const std::string ckpt = out_dir_ + "/checkpoint.pt";
  CheckpointMeta meta;
  if (resume_) {
    meta = read_checkpoint_meta(ckpt);
    config_ = Config::from_yaml(meta.config_yaml, ckpt);
  }
  if (config_.get_int("train.checkpoint_interval") %
          config_.get_int("train.log_interval") !=
      0) {
    // Checkpoints sit on log boundaries, so a resumed log holds exactly the
    // rows of an uninterrupted one.
    throw InputError(
        "train.checkpoint_interval must be a multiple of train.log_interval");
  }
  const int num_envs = config_.get_int("train.num_envs");
  const int shard_count = config_.get_int("train.shards");
  if (num_envs % shard_count != 0) {
    throw InputError("train.num_envs (" + std::to_string(num_envs) +
                     ") must be a multiple of train.shards (" +
                     std::to_string(shard_count) + ")");
  }
  // Parallelism comes only from running shards side by side; every tensor op is
  // single-threaded, because a multi-threaded BLAS changes floating-point
  // results with the thread count.
  set_compute_threads(1);
  torch::manual_seed(static_cast<uint64_t>(config_.get_int("seed")));
  for (int i = 0; i < shard_count; ++i) {
    Shard sh;
    sh.env =
        make_env(config_.env_name(), config_.env(), num_envs / shard_count);
    sh.env_offset = i * (num_envs / shard_count);
    shards_.push_back(std::move(sh));
  }
  policy_ = Policy(config_.policy_options(shards_[0].env->spec()));
  params_ = policy_->parameters();
  optimizer_ = std::make_unique<torch::optim::RMSprop>(
      policy_->parameters(),
      torch::optim::RMSpropOptions(config_.get_double("train.lr"))
          .alpha(config_.get_double("train.rmsprop_alpha"))
          .eps(config_.get_double("train.rmsprop_eps")));
  if (resume_) {
    load_checkpoint(ckpt, policy_, optimizer_.get());
    start_update_ = meta.update;
    env_steps_ = meta.env_steps;
  } else {
    std::filesystem::create_directories(out_dir_);
    // A fresh run replaces a previous one: a stale checkpoint could otherwise
    // be resumed against the new metrics, and a stale evaluation would describe
    // the wrong model.
    for (const char* stale :
         {"checkpoint.pt", "checkpoint.pt.tmp", "final_eval.json"}) {
      std::filesystem::remove(out_dir_ + "/" + stale);
    }
    write_file(out_dir_ + "/config.yaml", config_.to_yaml());
  }
}

void Trainer::shard_forward(int index, int64_t update) {
  Shard& sh = shards_[index];
  const EnvSpec& s = sh.env->spec();
  const int e_count = s.num_envs, n = s.max_agents;
  const uint64_t update_seed =
      derive_seed(static_cast<uint64_t>(config_.get_int("seed")), update);
  sh.env->set_epoch(static_cast<int>(update));
  std::vector<Rng> rngs;
  for (int e = 0; e < e_count; ++e) {
    const uint64_t global = static_cast<uint64_t>(sh.env_offset + e);
    sh.env->reset(e, derive_seed(update_seed, 2 * global));
    rngs.emplace_back(derive_seed(update_seed, 2 * global + 1));
  }
  Rollout r =
      collect_rollout(policy_, *sh.env, rngs, /*greedy=*/false,
                      /*with_grad=*/true, config_.get_int("train.bptt"));
  const int t_count = r.steps;
  const size_t agents = static_cast<size_t>(e_count) * n;
  // Per-agent discounted returns; an agent's return stops where it leaves the
  // episode.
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
    return torch::from_blob(v.data(), {t_count, e_count, n}, torch::kFloat32)
        .clone();
  };
  sh.ret = as_tensor(returns);
  sh.alive = as_tensor(r.alive);
  torch::Tensor actions =
      torch::from_blob(r.actions.data(), {t_count, e_count, n}, torch::kInt64)
          .clone();
  torch::Tensor hidden = torch::stack(r.hidden);
  sh.log_prob = torch::stack(r.log_prob);
  sh.entropy = torch::stack(r.entropy);
  // A detached critic keeps large value errors from swamping the policy
  // gradient of the trunk.
  sh.value = policy_->value(
      config_.get_bool("train.critic_detach") ? hidden.detach() : hidden,
      actions, sh.alive);
  sh.advantage = (sh.ret - sh.value).detach();
  sh.count = sh.alive.sum().item<double>();
  sh.adv_sum = (sh.advantage * sh.alive).sum().item<double>();
  sh.adv_sq_sum = (sh.advantage.pow(2) * sh.alive).sum().item<double>();

  sh.stats = UpdateStats();
  const auto names = sh.env->episode_metric_names();
  sh.stats.env_metrics.assign(names.size(), 0.0);
  std::vector<float> m(names.size());
  for (int e = 0; e < e_count; ++e) {
    sh.env->episode_metrics(e, m.data());
    for (size_t j = 0; j < m.size(); ++j) sh.stats.env_metrics[j] += m[j];
    sh.stats.reward += r.episode_reward[e];
    sh.stats.length += sh.env->steps(e);
  }
  for (size_t j = 0; j < names.size(); ++j) {
    if (names[j] == "success") sh.stats.success = sh.stats.env_metrics[j];
  }
  sh.stats.episodes = e_count;
}

void Trainer::shard_backward(int index, double count, double adv_mean,
                             double adv_std, double entropy_coef) {
  Shard& sh = shards_[index];
  torch::Tensor advantage = sh.advantage;
  if (config_.get_bool("train.normalize_advantages")) {
    advantage = (advantage - adv_mean) / (adv_std + 1e-8);
  }
  // Every shard divides by the batch-wide count, so the shard gradients add up
  // to the gradient of the batch mean.
  torch::Tensor policy_loss =
      -(sh.log_prob * advantage * sh.alive).sum() / count;
  torch::Tensor value_loss =
      0.5 * ((sh.ret - sh.value).pow(2) * sh.alive).sum() / count;
  torch::Tensor entropy_mean = (sh.entropy * sh.alive).sum() / count;
  torch::Tensor loss = policy_loss +
                       config_.get_double("train.value_coef") * value_loss -
                       entropy_coef * entropy_mean;
  sh.grads = torch::autograd::grad(
      {loss}, params_, /*grad_outputs=*/{}, /*retain_graph=*/false,
      /*create_graph=*/false, /*allow_unused=*/true);
  sh.stats.policy_loss = policy_loss.item<double>();
  sh.stats.value_loss = value_loss.item<double>();
  sh.stats.entropy = entropy_mean.item<double>();
  // Free the graph's tensors before the next update.
  sh.log_prob = sh.entropy = sh.value = sh.advantage = sh.ret = torch::Tensor();
}

UpdateStats Trainer::train_update(int64_t update) {
  const int shard_count = static_cast<int>(shards_.size());
  const int threads = config_.get_int("train.threads");
  // OpenMP thread counts are per thread, so each worker pins its own to 1.
  parallel_for(shard_count, threads, [&](int i) {
    at::set_num_threads(1);
    shard_forward(i, update);
  });
  double count = 0, adv_sum = 0, adv_sq_sum = 0;
  for (const Shard& sh :
       shards_) {  // fixed order: the same sums whatever the thread count
    count += sh.count;
    adv_sum += sh.adv_sum;
    adv_sq_sum += sh.adv_sq_sum;
  }
  count = std::max(1.0, count);
  const double adv_mean = adv_sum / count;
  const double adv_std =
      std::sqrt(std::max(0.0, adv_sq_sum / count - adv_mean * adv_mean));
  const double ent_coef = entropy_coef(update);
  parallel_for(shard_count, threads, [&](int i) {
    at::set_num_threads(1);
    shard_backward(i, count, adv_mean, adv_std, ent_coef);
  });
  {
    torch::NoGradGuard no_grad;
    for (size_t p = 0; p < params_.size(); ++p) {
      torch::Tensor sum;
      for (const Shard& sh : shards_) {
        if (!sh.grads[p].defined()) continue;
        sum = sum.defined() ? sum + sh.grads[p] : sh.grads[p].clone();
      }
      params_[p].mutable_grad() =
          sum.defined() ? sum : torch::zeros_like(params_[p]);
    }
  }
  for (Shard& sh : shards_) sh.grads.clear();
  double grad_norm = 0;
  const double max_norm = config_.get_double("train.max_grad_norm");
  if (max_norm > 0)
    grad_norm = torch::nn::utils::clip_grad_norm_(params_, max_norm);
  optimizer_->step();

  UpdateStats st;
  st.env_metrics.assign(shards_[0].stats.env_metrics.size(), 0.0);
  for (const Shard& sh : shards_) {
    st.episodes += sh.stats.episodes;
    st.success += sh.stats.success;
    st.reward += sh.stats.reward;
    st.length += sh.stats.length;
    st.policy_loss += sh.stats.policy_loss;
    st.value_loss += sh.stats.value_loss;
    st.entropy += sh.stats.entropy;
    for (size_t j = 0; j < st.env_metrics.size(); ++j)
      st.env_metrics[j] += sh.stats.env_metrics[j];
  }
  st.grad_norm = grad_norm;
  st.agent_steps = count;
  st.env_steps = st.length;
  return st;
}

double Trainer::entropy_coef(int64_t update) const {
  const double start = config_.get_double("train.entropy_coef");
  const double final_coef = config_.get_double("train.entropy_coef_final");
  const int64_t updates = config_.get_int("train.updates");
  if (final_coef < 0 || updates <= 1) return start;
  const double progress =
      static_cast<double>(update) / static_cast<double>(updates - 1);
  return start + (final_coef - start) * std::min(1.0, progress);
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
  const auto names = shards_[0].env->episode_metric_names();
  std::vector<std::string> columns = {"update",      "env_steps",
                                      "episodes",    "success_rate",
                                      "mean_reward", "mean_episode_length",
                                      "entropy",     "policy_loss",
                                      "value_loss",  "grad_norm"};
  for (const auto& nm : names) {
    if (nm != "success") columns.push_back("env_" + nm);
  }
  // Timing columns last: they are the only ones that differ between identical
  // runs.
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
    for (size_t j = 0; j < names.size(); ++j)
      acc.env_metrics[j] += st.env_metrics[j];
    ++acc_updates;
    if (update % log_every == 0 || update == updates) {
      const auto now = std::chrono::steady_clock::now();
      const double secs =
          std::chrono::duration<double>(now - interval_start).count();
      const double wall =
          std::chrono::duration<double>(now - run_start).count();
      std::vector<double> row = {double(update),
                                 double(env_steps_),
                                 acc.episodes,
                                 acc.success / acc.episodes,
                                 acc.reward / acc.episodes,
                                 acc.length / acc.episodes,
                                 acc.entropy / acc_updates,
                                 acc.policy_loss / acc_updates,
                                 acc.value_loss / acc_updates,
                                 acc.grad_norm / acc_updates};
      for (size_t j = 0; j < names.size(); ++j) {
        if (names[j] != "success")
          row.push_back(acc.env_metrics[j] / acc.episodes);
      }
      row.push_back(wall);
      row.push_back(acc.env_steps / secs);
      row.push_back(acc.agent_steps / secs);
      log.write(row);
      if (progress_) {
        std::fprintf(stderr,
                     "[train] update %lld/%lld  env_steps %lld  success %.3f  "
                     "reward %.2f  "
                     "entropy %.3f  %.0f env-steps/s\n",
                     static_cast<long long>(update),
                     static_cast<long long>(updates),
                     static_cast<long long>(env_steps_),
                     acc.success / acc.episodes, acc.reward / acc.episodes,
                     acc.entropy / acc_updates, acc.env_steps / secs);
      }
      acc = UpdateStats();
      acc.env_metrics.assign(names.size(), 0.0);
      acc_updates = 0;
      interval_start = std::chrono::steady_clock::now();
    }
    if (update % ckpt_every == 0 || update == updates) save(update);
  }
  if (stopped) {
    if (progress_)
      std::fprintf(stderr, "[train] stopped; resume with --resume\n");
    return false;
  }
  const int eval_episodes = config_.get_int("eval.episodes");
  if (eval_episodes > 0) {
    if (progress_)
      std::fprintf(stderr, "[train] final evaluation: %d episodes\n",
                   eval_episodes);
    EvalResult res = evaluate(
        policy_, config_, eval_episodes,
        static_cast<uint64_t>(config_.get_int("eval.seed")),
        config_.get_bool("eval.greedy"), config_.get_int("eval.num_envs"),
        config_.get_int("train.threads"));
    write_file(out_dir_ + "/final_eval.json", eval_result_json(res) + "\n");
    if (progress_)
      std::fprintf(stderr, "[train] final evaluation: %s\n",
                   eval_result_json(res).c_str());
  }
  return true;
}

}  // namespace tarmac
