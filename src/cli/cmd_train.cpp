#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/validators.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/config.h"
#include "tarmac/train/distributed.h"
#include "tarmac/train/trainer.h"
#include "tarmac/util/dir_lock.h"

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
  auto threads = std::make_shared<int>(0);
  auto dist = std::make_shared<DistOptions>();
  cmd->add_option("--config", *config_path, "YAML config file");
  cmd->add_option("--out", *out, "run directory (written by rank 0 only)")
      ->required();
  cmd->add_option("overrides", *overrides,
                  "key=value overrides, e.g. model.comm=none");
  cmd->add_flag("--resume", *resume,
                "continue the run in --out from its last checkpoint (with "
                "train.updates=N: extend it to N updates)");
  cmd->add_flag("--quiet", *quiet, "no progress output");
  cmd->add_flag("--force", *force, "replace a previous run in --out");
  cmd->add_option("--threads", *threads,
                  "shard workers of this process, also with --resume "
                  "(default: train.threads; results do not depend on it)")
      ->check(positive_int());
  cmd->add_option("--world-size", dist->world_size,
                  "number of cooperating processes (ranks)")
      ->check(positive_int());
  cmd->add_option("--rank", dist->rank, "this process's rank, 0..world-1")
      ->check(non_negative_int());
  cmd->add_option("--master", dist->master,
                  "HOST:PORT where rank 0 serves the rendezvous store")
      ->capture_default_str();
  cmd->add_option("--dist-host", dist->bind_host,
                  "address this rank's Gloo traffic uses (default: the local "
                  "address of the route to the master)");
  cmd->add_option("--dist-timeout", dist->timeout_s,
                  "seconds to wait for a peer before stopping with an error")
      ->capture_default_str()
      ->check(CLI::Range(3.0, 86400.0));
  cmd->callback([=] {
    const bool root = dist->rank == 0;
    const std::string ckpt = *out + "/checkpoint.pt";
    Config config;
    int64_t resume_updates = 0;
    if (*resume) {
      // The one key a resumed run may change: train.updates, to extend it.
      const std::string updates_key = "train.updates=";
      const bool only_updates = overrides->size() == 1 &&
                                overrides->front().rfind(updates_key, 0) == 0;
      if (!config_path->empty()) {
        throw InputError(
            "--resume takes the config stored in the checkpoint; drop "
            "--config");
      }
      if (!overrides->empty() && !only_updates) {
        std::string rejected = overrides->back();  // a repeated key
        for (const auto& o : *overrides) {
          if (o.rfind(updates_key, 0) != 0) {
            rejected = o;
            break;
          }
        }
        throw InputError(
            "--resume takes the config stored in the checkpoint; "
            "drop the override '" +
            rejected +
            "' (only train.updates=N may be given, to extend "
            "the run)");
      }
      if (only_updates) {
        // Parsed and range-checked like any override of the key.
        resume_updates = Config::from_yaml("", "--resume", *overrides)
                             .get_int("train.updates");
      }
      // Ranks other than 0 need no checkpoint, but check the split against
      // one when it is there, so that all ranks refuse a bad split at once.
      if (root || std::filesystem::exists(ckpt)) {
        Trainer::check_split(
            Config::from_yaml(read_checkpoint_meta(ckpt).config_yaml, ckpt),
            dist->world_size);
      }
    } else {
      config = config_path->empty()
                   ? Config::from_yaml("", "defaults", *overrides)
                   : Config::load(*config_path, *overrides);
      Trainer::check_split(config, dist->world_size);
    }
    // Held until the process ends; before --force can replace anything.
    std::unique_ptr<DirLock> lock;
    if (root) lock = std::make_unique<DirLock>(*out);
    if (root && !*resume && !*force) {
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
    RunOptions options;
    options.resume = *resume;
    options.resume_updates = resume_updates;
    options.progress = !*quiet;
    options.threads = *threads;
    options.comm = std::make_shared<Communicator>(*dist);
    Trainer trainer(config, *out, options);
    if (!trainer.run(&g_stop))
      throw std::runtime_error("interrupted; last checkpoint kept");
  });
}

}  // namespace tarmac::cli
