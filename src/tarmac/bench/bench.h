// `tarmac bench`: measures, on the machine it runs on, the matrix-multiply
// ceiling, environment stepping, policy inference and full training throughput,
// and peak memory, so that every speed figure is read against what the hardware
// can do.
#ifndef TARMAC_BENCH_BENCH_H_
#define TARMAC_BENCH_BENCH_H_

#include <string>
#include <vector>

#include "tarmac/bench/dist_bench.h"

namespace tarmac {

struct BenchOptions {
  bool quick = false;  // fewer repetitions (for smoke tests)
  int threads = 2;     // shard workers for the training cases
  // The `tarmac` executable, which the 1- and 2-rank throughput cases start
  // ("" skips them).
  std::string cli_path;
};

// One (environment preset, model) case.
struct BenchCase {
  std::string name;  // e.g. "tj_hard/tarmac2"
  double env_agent_steps_per_s =
      0;  // random actions, one core, agent slots per second
  double infer_agent_steps_per_s =
      0;  // no-grad rollout, agent slots per second
  double train_agent_steps_per_s = 0;  // rollout + backward + optimizer step
  double flops_per_agent_step =
      0;  // training FLOPs per agent slot-step, from layer sizes
  double train_gflops = 0;  // achieved training GFLOP/s
  double efficiency = 0;    // train_gflops / gemm_gflops_all
  int threads = 1;
};

struct BenchReport {
  double gemm_gflops_1t = 0;
  double gemm_gflops_all = 0;
  int cores = 1;
  std::vector<BenchCase> cases;
  double peak_rss_mb =
      0;  // of this process after all cases, i.e. of the largest training case
  DistBenchResult dist;
};

// Runs every measurement; progress lines go to stderr.
BenchReport run_bench(const BenchOptions& options);

// The report as one JSON object (keys as in BenchReport / BenchCase).
std::string bench_json(const BenchReport& report);
// The report as a human-readable table.
std::string bench_table(const BenchReport& report);

}  // namespace tarmac

#endif  // TARMAC_BENCH_BENCH_H_
