// `tarmac replay --checkpoint F --episodes N --seed S --out DIR`: records
// evaluation episodes as replay files DIR/episode_XXXX.jsonl
// (docs/replay_format.md).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/validators.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/eval/replay.h"
#include "tarmac/eval/replay_recorder.h"
#include "tarmac/train/config.h"
#include "tarmac/util/params.h"
#include "tarmac/util/system_info.h"

namespace tarmac::cli {
namespace {

namespace fs = std::filesystem;

// Creates `dir`; replays already there are refused, or removed with `force`,
// so that a directory never mixes two recordings.
void prepare_out_dir(const std::string& dir, bool force) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("cannot create replay directory '" + dir + "'");
  }
  std::vector<std::string> existing;
  try {
    existing = list_replay_files(dir);
  } catch (const InputError&) {
    return;  // none there
  }
  if (!force) {
    throw InputError("'" + dir + "' already holds " +
                     std::to_string(existing.size()) +
                     " replay files; use --force to replace them");
  }
  for (const std::string& f : existing) fs::remove(f);
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay", "Record evaluation episodes as replay files (JSON lines)");
  auto ckpt = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<ReplayRecordOptions>();
  auto seed = std::make_shared<int64_t>(12345);
  auto force = std::make_shared<bool>(false);
  cmd->add_option("--checkpoint", *ckpt, "checkpoint file (carries its config)")
      ->required();
  cmd->add_option("--out", *out, "directory for episode_XXXX.jsonl")
      ->required();
  cmd->add_option("--episodes", options->episodes, "number of episodes")
      ->check(positive_int())
      ->capture_default_str();
  cmd->add_option("--seed", *seed,
                  "evaluation seed: episode k is `tarmac eval` episode k")
      ->check(non_negative_int())
      ->capture_default_str();
  cmd->add_flag("--greedy", options->greedy,
                "take the most likely action instead of sampling");
  cmd->add_option("--num-envs", options->num_envs,
                  "episodes stepped together (results do not depend on it)")
      ->check(positive_int())
      ->capture_default_str();
  cmd->add_flag("--force", *force, "replace replay files already in --out");
  cmd->callback([=] {
    set_compute_threads(1);
    Config config;
    Policy policy = load_checkpoint_policy(*ckpt, &config);
    prepare_out_dir(*out, *force);
    options->seed = static_cast<uint64_t>(*seed);
    options->checkpoint = *ckpt;
    int successes = 0, with_success = 0;
    double reward = 0;
    record_replays(policy, config, *options, [&](const Replay& replay) {
      write_replay_file(
          (fs::path(*out) / replay_file_name(replay.header.episode)).string(),
          replay);
      reward += replay.footer.total_reward;
      if (replay.footer.success) {
        ++with_success;
        successes += *replay.footer.success ? 1 : 0;
      }
    });
    std::printf("episodes %d", options->episodes);
    if (with_success > 0) {
      std::printf("  success_rate %.4f",
                  static_cast<double>(successes) / with_success);
    }
    std::printf("  mean_reward %.4f\n", reward / options->episodes);
    std::fprintf(stderr, "[replay] wrote %d replay files to %s\n",
                 options->episodes, out->c_str());
  });
}

}  // namespace tarmac::cli
