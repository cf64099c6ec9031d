#include <cstdio>

#include "cli/commands.h"
#include "tarmac/bench/bench.h"
#include "tarmac/util/subprocess.h"

namespace tarmac::cli {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench", "Measure throughput against this machine's ceiling");
  auto json = std::make_shared<bool>(false);
  auto opts = std::make_shared<BenchOptions>();
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->add_flag("--quick", opts->quick, "fewer repetitions");
  cmd->add_option("--threads", opts->threads,
                  "shard workers for training cases")
      ->check(CLI::PositiveNumber);
  cmd->callback([=] {
    opts->cli_path = self_executable();
    BenchReport r = run_bench(*opts);
    std::printf("%s\n", (*json ? bench_json(r) : bench_table(r)).c_str());
  });
}

}  // namespace tarmac::cli
