#include "tarmac/train/trainer.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/models/gated_comm.h"
#include "tarmac/train/advantage.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/ic3net_loss.h"
#include "tarmac/train/rollout.h"
#include "tarmac/util/kernels.h"
#include "tarmac/util/parallel.h"
#include "tarmac/util/params.h"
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

// Columns of a shard's row in the first exchange (float64): the sums behind
// the batch-wide advantage normalisation, its episode statistics, its rank's
// stop request and weights fingerprint, then its environment metric sums and,
// for gated policies, its sum of open gates.
enum SumColumn {
  kCount,
  kAdvSum,
  kAdvSqSum,
  kEpisodes,
  kSuccess,
  kReward,
  kLength,
  kStop,
  kWeights,
  kEnvMetrics
};

// A hash of the bits of `params` (FNV-1a) that a double holds exactly (52
// bits).
double weights_fingerprint(const std::vector<torch::Tensor>& params) {
  uint64_t hash = 1469598103934665603ull;
  for (const auto& p : params) {
    const torch::Tensor t = p.detach().contiguous();
    // Eight bytes at a time: it runs on every rank in every update.
    const auto* bytes = static_cast<const char*>(t.data_ptr());
    const size_t words = t.nbytes() / 8;
    for (size_t i = 0; i < words; ++i) {
      uint64_t word;
      std::memcpy(&word, bytes + 8 * i, 8);
      hash = (hash ^ word) * 1099511628211ull;
    }
    for (size_t i = 8 * words; i < t.nbytes(); ++i) {
      hash = (hash ^ static_cast<uint8_t>(bytes[i])) * 1099511628211ull;
    }
  }
  return static_cast<double>(hash & ((1ull << 52) - 1));
}
// A shard's row in the second exchange (float32, the gradient bucket): its
// flattened gradients, then its three losses. The losses are float32 tensors,
// so they travel without rounding.
constexpr int kLossColumns = 3;

RunOptions alone(bool resume, bool progress) {
  RunOptions options;
  options.resume = resume;
  options.progress = progress;
  return options;
}

}  // namespace

Trainer::Trainer(const Config& config, const std::string& out_dir, bool resume,
                 bool progress)
    : Trainer(config, out_dir, alone(resume, progress)) {}

Trainer::Trainer(const Config& config, const std::string& out_dir,
                 const RunOptions& options)
    : config_(config),
      out_dir_(out_dir),
      progress_(options.progress),
      comm_(options.comm ? options.comm : std::make_shared<Communicator>()),
      resume_(options.resume),
      resume_updates_(options.resume_updates) {
  // Parallelism comes only from running shards side by side; every tensor op is
  // single-threaded, because a multi-threaded BLAS changes floating-point
  // results with the thread count.
  set_compute_threads(1);
  // Without --resume, the threads of this process's own config.
  const int threads = options.threads > 0 ? options.threads
                      : resume_           ? 0
                                          : config.get_int("train.threads");
  if (comm_->rank() == 0) {
    const std::string state = start_root(threads);
    if (comm_->world_size() > 1) comm_->broadcast(state);
  } else {
    start_peer(comm_->broadcast(""), config, threads);
  }
}

