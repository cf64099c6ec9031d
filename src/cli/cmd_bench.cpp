#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/validators.h"
#include "tarmac/bench/bench.h"
#include "tarmac/envs/house.h"
#include "tarmac/util/subprocess.h"

namespace tarmac::cli {
namespace {

// Frames per second of the house ray caster (house_raycast.h) at 64x64 RGB on
// one thread: from every agent's spawn point of a few generated houses, the
// view at each of the 40 headings, over and over; house generation is not
// timed.
double house_render_fps(bool quick) {
  Params p = house_params();
  HouseEnv env(p, 1);
  std::vector<float> frame(env.renderer().frame_size());
  const double budget = quick ? 0.2 : 2.0;
  using Clock = std::chrono::steady_clock;
  double seconds = 0;
  long frames = 0;
  for (uint64_t seed = 0; seconds < budget; ++seed) {
    env.reset(0, seed % 8);
    const auto t0 = Clock::now();
    const HouseLayout& layout = env.house(0).layout;
    for (int i = 0; i < env.spec().max_agents; ++i) {
      Pose pose = env.pose(0, i);
      for (int k = 0; k < HouseEnv::kHeadings; ++k) {
        pose.heading = k * (2 * 3.14159265358979323846 / HouseEnv::kHeadings);
        env.renderer().render(layout, pose, {}, frame.data());
        ++frames;
      }
    }
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return frames / seconds;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench", "Measure throughput against this machine's ceiling");
  auto json = std::make_shared<bool>(false);
  auto house_only = std::make_shared<bool>(false);
  auto opts = std::make_shared<BenchOptions>();
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->add_flag("--quick", opts->quick, "fewer repetitions");
  cmd->add_flag("--house-only", *house_only,
                "only the case \"house render 64x64\"");
  cmd->add_option("--threads", opts->threads,
                  "shard workers for training cases")
      ->check(positive_int());
  cmd->callback([=] {
    std::fprintf(stderr, "[bench] house render 64x64 ...\n");
    const double fps = house_render_fps(opts->quick);
    char line[128];
    if (*house_only) {
      std::snprintf(line, sizeof(line),
                    *json ? "{\"house_render_64x64_fps\": %.1f}"
                          : "house render 64x64: %.0f frames/s (1 thread)",
                    fps);
      std::printf("%s\n", line);
      return;
    }
    opts->cli_path = self_executable();
    BenchReport r = run_bench(*opts);
    if (*json) {
      std::string s = bench_json(r);
      const size_t end = s.rfind('}');
      std::snprintf(line, sizeof(line), ", \"house_render_64x64_fps\": %.1f",
                    fps);
      if (end != std::string::npos) s.insert(end, line);
      std::printf("%s\n", s.c_str());
    } else {
      std::snprintf(line, sizeof(line),
                    "house render 64x64: %.0f frames/s (1 thread)", fps);
      std::printf("%s\n%s\n", bench_table(r).c_str(), line);
    }
  });
}

}  // namespace tarmac::cli
