#include "tarmac/bench/bench.h"

#include <sys/resource.h>
#include <torch/torch.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tarmac/envs/registry.h"
#include "tarmac/train/config.h"
#include "tarmac/train/rollout.h"
#include "tarmac/train/trainer.h"
#include "tarmac/util/parallel.h"
#include "tarmac/util/rng.h"
#include "tarmac/util/system_info.h"

namespace tarmac {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct ModelVariant {
  const char* name;
  const char* comm;
  int rounds;
};

constexpr ModelVariant kModels[] = {{"none", "none", 1},
                                    {"mean", "mean", 1},
                                    {"commnet", "commnet", 1},
                                    {"tarmac1", "tarmac", 1},
                                    {"tarmac2", "tarmac", 2}};

// Agent slot-steps per second of `env_name` with `params`, random actions, one
// core.
double env_throughput(const std::string& env_name, const Params& params,
                      double seconds) {
  const int e_count = 64;
  auto env = make_env(env_name, params, e_count);
  const EnvSpec& s = env->spec();
  std::vector<int32_t> actions(static_cast<size_t>(e_count) * s.max_agents);
  Rng rng(1);
  uint64_t episode = 0;
  for (int e = 0; e < e_count; ++e) env->reset(e, episode++);
  int64_t steps = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int rep = 0; rep < 100; ++rep) {
      for (auto& a : actions)
        a = static_cast<int32_t>(rng.below(s.num_actions));
      env->step(actions.data());
      ++steps;
      for (int e = 0; e < e_count; ++e) {
        if (env->done()[e]) env->reset(e, episode++);
      }
    }
    elapsed = seconds_since(start);
  }
  return static_cast<double>(steps) * e_count * s.max_agents / elapsed;
}