void Trainer::check_split(const Config& config, int world_size) {
  const int num_envs = config.get_int("train.num_envs");
  const int shard_count = config.get_int("train.shards");
  if (num_envs % shard_count != 0) {
    throw InputError("train.num_envs (" + std::to_string(num_envs) +
                     ") must be a multiple of train.shards (" +
                     std::to_string(shard_count) + ")");
  }
  if (config.get_string("train.algo") == "ic3net" &&
      config.get_double("train.gae_lambda") < 1.0) {
    throw InputError(
        "train.gae_lambda: only train.algo a2c uses it (ic3net's REINFORCE "
        "baseline subtracts from the return); leave it at 1");
  }
  if (config.get_int("train.gate_warmup") > 0 &&
      !is_gated_comm(config.get_string("model.comm"))) {
    throw InputError(
        "train.gate_warmup: only the gated model.comm kinds (ic3net, "
        "ic3net_tarmac) have gates to hold open; leave it at 0");
  }
  if (config.get_string("model.round_timing") == "same_step" &&
      config.get_int("model.rounds") > 1 &&
      config.get_string("model.comm") == "none") {
    throw InputError(
        "model.round_timing: same_step rounds need a communicating model.comm "
        "(model.comm is none)");
  }
  if (config.get_bool("train.team_reward")) {
    if (config.get_string("train.algo") == "ic3net") {
      throw InputError(
          "train.team_reward: only train.algo a2c uses it (ic3net shares "
          "returns through train.mean_ratio)");
    }
    if (config.get_double("train.gae_lambda") < 1.0) {
      throw InputError(
          "train.team_reward needs train.gae_lambda 1 (the team's return has "
          "no per-agent value to bootstrap from)");
    }
  }
  if (shard_count % world_size != 0) {
    throw InputError("train.shards (" + std::to_string(shard_count) +
                     ") must be a multiple of the world size (" +
                     std::to_string(world_size) +
                     "): every rank trains the same number of slices of the "
                     "batch (train.num_envs must stay a multiple of "
                     "train.shards)");
  }
}

void Trainer::build() {
  if (config_.get_int("train.checkpoint_interval") %
          config_.get_int("train.log_interval") !=
      0) {
    // Checkpoints sit on log boundaries, so a resumed log holds exactly the
    // rows of an uninterrupted one.
    throw InputError(
        "train.checkpoint_interval must be a multiple of train.log_interval");
  }
  check_split(config_, comm_->world_size());
  const int shard_count = config_.get_int("train.shards");
  const int per_shard = config_.get_int("train.num_envs") / shard_count;
  const int local = shard_count / comm_->world_size();
  torch::manual_seed(static_cast<uint64_t>(config_.get_int("seed")));
  for (int i = 0; i < local; ++i) {
    Shard sh;
    sh.env = make_env(config_.env_name(), config_.env(), per_shard);
    sh.env_offset = (comm_->rank() * local + i) * per_shard;
    shards_.push_back(std::move(sh));
  }
  policy_ = Policy(config_.policy_options(shards_[0].env->spec()));
  params_ = policy_->parameters();
  param_count_ = 0;
  for (const auto& p : params_) param_count_ += p.numel();
  optimizer_ = std::make_unique<torch::optim::RMSprop>(
      policy_->parameters(),
      torch::optim::RMSpropOptions(config_.get_double("train.lr"))
          .alpha(config_.get_double("train.rmsprop_alpha"))
          .eps(config_.get_double("train.rmsprop_eps")));
}

std::string Trainer::start_root(int threads) {
  const std::string ckpt = out_dir_ + "/checkpoint.pt";
  CheckpointMeta meta;
  if (resume_) {
    meta = read_checkpoint_meta(ckpt);
    config_ = Config::from_yaml(meta.config_yaml, ckpt);
  }
  const int64_t old_updates = config_.get_int("train.updates");
  if (resume_ && resume_updates_ > 0) check_updates_change(meta.update);
  if (threads > 0) config_.set("train.threads", std::to_string(threads));
  build();
  if (resume_) {
    load_checkpoint(ckpt, policy_, optimizer_.get());
    start_update_ = meta.update;
    env_steps_ = meta.env_steps;
    // Files change only once the checkpoint has loaded.
    if (config_.get_int("train.updates") != old_updates)
      record_updates_change(old_updates);
  } else {
    // Before anything in the directory changes, so a bad source costs nothing.
    const std::string init = config_.get_string("train.init_from");
    if (!init.empty()) start_from_weights(init, ckpt);
    std::filesystem::create_directories(out_dir_);
    // A fresh run replaces a previous one: a stale checkpoint could otherwise
    // be resumed against the new metrics, and a stale evaluation would describe
    // the wrong model.
    for (const char* stale :
         {"checkpoint.pt", "checkpoint.pt.tmp", "final_eval.json"}) {
      std::filesystem::remove(out_dir_ + "/" + stale);
    }
    // What an extended earlier run kept (record_updates_change()).
    for (const auto& entry : std::filesystem::directory_iterator(out_dir_)) {
      const std::string name = entry.path().filename().string();
      auto ends_with = [&](const std::string& tail) {
        return name.size() >= tail.size() &&
               name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
      };
      if ((name.rfind("checkpoint.update", 0) == 0 && ends_with(".pt")) ||
          (name.rfind("final_eval.update", 0) == 0 && ends_with(".json"))) {
        std::filesystem::remove(entry.path());
      }
    }
    write_file(out_dir_ + "/config.yaml", config_.to_yaml());
  }
  if (comm_->world_size() == 1) return "";
  // Even a fresh run sends its weights: ranks on other machines or builds
  // must not rely on initialising identically.
  meta.update = start_update_;
  meta.env_steps = env_steps_;
  meta.config_yaml = config_.to_yaml();
  return checkpoint_bytes(policy_, optimizer_.get(), meta);
}

