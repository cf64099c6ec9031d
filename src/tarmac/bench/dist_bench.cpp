#include "tarmac/bench/dist_bench.h"

#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "tarmac/train/config.h"
#include "tarmac/train/distributed.h"
#include "tarmac/train/trainer.h"
#include "tarmac/util/subprocess.h"

namespace tarmac {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start)
      .count();
}

Config tarmac2_hard() {
  Config config;
  config.apply_overrides(
      {"env.difficulty=hard", "model.comm=tarmac", "model.rounds=2"});
  return config;
}

// Times, on two ranks in this process, the two all-gathers of an update with
// rows of the trainer's sizes, and a sum all-reduce of one bucket. Sets the
// results of rank 0.
void time_exchange(int64_t sums_size, int64_t bucket_size, int reps,
                   DistBenchResult* result) {
  const int port = free_local_port();
  std::vector<std::thread> ranks;
  for (int r = 0; r < 2; ++r) {
    ranks.emplace_back([=] {
      DistOptions options;
      options.world_size = 2;
      options.rank = r;
      options.master = "127.0.0.1:" + std::to_string(port);
      Communicator comm(options);
      torch::Tensor sums = torch::rand({1, sums_size}, torch::kFloat64);
      torch::Tensor bucket = torch::rand({1, bucket_size});
      torch::Tensor flat = bucket[0].clone();
      auto exchange = [&] {
        comm.all_gather(sums);
        comm.all_gather(bucket);
      };
      // Warm-up: the first transfers set up Gloo's buffers and pairs.
      for (int i = 0; i < 3; ++i) {
        exchange();
        comm.all_reduce_sum(flat);
      }
      comm.barrier();
      auto start = Clock::now();
      for (int i = 0; i < reps; ++i) exchange();
      const double exchange_ms = ms_since(start) / reps;
      comm.barrier();
      start = Clock::now();
      for (int i = 0; i < reps; ++i) comm.all_reduce_sum(flat);
      const double allreduce_ms = ms_since(start) / reps;
      comm.barrier();
      comm.finish();
      if (r == 0) {
        result->exchange_ms = exchange_ms;
        result->allreduce_ms = allreduce_ms;
      }
    });
  }
  for (auto& t : ranks) t.join();
}

// Environment steps per second between the first and the last row of the
// metrics.csv in `dir` (so the first update, which warms up, is left out).
double steps_per_second(const std::string& dir) {
  std::ifstream in(dir + "/metrics.csv");
  std::string line;
  std::vector<std::vector<double>> rows;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) header.push_back(field);
  }
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    rows.emplace_back();
    while (std::getline(fields, field, ','))
      rows.back().push_back(std::stod(field));
  }
  size_t steps = header.size(), wall = header.size();
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "env_steps") steps = i;
    if (header[i] == "wall_time_s") wall = i;
  }
  if (rows.size() < 2 || steps == header.size() || wall == header.size())
    throw std::runtime_error("bench: no usable metrics in " + dir);
  return (rows.back()[steps] - rows.front()[steps]) /
         (rows.back()[wall] - rows.front()[wall]);
}

}  // namespace

DistBenchResult run_dist_bench(bool quick, const std::string& cli_path,
                               const std::string& scratch_dir) {
  DistBenchResult result;
  std::filesystem::create_directories(scratch_dir);
  const Config config = tarmac2_hard();
  {
    Trainer probe(config, scratch_dir + "/probe", /*resume=*/false,
                  /*progress=*/false);
    result.bucket_floats = probe.bucket_row_size();
    time_exchange(probe.sums_row_size(), probe.bucket_row_size(),
                  quick ? 20 : 100, &result);
  }
  std::fprintf(stderr,
               "[bench] %s exchange between 2 ranks: %.2f ms per update "
               "(bucket %lld floats); all-reduce of a bucket %.2f ms\n",
               result.name.c_str(), result.exchange_ms,
               static_cast<long long>(result.bucket_floats),
               result.allreduce_ms);
  if (cli_path.empty()) return result;

  Config run = config;
  // Long enough that the drift of the machine and the first updates average
  // out (docs/distributed.md).
  const int updates = quick ? 4 : 30;
  run.apply_overrides({"train.updates=" + std::to_string(updates),
                       "train.log_interval=1",
                       "train.checkpoint_interval=" + std::to_string(updates),
                       "eval.episodes=0"});
  const std::string config_path = scratch_dir + "/tj_hard_tarmac2.yaml";
  std::ofstream(config_path) << run.to_yaml();
  for (int nproc : {1, 2}) {
    const std::string dir = scratch_dir + "/ranks" + std::to_string(nproc);
    // One shard worker per rank either way, so that the ratio is the one of
    // processes, not of threads.
    const int status =
        run_quietly(cli_path, {"launch", "--nproc", std::to_string(nproc), "--",
                               "train", "--config", config_path, "--out", dir,
                               "--quiet", "--force", "--threads", "1"});
    if (!exited_ok(status)) {
      throw std::runtime_error("bench: `tarmac launch --nproc " +
                               std::to_string(nproc) + "` failed (" +
                               describe_exit(status) + ")");
    }
    (nproc == 1 ? result.env_steps_per_s_1 : result.env_steps_per_s_2) =
        steps_per_second(dir);
  }
  result.speedup = result.env_steps_per_s_2 / result.env_steps_per_s_1;
  std::fprintf(stderr,
               "[bench] %s training: 1 rank %.0f env-steps/s, 2 ranks %.0f "
               "(x%.2f)\n",
               result.name.c_str(), result.env_steps_per_s_1,
               result.env_steps_per_s_2, result.speedup);
  return result;
}

}  // namespace tarmac
