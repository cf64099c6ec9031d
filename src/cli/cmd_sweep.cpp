// `tarmac sweep --spec FILE`: runs a grid of configs x seeds as child `tarmac
// train` processes, up to `jobs` at a time, each in its own run directory.
// Finished runs (final_eval.json present) are skipped, interrupted ones resumed
// from their checkpoint, and runs another process holds (their directory is
// locked) are left to it; Ctrl-C is passed on to the children, which stop after
// their current update without damaging their last checkpoint.
#include <signal.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/validators.h"
#include "tarmac/util/dir_lock.h"
#include "tarmac/util/file_io.h"
#include "tarmac/util/params.h"
#include "tarmac/util/subprocess.h"

namespace tarmac::cli {
namespace {

std::atomic<bool> g_interrupted{false};
void on_sweep_signal(int) { g_interrupted.store(true); }

struct SweepRun {
  std::string dir;
  std::vector<std::string> args;  // arguments after `tarmac`
  std::string seed;
  size_t seed_index = 0;  // position of its seed in `seeds`
};

// `jobs_flag` > 0 replaces the spec's 'jobs' (which is then not checked).
std::vector<SweepRun> read_spec(const std::string& path, int jobs_flag,
                                int* jobs) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError("cannot read sweep spec '" + path + "': " + e.what());
  }
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "out" && key != "seeds" && key != "runs" && key != "jobs" &&
        key != "order") {
      throw InputError(path + ": unknown sweep key '" + key +
                       "' (known: out seeds runs jobs order)");
    }
  }
  if (!root["out"] || !root["runs"] || !root["seeds"]) {
    throw InputError(path + ": a sweep spec needs 'out', 'seeds' and 'runs'");
  }
  *jobs = root["jobs"] ? root["jobs"].as<int>() : 2;
  if (jobs_flag > 0) *jobs = jobs_flag;
  if (*jobs < 1) throw InputError(path + ": 'jobs' must be >= 1");
  const std::string order =
      root["order"] ? root["order"].as<std::string>() : "configs";
  if (order != "configs" && order != "seeds") {
    throw InputError(path + ": 'order' must be 'configs' (every seed of a " +
                     "config before the next config) or 'seeds' (every " +
                     "config of a seed before the next seed), not '" + order +
                     "'");
  }
  const std::string out = root["out"].as<std::string>();
  std::vector<SweepRun> runs;
  for (const auto& run : root["runs"]) {
    if (!run["name"] || !run["config"]) {
      throw InputError(path +
                       ": every entry of 'runs' needs 'name' and 'config'");
    }
    const std::string name = run["name"].as<std::string>();
    std::vector<std::string> overrides;
    if (run["overrides"]) {
      for (const auto& o : run["overrides"])
        overrides.push_back(o.as<std::string>());
    }
    size_t seed_index = 0;
    for (const auto& s : root["seeds"]) {
      SweepRun r;
      r.seed_index = seed_index++;
      r.seed = s.as<std::string>();
      r.dir = out + "/" + name + "/seed_" + r.seed;
      r.args = {"train",         "--config", run["config"].as<std::string>(),
                "--out",         r.dir,      "--quiet",
                "seed=" + r.seed};
      r.args.insert(r.args.end(), overrides.begin(), overrides.end());
      runs.push_back(r);
    }
  }
  if (order == "seeds") {
    std::stable_sort(runs.begin(), runs.end(),
                     [](const SweepRun& a, const SweepRun& b) {
                       return a.seed_index < b.seed_index;
                     });
  }
  return runs;
}

// The update of the last row of `dir`/metrics.csv (0 if there is none).
long last_logged_update(const std::string& dir) {
  std::FILE* f = std::fopen((dir + "/metrics.csv").c_str(), "r");
  if (f == nullptr) return 0;
  long update = 0;
  char line[8192];
  bool header = true;
  while (std::fgets(line, sizeof(line), f) != nullptr) {
    if (header) {
      header = false;
      continue;
    }
    update = std::strtol(line, nullptr, 10);
  }
  std::fclose(f);
  return update;
}

// One line per run: finished (with its final success rate), running (its
// directory is locked) or interrupted (with the last logged update), or not
// started; then the counts.
void print_status(const std::vector<SweepRun>& runs) {
  size_t finished = 0, running = 0, partial = 0;
  for (const SweepRun& r : runs) {
    std::string state = "not started";
    if (std::filesystem::exists(r.dir + "/final_eval.json")) {
      ++finished;
      state = "finished";
      const auto eval = nlohmann::json::parse(
          read_text_file(r.dir + "/final_eval.json"), nullptr, false);
      if (eval.is_object() && eval.contains("success_rate") &&
          eval["success_rate"].is_number()) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), ", success %.1f%%",
                      100.0 * eval["success_rate"].get<double>());
        state += buf;
      } else {
        state += " (final_eval.json unreadable)";
      }
    } else if (DirLock::held_elsewhere(r.dir)) {
      ++running;
      state = "running, update " + std::to_string(last_logged_update(r.dir));
    } else if (std::filesystem::exists(r.dir + "/checkpoint.pt")) {
      ++partial;
      long total = 0;
      try {
        const auto cfg = YAML::LoadFile(r.dir + "/config.yaml");
        total = cfg["train"]["updates"].as<long>();
      } catch (const YAML::Exception&) {
      }
      state =
          "interrupted, update " + std::to_string(last_logged_update(r.dir));
      if (total > 0) state += " of " + std::to_string(total);
    }
    std::printf("%-50s %s\n", r.dir.c_str(), state.c_str());
  }
  std::printf(
      "%zu finished, %zu running, %zu interrupted, %zu not started (of %zu)\n",
      finished, running, partial, runs.size() - finished - running - partial,
      runs.size());
}