void Trainer::start_from_weights(const std::string& source,
                                 const std::string& own_checkpoint) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(own_checkpoint) &&
      fs::equivalent(source, own_checkpoint, ec)) {
    // A fresh run deletes its directory's checkpoint, which would lose the
    // source.
    throw InputError("train.init_from '" + source +
                     "' is this run's own checkpoint, which a fresh run "
                     "replaces; copy it elsewhere, or continue the run with "
                     "--resume");
  }
  bool with_optimizer = false;
  try {
    with_optimizer = load_initial_weights(source, policy_, optimizer_.get());
  } catch (const InputError& e) {
    throw InputError(std::string("train.init_from: ") + e.what() +
                     " (this run's model must have the same parameters)");
  }
  if (progress_) {
    std::fprintf(stderr, "[train] weights%s from %s\n",
                 with_optimizer ? " and optimizer state" : "", source.c_str());
  }
}

void Trainer::check_updates_change(int64_t at_update) {
  if (resume_updates_ == config_.get_int("train.updates")) return;
  // A schedule follows train.updates when it has a final value and no length
  // of its own.
  const std::pair<const char*, bool> schedules[] = {
      {"train.lr_final", true},
      {"train.entropy_coef_final",
       config_.get_int("train.entropy_coef_updates") == 0}};
  for (const auto& [key, follows_run] : schedules) {
    if (follows_run && config_.get_double(key) != -1) {
      throw InputError(std::string(key) +
                       " is set, so its linear schedule is spread over "
                       "train.updates; this run cannot change its number of "
                       "updates (start a new run instead)");
    }
  }
  if (resume_updates_ < at_update) {
    throw InputError("train.updates=" + std::to_string(resume_updates_) +
                     " is before update " + std::to_string(at_update) +
                     ", which the checkpoint has already reached; give at "
                     "least " +
                     std::to_string(at_update));
  }
  config_.set("train.updates", std::to_string(resume_updates_));
}

void Trainer::record_updates_change(int64_t old_updates) {
  namespace fs = std::filesystem;
  const std::string prefix = out_dir_ + "/";
  if (start_update_ == old_updates) {
    // A finished run: its evaluated model and its evaluation stay available.
    const std::string tag = ".update" + std::to_string(old_updates);
    const std::string kept = prefix + "checkpoint" + tag + ".pt";
    fs::copy_file(prefix + "checkpoint.pt", kept + ".tmp",
                  fs::copy_options::overwrite_existing);
    fs::rename(kept + ".tmp", kept);
    if (fs::exists(prefix + "final_eval.json"))
      fs::rename(prefix + "final_eval.json",
                 prefix + "final_eval" + tag + ".json");
    const int64_t log_every = config_.get_int("train.log_interval");
    if (progress_ && old_updates % log_every != 0) {
      std::fprintf(stderr,
                   "[train] note: the metrics row of update %lld covers %lld "
                   "updates, not train.log_interval (%lld); a run configured "
                   "with %lld updates from the start has no row there (the "
                   "weights are the same)\n",
                   static_cast<long long>(old_updates),
                   static_cast<long long>(old_updates % log_every),
                   static_cast<long long>(log_every),
                   static_cast<long long>(resume_updates_));
    }
  }
  write_file(prefix + "config.yaml", config_.to_yaml());
  // The checkpoint carries the config; a later plain --resume must see N.
  save(start_update_);
}