// Sum over `threads` concurrent single-threaded products of [m x k] * [k x n],
// in GFLOP/s.
double concurrent_gemm(int m, int k, int n, int threads, double seconds) {
  std::vector<double> rates(threads);
  parallel_for(threads, threads, [&](int i) {
    at::set_num_threads(1);
    rates[i] = measure_gemm_gflops(m, k, n, seconds);
  });
  double total = 0;
  for (double r : rates) total += r;
  return total;
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

BenchReport run_bench(const BenchOptions& options) {
  BenchReport report;
  report.cores =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  set_compute_threads(1);
  const double gemm_secs = options.quick ? 0.2 : 1.0;
  // GRU-sized product of one shard on hard: 8 envs x 20 agents, [h || c] -> 3
  // gates.
  report.gemm_gflops_1t = concurrent_gemm(160, 160, 384, 1, gemm_secs);
  report.gemm_gflops_all =
      concurrent_gemm(160, 160, 384, report.cores, gemm_secs);
  std::fprintf(stderr,
               "[bench] gemm 160x160x384: %.1f GFLOP/s on 1 core, %.1f on %d\n",
               report.gemm_gflops_1t, report.gemm_gflops_all, report.cores);

  const auto tmp = std::filesystem::temp_directory_path() /
                   ("tarmac_bench_" + std::to_string(::getpid()));
  for (const char* difficulty : {"easy", "medium", "hard"}) {
    Params env = env_params("traffic_junction");
    env.set("difficulty", difficulty);
    const double env_rate =
        env_throughput("traffic_junction", env, options.quick ? 0.2 : 1.0);
    const std::string preset = std::string("tj_") + difficulty;
    std::fprintf(stderr, "[bench] %s env: %.3g agent-steps/s\n", preset.c_str(),
                 env_rate);
    if (std::string(difficulty) == "medium") {
      BenchCase c;
      c.name = preset;
      c.env_agent_steps_per_s = env_rate;
      report.cases.push_back(c);
      continue;
    }
    for (const ModelVariant& m : kModels) {
      Config config;
      config.apply_overrides(
          {"env.difficulty=" + std::string(difficulty),
           "model.comm=" + std::string(m.comm),
           "model.rounds=" + std::to_string(m.rounds),
           "train.threads=" + std::to_string(options.threads)});
      BenchCase c;
      c.name = preset + "/" + m.name;
      c.env_agent_steps_per_s = env_rate;
      c.threads = options.threads;
      Trainer trainer(config, (tmp / c.name).string(), /*resume=*/false,
                      /*progress=*/false);
      const EnvSpec spec = make_env(config.env_name(), config.env(), 1)->spec();
      const int num_envs = config.get_int("train.num_envs");
      const double slots_per_episode =
          static_cast<double>(spec.max_agents) * spec.max_steps;
      // Inference: one shard-sized batch per thread, no gradients.
      {
        torch::NoGradGuard no_grad;
        const int reps = options.quick ? 1 : 3;
        auto env = make_env(config.env_name(), config.env(), num_envs);
        std::vector<Rng> rngs(num_envs);
        const auto start = Clock::now();
        for (int rep = 0; rep < reps; ++rep) {
          for (int e = 0; e < num_envs; ++e) env->reset(e, derive_seed(rep, e));
          collect_rollout(trainer.policy(), *env, rngs, false, false);
        }
        c.infer_agent_steps_per_s =
            reps * num_envs * slots_per_episode / seconds_since(start);
      }
      trainer.train_update(0);  // warm-up
      const int updates = options.quick ? 1 : 4;
      const auto start = Clock::now();
      for (int u = 1; u <= updates; ++u) trainer.train_update(u);
      c.train_agent_steps_per_s =
          updates * num_envs * slots_per_episode / seconds_since(start);
      auto& policy = trainer.policy();
      c.flops_per_agent_step =
          3.0 * (policy->actor_flops_per_agent(spec.max_agents) +
                 policy->critic_flops_per_agent());
      c.train_gflops = c.flops_per_agent_step * c.train_agent_steps_per_s / 1e9;
      c.efficiency = c.train_gflops / report.gemm_gflops_all;
      std::fprintf(stderr,
                   "[bench] %-18s infer %.3g  train %.3g agent-steps/s  %.2f "
                   "GFLOP/s  eff %.3f\n",
                   c.name.c_str(), c.infer_agent_steps_per_s,
                   c.train_agent_steps_per_s, c.train_gflops, c.efficiency);
      report.cases.push_back(c);
    }
  }
  report.peak_rss_mb = peak_rss_kb() / 1024.0;
  report.dist =
      run_dist_bench(options.quick, options.cli_path, (tmp / "dist").string());
  std::filesystem::remove_all(tmp);
  return report;
}

std::string bench_json(const BenchReport& r) {
  nlohmann::ordered_json j;
  j["gemm_gflops_1t"] = r.gemm_gflops_1t;
  j["gemm_gflops_all"] = r.gemm_gflops_all;
  j["cores"] = r.cores;
  j["peak_rss_mb"] = r.peak_rss_mb;
  j["cases"] = nlohmann::json::array();
  for (const auto& c : r.cases) {
    nlohmann::ordered_json k;
    k["name"] = c.name;
    k["env_agent_steps_per_s"] = c.env_agent_steps_per_s;
    k["infer_agent_steps_per_s"] = c.infer_agent_steps_per_s;
    k["train_agent_steps_per_s"] = c.train_agent_steps_per_s;
    k["flops_per_agent_step"] = c.flops_per_agent_step;
    k["train_gflops"] = c.train_gflops;
    k["efficiency"] = c.efficiency;
    k["threads"] = c.threads;
    j["cases"].push_back(k);
  }
  const DistBenchResult& d = r.dist;
  j["distributed"] =
      nlohmann::ordered_json{{"name", d.name},
                             {"bucket_floats", d.bucket_floats},
                             {"exchange_ms", d.exchange_ms},
                             {"allreduce_ms", d.allreduce_ms},
                             {"env_steps_per_s_1_rank", d.env_steps_per_s_1},
                             {"env_steps_per_s_2_ranks", d.env_steps_per_s_2},
                             {"speedup_2_ranks", d.speedup}};
  return j.dump(2);
}

std::string bench_table(const BenchReport& r) {
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof(line),
                "gemm ceiling (160x160x384): %.1f GFLOP/s 1 core, %.1f GFLOP/s "
                "%d cores\n",
                r.gemm_gflops_1t, r.gemm_gflops_all, r.cores);
  os << line;
  std::snprintf(line, sizeof(line), "%-18s %12s %12s %12s %10s %9s %6s\n",
                "case", "env a-st/s", "infer a-st/s", "train a-st/s", "GFLOP/s",
                "effic.", "thr");
  os << line;
  for (const auto& c : r.cases) {
    std::snprintf(
        line, sizeof(line), "%-18s %12.3g %12.3g %12.3g %10.2f %9.3f %6d\n",
        c.name.c_str(), c.env_agent_steps_per_s, c.infer_agent_steps_per_s,
        c.train_agent_steps_per_s, c.train_gflops, c.efficiency, c.threads);
    os << line;
  }
  std::snprintf(line, sizeof(line), "peak resident memory: %.0f MiB\n",
                r.peak_rss_mb);
  os << line;
  const DistBenchResult& d = r.dist;
  std::snprintf(line, sizeof(line),
                "distributed %s, 2 ranks: gradient exchange %.2f ms per update "
                "(bucket of %lld floats per slice; a sum all-reduce of it "
                "%.2f ms)\n",
                d.name.c_str(), d.exchange_ms,
                static_cast<long long>(d.bucket_floats), d.allreduce_ms);
  os << line;
  if (d.speedup > 0) {
    std::snprintf(line, sizeof(line),
                  "distributed %s training, 1 shard worker per rank: 1 rank "
                  "%.0f env-steps/s, 2 ranks %.0f env-steps/s, x%.2f\n",
                  d.name.c_str(), d.env_steps_per_s_1, d.env_steps_per_s_2,
                  d.speedup);
    os << line;
  }
  return os.str();
}

}  // namespace tarmac
