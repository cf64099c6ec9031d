// The distributed part of `tarmac bench`, on Traffic Junction hard with TarMAC
// 2 rounds: what the gradient exchange of one update costs between two ranks
// on this machine, and the training throughput of one rank against two local
// ranks started through `tarmac launch`.
#ifndef TARMAC_BENCH_DIST_BENCH_H_
#define TARMAC_BENCH_DIST_BENCH_H_

#include <cstdint>
#include <string>

namespace tarmac {

struct DistBenchResult {
  std::string name = "tj_hard/tarmac2";
  int64_t bucket_floats = 0;  // gradient bucket of one slice of the batch
  // Both all-gathers of one update (slice sums, then the gradient bucket)
  // between two ranks over loopback TCP, in milliseconds.
  double exchange_ms = 0;
  // A plain sum all-reduce of one bucket, for comparison (not reproducible
  // across world sizes, so training does not use it), in milliseconds.
  double allreduce_ms = 0;
  // Training environment steps per second of 1 and 2 ranks, one shard worker
  // each (0 when no `tarmac` executable was given).
  double env_steps_per_s_1 = 0;
  double env_steps_per_s_2 = 0;
  double speedup = 0;  // env_steps_per_s_2 / env_steps_per_s_1
};

// Measures the exchange in this process (two ranks on two threads) and, when
// `cli_path` names the `tarmac` executable, the throughput of 1 and 2 ranks as
// child processes training in `scratch_dir`. `quick` takes fewer samples.
DistBenchResult run_dist_bench(bool quick, const std::string& cli_path,
                               const std::string& scratch_dir);

}  // namespace tarmac

#endif  // TARMAC_BENCH_DIST_BENCH_H_