void Trainer::start_peer(const std::string& state, const Config& own,
                         int threads) {
  const std::string origin = "state received from rank 0";
  const CheckpointMeta meta = read_checkpoint_meta_bytes(state, origin);
  config_ = Config::from_yaml(meta.config_yaml, origin);
  if (!resume_) {
    // Only the thread count may differ between ranks.
    Config mine = own;
    mine.set("train.threads", std::to_string(config_.get_int("train.threads")));
    const std::string a = mine.to_yaml(), b = config_.to_yaml();
    if (a != b) {
      std::istringstream in_a(a), in_b(b);
      std::string line_a, line_b;
      while (std::getline(in_a, line_a) && std::getline(in_b, line_b) &&
             line_a == line_b) {
      }
      throw InputError("rank " + std::to_string(comm_->rank()) +
                       "'s config differs from rank 0's: '" + line_a +
                       "' here, '" + line_b + "' on rank 0");
    }
  }
  if (threads > 0) config_.set("train.threads", std::to_string(threads));
  build();
  load_checkpoint_bytes(state, origin, policy_, optimizer_.get());
  start_update_ = meta.update;
  env_steps_ = meta.env_steps;
}

void Trainer::shard_forward(int index, int64_t update, torch::Tensor& sums) {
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
  Rollout r = collect_rollout(
      policy_, *sh.env, rngs, /*greedy=*/false,
      /*with_grad=*/true, config_.get_int("train.bptt"), nullptr,
      /*gates_open=*/update < config_.get_int("train.gate_warmup"));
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
  const bool ic3net = config_.get_string("train.algo") == "ic3net";
  if (ic3net) {
    ic3net_mix_returns(returns, r.alive, t_count, e_count, n,
                       config_.get_double("train.mean_ratio"));
  } else if (config_.get_bool("train.team_reward")) {
    returns = team_returns(r.reward, r.alive, t_count, e_count, n, gamma);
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
  if (ic3net) {
    // IC3Net's baseline trains the trunk too (its value head is not detached).
    sh.value = policy_->own_value(hidden) * sh.alive;
  } else {
    sh.value = policy_->value(
        config_.get_bool("train.critic_detach") ? hidden.detach() : hidden,
        actions, sh.alive);
  }
  const float lambda =
      static_cast<float>(config_.get_double("train.gae_lambda"));
  if (lambda < 1.f && !ic3net) {
    torch::Tensor v = sh.value.detach().contiguous();
    const std::vector<float> values(v.data_ptr<float>(),
                                    v.data_ptr<float>() + v.numel());
    std::vector<float> adv = gae_advantages(
        r.reward, r.continues, r.alive, values, t_count, agents, gamma, lambda);
    sh.advantage = as_tensor(adv);
  } else {
    // Not gae_advantages() with lambda = 1: equal in exact arithmetic but not
    // bit for bit, and earlier runs and shipped models must reproduce.
    sh.advantage = (sh.ret - sh.value).detach();
  }

  double* row = sums.data_ptr<double>() + index * sums.size(1);
  row[kCount] = sh.alive.sum().item<double>();
  row[kAdvSum] = (sh.advantage * sh.alive).sum().item<double>();
  row[kAdvSqSum] = (sh.advantage.pow(2) * sh.alive).sum().item<double>();
  const auto names = sh.env->episode_metric_names();
  double* metrics = row + kEnvMetrics;
  std::fill(metrics, metrics + names.size(), 0.0);
  row[kReward] = row[kLength] = row[kSuccess] = 0;
  std::vector<float> m(names.size());
  for (int e = 0; e < e_count; ++e) {
    sh.env->episode_metrics(e, m.data());
    for (size_t j = 0; j < m.size(); ++j) metrics[j] += m[j];
    row[kReward] += r.episode_reward[e];
    row[kLength] += sh.env->steps(e);
  }
  for (size_t j = 0; j < names.size(); ++j) {
    if (names[j] == "success") row[kSuccess] = metrics[j];
  }
  row[kEpisodes] = e_count;
  if (policy_->gated()) {
    double open = 0;
    for (float g : r.gate) open += g;
    metrics[names.size()] = open;
  }
}

void Trainer::shard_backward(int index, double count, double steps,
                             double adv_mean, double adv_std,
                             double entropy_coef, torch::Tensor& grads) {
  Shard& sh = shards_[index];
  torch::Tensor advantage = sh.advantage;
  if (config_.get_bool("train.normalize_advantages")) {
    advantage = (advantage - adv_mean) / (adv_std + 1e-8);
  }
  // Every shard divides by the batch-wide count, so the shard gradients add up
  // to the gradient of the batch mean.
  torch::Tensor policy_loss, value_loss, entropy_mean, loss;
  if (config_.get_string("train.algo") == "ic3net") {
    Ic3NetLoss l = ic3net_loss(
        sh.log_prob, sh.entropy, sh.value, sh.ret, advantage, sh.alive, steps,
        config_.get_double("train.value_coef"), entropy_coef);
    policy_loss = l.policy;
    value_loss = l.value;
    loss = l.total;
    // Logged per agent-step, like the actor-critic's.
    entropy_mean = (sh.entropy * sh.alive).sum().detach() / count;
  } else {
    policy_loss = -(sh.log_prob * advantage * sh.alive).sum() / count;
    value_loss = 0.5 * ((sh.ret - sh.value).pow(2) * sh.alive).sum() / count;
    entropy_mean = (sh.entropy * sh.alive).sum() / count;
    loss = policy_loss + config_.get_double("train.value_coef") * value_loss -
           entropy_coef * entropy_mean;
  }
  const std::vector<torch::Tensor> shard_grads = torch::autograd::grad(
      {loss}, params_, /*grad_outputs=*/{}, /*retain_graph=*/false,
      /*create_graph=*/false, /*allow_unused=*/true);
  torch::Tensor row = grads[index];
  int64_t offset = 0;
  for (size_t p = 0; p < params_.size(); ++p) {
    const int64_t numel = params_[p].numel();
    // An unused parameter keeps its zeros, which add like a missing gradient.
    if (shard_grads[p].defined())
      row.narrow(0, offset, numel).copy_(shard_grads[p].reshape({numel}));
    offset += numel;
  }
  float* losses = row.data_ptr<float>() + param_count_;
  losses[0] = policy_loss.item<float>();
  losses[1] = value_loss.item<float>();
  losses[2] = entropy_mean.item<float>();
  // Free the graph's tensors before the next update.
  sh.log_prob = sh.entropy = sh.value = sh.advantage = sh.ret = torch::Tensor();
}

int64_t Trainer::sums_row_size() const {
  return kEnvMetrics +
         static_cast<int64_t>(shards_[0].env->episode_metric_names().size()) +
         (policy_->gated() ? 1 : 0);
}

int64_t Trainer::bucket_row_size() const { return param_count_ + kLossColumns; }

UpdateStats Trainer::train_update(int64_t update, bool stop_requested) {
  const int local = static_cast<int>(shards_.size());
  const int threads = config_.get_int("train.threads");
  const size_t metric_count = shards_[0].env->episode_metric_names().size();
  torch::Tensor local_sums =
      torch::zeros({local, sums_row_size()}, torch::kFloat64);
  // OpenMP thread counts are per thread, so each worker pins its own to 1.
  parallel_for(local, threads, [&](int i) {
    at::set_num_threads(1);
    shard_forward(i, update, local_sums);
  });
  local_sums.select(1, kStop).fill_(stop_requested ? 1.0 : 0.0);
  if (comm_->world_size() > 1)
    local_sums.select(1, kWeights).fill_(weights_fingerprint(params_));
  // Every rank sees every shard's row, in global shard order, and adds them in
  // that order: the same sums whatever the thread count or number of ranks.
  const torch::Tensor sums = comm_->all_gather(local_sums);
  const int shard_count = static_cast<int>(sums.size(0));
  const auto sum_row = [&](int s) {
    return sums.data_ptr<double>() + s * sums.size(1);
  };
  for (int s = 0; s < shard_count; ++s) {
    // Ranks apply the same step to the same gradients, so their weights agree
    // to the bit unless their CPUs round differently.
    if (sum_row(s)[kWeights] != sum_row(0)[kWeights]) {
      throw std::runtime_error(
          "at update " + std::to_string(update) + ", the weights of rank " +
          std::to_string(s / local) +
          " differ from rank 0's: the ranks compute with different "
          "floating-point kernels (other CPUs or settings); set "
          "ATEN_CPU_CAPABILITY and OPENBLAS_CORETYPE to the same values for "
          "every rank");
    }
  }
  double count = 0, adv_sum = 0, adv_sq_sum = 0, steps = 0;
  for (int s = 0; s < shard_count; ++s) {
    count += sum_row(s)[kCount];
    steps += sum_row(s)[kLength];
    adv_sum += sum_row(s)[kAdvSum];
    adv_sq_sum += sum_row(s)[kAdvSqSum];
  }
  count = std::max(1.0, count);
  steps = std::max(1.0, steps);
  const double adv_mean = adv_sum / count;
  const double adv_std =
      std::sqrt(std::max(0.0, adv_sq_sum / count - adv_mean * adv_mean));
  const double ent_coef = entropy_coef(update);
  torch::Tensor local_grads =
      torch::zeros({local, bucket_row_size()}, torch::kFloat32);
  parallel_for(local, threads, [&](int i) {
    at::set_num_threads(1);
    shard_backward(i, count, steps, adv_mean, adv_std, ent_coef, local_grads);
  });
  // The one flat gradient bucket of this update.
  const torch::Tensor grads = comm_->all_gather(local_grads);
  double grad_norm = 0;
  {
    torch::NoGradGuard no_grad;
    torch::Tensor sum = grads[0].narrow(0, 0, param_count_).clone();
    for (int s = 1; s < shard_count; ++s)
      sum.add_(grads[s].narrow(0, 0, param_count_));
    int64_t offset = 0;
    for (auto& param : params_) {
      const int64_t numel = param.numel();
      param.mutable_grad() =
          sum.narrow(0, offset, numel).view_as(param).clone();
      offset += numel;
    }
    // Logged without clipping too, since a run that comes apart shows it
    // here; a plain loop, so the figure does not depend on ATen's threads.
    const float* g = sum.data_ptr<float>();
    double squares = 0;
    for (int64_t i = 0; i < param_count_; ++i)
      squares += static_cast<double>(g[i]) * g[i];
    grad_norm = std::sqrt(squares);
  }
  const double max_norm = config_.get_double("train.max_grad_norm");
  if (max_norm > 0)
    grad_norm = torch::nn::utils::clip_grad_norm_(params_, max_norm);
  const double lr = learning_rate(update);
  for (auto& group : optimizer_->param_groups())
    static_cast<torch::optim::RMSpropOptions&>(group.options()).lr(lr);
  optimizer_->step();

  UpdateStats st;
  st.env_metrics.assign(metric_count, 0.0);
  for (int s = 0; s < shard_count; ++s) {
    const double* row = sum_row(s);
    const float* losses = grads[s].data_ptr<float>() + param_count_;
    st.episodes += row[kEpisodes];
    st.success += row[kSuccess];
    st.reward += row[kReward];
    st.length += row[kLength];
    st.policy_loss += losses[0];
    st.value_loss += losses[1];
    st.entropy += losses[2];
    for (size_t j = 0; j < metric_count; ++j)
      st.env_metrics[j] += row[kEnvMetrics + j];
    if (policy_->gated()) st.gate_open += row[kEnvMetrics + metric_count];
    st.stop = st.stop || row[kStop] != 0;
  }
  st.grad_norm = grad_norm;
  st.agent_steps = count;
  st.env_steps = st.length;
  return st;
}

namespace {

// Column `column` of the last row of the CSV at `path` (0 if there is no row),
// which after a resume is the row of the checkpoint's update.
double last_csv_value(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  std::string header, line, last;
  if (!std::getline(in, header)) return 0.0;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  if (last.empty()) return 0.0;
  std::vector<std::string> names, values;
  std::stringstream hs(header), vs(last);
  for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
  for (std::string f; std::getline(vs, f, ',');) values.push_back(f);
  for (size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == column) return std::strtod(values[i].c_str(), nullptr);
  return 0.0;
}

// Linear interpolation from `start` at update 0 to `final_value` at the last
// update; a negative `final_value` means constant.
double linear_schedule(double start, double final_value, int64_t update,
                       int64_t updates) {
  if (final_value < 0 || updates <= 1) return start;
  const double progress =
      static_cast<double>(update) / static_cast<double>(updates - 1);
  return start + (final_value - start) * std::min(1.0, progress);
}

}  // namespace

double Trainer::entropy_coef(int64_t update) const {
  const int64_t horizon = config_.get_int("train.entropy_coef_updates");
  return linear_schedule(
      config_.get_double("train.entropy_coef"),
      config_.get_double("train.entropy_coef_final"), update,
      horizon > 0 ? horizon : config_.get_int("train.updates"));
}

double Trainer::learning_rate(int64_t update) const {
  return linear_schedule(config_.get_double("train.lr"),
                         config_.get_double("train.lr_final"), update,
                         config_.get_int("train.updates"));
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
    if (nm == "steps" || nm == "steps_per_s") {
      throw std::logic_error("episode metric '" + nm +
                             "' would repeat the column env_" + nm);
    }
    if (nm != "success") columns.push_back("env_" + nm);
  }
  const bool gated = policy_->gated();
  if (gated) columns.push_back("gate_open");
  // Timing columns last: they are the only ones that differ between identical
  // runs.
  columns.push_back("wall_time_s");
  columns.push_back("env_steps_per_s");
  columns.push_back("agent_steps_per_s");
  const bool root = comm_->rank() == 0;
  std::unique_ptr<MetricsLog> log;
  if (root)
    log =
        std::make_unique<MetricsLog>(out_dir_, columns, resume_, start_update_);

  if (root && progress_) {
    std::fprintf(stderr, "[train] kernels %s\n",
                 describe_kernels(active_kernels()).c_str());
  }
  // Not an error: a short run of a warm-up config is a legitimate smoke test.
  if (root && config_.get_int("train.gate_warmup") >=
                  config_.get_int("train.updates")) {
    std::fprintf(stderr,
                 "[train] warning: train.gate_warmup (%d) >= train.updates "
                 "(%d): the gates are never trained, and the evaluation "
                 "samples them from the untrained gate head\n",
                 config_.get_int("train.gate_warmup"),
                 config_.get_int("train.updates"));
  }
  UpdateStats acc;
  acc.env_metrics.assign(names.size(), 0.0);
  int64_t acc_updates = 0;
  // A resumed run's wall_time_s continues from the checkpoint's row, so that
  // it is the training time of the whole run.
  const double wall_before =
      root && resume_ ? last_csv_value(out_dir_ + "/metrics.csv", "wall_time_s")
                      : 0.0;
  auto interval_start = std::chrono::steady_clock::now();
  const auto run_start = interval_start;
  int64_t update = start_update_;
  bool stopped = false;
  while (update < updates) {
    UpdateStats st = train_update(update, stop != nullptr && stop->load());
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
    acc.gate_open += st.gate_open;
    for (size_t j = 0; j < names.size(); ++j)
      acc.env_metrics[j] += st.env_metrics[j];
    ++acc_updates;
    if (root && (update % log_every == 0 || update == updates)) {
      const auto now = std::chrono::steady_clock::now();
      const double secs =
          std::chrono::duration<double>(now - interval_start).count();
      const double wall =
          wall_before + std::chrono::duration<double>(now - run_start).count();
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
      if (gated) row.push_back(acc.gate_open / std::max(1.0, acc.agent_steps));
      row.push_back(wall);
      row.push_back(acc.env_steps / secs);
      row.push_back(acc.agent_steps / secs);
      log->write(row);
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
    if (root && (update % ckpt_every == 0 || update == updates)) save(update);
    if (st.stop && update < updates) {
      stopped = true;
      break;
    }
  }
  // Every rank has received the last update's data before any leaves.
  comm_->barrier();
  comm_->finish();
  if (!root) return !stopped;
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