// The runs of `runs` whose seed is in `only` (a subset of the spec's seeds, so
// that their run directories are the full sweep's); InputError names a seed
// the spec does not have.
std::vector<SweepRun> only_seeds(const std::vector<SweepRun>& runs,
                                 const std::vector<std::string>& only,
                                 const std::string& spec) {
  std::vector<SweepRun> kept;
  for (const std::string& seed : only) {
    if (std::none_of(runs.begin(), runs.end(),
                     [&](const SweepRun& r) { return r.seed == seed; })) {
      throw InputError("--seeds: seed " + seed + " is not in the 'seeds' of " +
                       spec);
    }
  }
  for (const SweepRun& r : runs) {
    if (std::find(only.begin(), only.end(), r.seed) != only.end())
      kept.push_back(r);
  }
  return kept;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Run configs x seeds, resumably, one run per job slot");
  auto spec = std::make_shared<std::string>();
  cmd->add_option(
         "--spec", *spec,
         "sweep spec (YAML: out, seeds, runs[name, config, overrides], jobs, "
         "order: configs|seeds)")
      ->required();
  auto jobs_flag = std::make_shared<int>(0);
  cmd->add_option("--jobs", *jobs_flag,
                  "runs at a time (default: the spec's 'jobs', else 2)")
      ->check(positive_int());
  auto threads_flag = std::make_shared<int>(0);
  cmd->add_option("--threads", *threads_flag,
                  "threads of each run (default: 1 when jobs > 1, else the "
                  "config's train.threads); results do not depend on it")
      ->check(positive_int());
  auto seeds = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--seeds", *seeds,
                  "only these of the spec's seeds, comma-separated (e.g. 4,5); "
                  "the run directories stay those of the whole sweep")
      ->delimiter(',');
  auto status = std::make_shared<bool>(false);
  cmd->add_flag("--status", *status,
                "print the state of every run and exit (starts nothing)");
  cmd->callback([=] {
    int jobs = 2;
    std::vector<SweepRun> runs = read_spec(*spec, *jobs_flag, &jobs);
    if (!seeds->empty()) runs = only_seeds(runs, *seeds, *spec);
    if (*status) {
      print_status(runs);
      return;
    }
    // Parallel runs already fill the cores.
    const int threads = *threads_flag > 0 ? *threads_flag : (jobs > 1 ? 1 : 0);
    const std::string exe = self_executable();
    catch_interrupts(on_sweep_signal);
    std::map<pid_t, size_t> running;
    size_t next = 0, done = 0, skipped = 0, failed = 0, elsewhere = 0;
    while (next < runs.size() || !running.empty()) {
      while (!g_interrupted && next < runs.size() &&
             static_cast<int>(running.size()) < jobs) {
        SweepRun& r = runs[next++];
        if (std::filesystem::exists(r.dir + "/final_eval.json")) {
          ++skipped;
          std::fprintf(stderr, "[sweep] %s: finished, skipped\n",
                       r.dir.c_str());
          continue;
        }
        // Another sweep (or a hand-started train) is on it: leave it to that
        // process, so that two sweeps of one spec share its runs.
        if (DirLock::held_elsewhere(r.dir)) {
          ++elsewhere;
          std::fprintf(stderr,
                       "[sweep] %s: running in another process, skipped\n",
                       r.dir.c_str());
          continue;
        }
        std::vector<std::string> args = r.args;
        if (std::filesystem::exists(r.dir + "/checkpoint.pt")) {
          args = {"train", "--out", r.dir, "--resume", "--quiet"};
          std::fprintf(stderr, "[sweep] %s: resuming\n", r.dir.c_str());
        } else {
          args.push_back(
              "--force");  // a run without checkpoint has nothing worth keeping
          std::fprintf(stderr, "[sweep] %s: starting\n", r.dir.c_str());
        }
        if (threads > 0)
          args.insert(args.end(), {"--threads", std::to_string(threads)});
        running[start_process(exe, args)] = next - 1;
      }
      if (running.empty()) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR) {
          for (const auto& kv : running) kill(kv.first, SIGINT);
          continue;
        }
        break;
      }
      const size_t index = running[pid];
      running.erase(pid);
      const bool ok = exited_ok(status);
      ok ? ++done : ++failed;
      std::fprintf(
          stderr, "[sweep] %s: %s\n", runs[index].dir.c_str(),
          ok ? "done" : "stopped or failed (run the sweep again to resume)");
    }
    std::fprintf(stderr,
                 "[sweep] %zu done, %zu skipped, %zu running in another "
                 "process, %zu stopped or failed, %zu not started\n",
                 done, skipped, elsewhere, failed, runs.size() - next);
    if (failed > 0 || g_interrupted)
      throw std::runtime_error("sweep incomplete");
  });
}

}  // namespace tarmac::cli
