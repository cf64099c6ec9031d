#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "tarmac/train/config.h"
#include "tarmac/train/trainer.h"

namespace tarmac::cli {
namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) { g_stop.store(true); }

}  // namespace

void add_train_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "train", "Train a policy; writes config, metrics, checkpoints");
  auto config_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  auto resume = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto force = std::make_shared<bool>(false);
  cmd->add_option("--config", *config_path, "YAML config file");
  cmd->add_option("--out", *out, "run directory")->required();
  cmd->add_option("overrides", *overrides,
                  "key=value overrides, e.g. model.comm=none");
  cmd->add_flag("--resume", *resume,
                "continue the run in --out from its last checkpoint");
  cmd->add_flag("--quiet", *quiet, "no progress output");
  cmd->add_flag("--force", *force, "replace a previous run in --out");
  cmd->callback([=] {
    Config config;
    if (*resume) {
      if (!config_path->empty() || !overrides->empty()) {
        throw InputError(
            "--resume takes the config stored in the checkpoint; drop --config "
            "and "
            "overrides");
      }
    } else {
      config = config_path->empty()
                   ? Config::from_yaml("", "defaults", *overrides)
                   : Config::load(*config_path, *overrides);
    }
    if (!*resume && !*force) {
      for (const char* file : {"checkpoint.pt", "metrics.csv"}) {
        if (std::filesystem::exists(*out + "/" + file)) {
          throw InputError(
              "'" + *out + "' already holds a run (" + file +
              "); continue it with --resume or replace it with --force");
        }
      }
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    Trainer trainer(config, *out, *resume, !*quiet);
    if (!trainer.run(&g_stop))
      throw std::runtime_error("interrupted; last checkpoint kept");
  });
}

}  // namespace tarmac::cli
