// End-to-end runs of the `tarmac` executable on the tiny config: exit codes,
// output files, the JSON printed by `eval`, and error messages that name the
// offending key or file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarmac/util/dir_lock.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

using tarmac::testing_util::CommandResult;
using tarmac::testing_util::Contains;
using tarmac::testing_util::kTinyConfigRelativePath;
using tarmac::testing_util::ReadFile;
using tarmac::testing_util::RunCli;
using tarmac::testing_util::ScratchDir;
using tarmac::testing_util::ShellQuote;
using tarmac::testing_util::WriteFile;

// Arguments that train the tiny config into `dir`, before any options.
std::string train_tiny_args(const std::string& dir) {
  return std::string("train --config ") + kTinyConfigRelativePath + " --out " +
         ShellQuote(dir);
}

// Arguments that evaluate the checkpoint in the run directory `dir`.
std::string eval_args(const std::string& dir, int episodes, int seed) {
  return "eval --checkpoint " + ShellQuote(dir + "/checkpoint.pt") +
         " --episodes " + std::to_string(episodes) + " --seed " +
         std::to_string(seed);
}

// Trains the tiny config into `dir`; fails the test if training fails.
void train_tiny(const std::string& dir, const ScratchDir& scratch) {
  const CommandResult r = RunCli(train_tiny_args(dir) + " --quiet", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// Parses stdout that must be exactly one JSON object on one line.
nlohmann::json parse_single_object(const std::string& out) {
  EXPECT_FALSE(out.empty());
  EXPECT_EQ(out.find('\n'), out.size() - 1) << "expected one line: " << out;
  nlohmann::json j =
      nlohmann::json::parse(out, nullptr, /*allow_exceptions=*/false);
  EXPECT_TRUE(j.is_object()) << out;
  return j;
}

TEST(Cli, TrainWritesRunFiles) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  const CommandResult r = RunCli(train_tiny_args(dir) + " --quiet", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("[train]"), std::string::npos)
      << "--quiet printed progress: " << r.err;
  for (const char* name : {"config.yaml", "metrics.csv", "metrics.jsonl",
                           "checkpoint.pt", "final_eval.json"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + name)) << name;
  }
  EXPECT_TRUE(Contains(ReadFile(dir + "/config.yaml"), "hidden: 16"));
  const std::string csv = ReadFile(dir + "/metrics.csv");
  EXPECT_EQ(csv.rfind("update,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4)
      << csv;  // header + updates 2, 4, 6
  const nlohmann::json eval =
      nlohmann::json::parse(ReadFile(dir + "/final_eval.json"));
  EXPECT_EQ(eval["episodes"], 20);
}

TEST(Cli, TrainPrintsProgressWithoutQuiet) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  const CommandResult r =
      RunCli(train_tiny_args(dir) + " eval.episodes=0", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "[train] update 6/6"));
  EXPECT_FALSE(
      fs::exists(dir + "/final_eval.json"));  // eval.episodes=0 skips it
}

TEST(Cli, EvalPrintsOneJsonObject) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  train_tiny(dir, scratch);
  const std::string json_args = eval_args(dir, 20, 3) + " --json";
  const CommandResult first = RunCli(json_args, scratch);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const nlohmann::json j = parse_single_object(first.out);
  ASSERT_TRUE(j.is_object());
  for (const char* key :
       {"success_rate", "mean_reward", "mean_episode_length", "episodes"}) {
    EXPECT_TRUE(j.contains(key)) << key << " missing in " << first.out;
  }
  EXPECT_EQ(j["episodes"], 20);
  EXPECT_GE(j["success_rate"].get<double>(), 0.0);
  EXPECT_LE(j["success_rate"].get<double>(), 1.0);
  EXPECT_GT(j["mean_episode_length"].get<double>(), 0.0);

  const CommandResult second = RunCli(json_args, scratch);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(second.out, first.out);
  // The seed is passed through (so the equality above is not trivial).
  const CommandResult other_seed =
      RunCli(eval_args(dir, 20, 4) + " --json", scratch);
  ASSERT_EQ(other_seed.exit_code, 0) << other_seed.err;
  EXPECT_NE(other_seed.out, first.out);
}

TEST(Cli, EvalPrintsTable) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  train_tiny(dir, scratch);
  const CommandResult r = RunCli(eval_args(dir, 5, 3), scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "success_rate"));
  EXPECT_TRUE(Contains(r.out, "episodes             5"));

  // The tiny policy communicates, so silencing it changes the evaluation.
  const CommandResult base = RunCli(eval_args(dir, 20, 3) + " --json", scratch);
  const CommandResult zero =
      RunCli(eval_args(dir, 20, 3) + " --json --ablate-messages zero", scratch);
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  const nlohmann::json j = parse_single_object(zero.out);
  EXPECT_EQ(j["message_ablation"], "zero");
  EXPECT_NE(j["mean_reward"], parse_single_object(base.out)["mean_reward"]);
  const CommandResult bad =
      RunCli(eval_args(dir, 5, 3) + " --ablate-messages mute", scratch);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_TRUE(Contains(bad.err, "--ablate-messages")) << bad.err;
}

TEST(Cli, TrainUnknownKeyFailsBeforeTraining) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  const CommandResult r =
      RunCli(train_tiny_args(dir) + " --quiet train.bogus=1", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "train.bogus"));
  EXPECT_FALSE(fs::exists(dir + "/checkpoint.pt"));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Cli, TrainMissingConfigNamesPath) {
  ScratchDir scratch;
  const CommandResult r =
      RunCli("train --config configs/test/no_such.yaml --out " +
                 ShellQuote(scratch.Sub("run")) + " --quiet",
             scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "configs/test/no_such.yaml"));
}

TEST(Cli, EvalMissingCheckpointNamesPath) {
  ScratchDir scratch;
  const CommandResult r =
      RunCli("eval --checkpoint /nonexistent.pt --json", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "/nonexistent.pt"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, EvalCorruptCheckpointNamesPath) {
  ScratchDir scratch;
  const std::string path = scratch.Sub("corrupt.pt");
  WriteFile(path, "this is not a checkpoint");
  const CommandResult r =
      RunCli("eval --checkpoint " + ShellQuote(path), scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.exit_code, -1) << "crashed instead of exiting";
  EXPECT_TRUE(Contains(r.err, path));
  // The reason, without LibTorch's C++ backtrace.
  EXPECT_FALSE(Contains(r.err, "Exception raised from")) << r.err;
}

TEST(Cli, EvalZeroEpisodesSaysWhatIsExpected) {
  ScratchDir scratch;
  const CommandResult r = RunCli(
      "eval --checkpoint models/tj_easy_tarmac.pt --episodes 0", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "--episodes")) << r.err;
  EXPECT_TRUE(Contains(r.err, "must be a positive integer, got 0")) << r.err;
}

TEST(Cli, ResumeWithoutCheckpointNamesCheckpoint) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("empty_run");
  fs::create_directories(dir);
  const CommandResult r =
      RunCli("train --out " + ShellQuote(dir) + " --resume --quiet", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, dir + "/checkpoint.pt"));
}

TEST(Cli, ResumeRejectsConfigAndOverrides) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  const CommandResult r =
      RunCli(train_tiny_args(dir) + " --resume --quiet", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "--resume"));
}

// `--resume train.updates=N` extends a run; any other override is refused.
TEST(Cli, ResumeAcceptsOnlyTrainUpdates) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  train_tiny(dir, scratch);
  const std::string resume = "train --out " + ShellQuote(dir) + " --resume ";
  CommandResult r = RunCli(resume + "model.comm=none --quiet", scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err,
                       "drop the override 'model.comm=none' (only "
                       "train.updates=N may be given"));
  r = RunCli(resume + "train.updates=zero --quiet", scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "train.updates")) << r.err;
  r = RunCli(resume + "train.updates=8 --quiet", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(ReadFile(dir + "/metrics.csv"), "\n8,"));
  EXPECT_TRUE(fs::exists(dir + "/final_eval.update6.json"));
}

TEST(Cli, InfoPrintsBlas) {
  ScratchDir scratch;
  const CommandResult r = RunCli("info", scratch);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "BLAS"));
  EXPECT_TRUE(Contains(r.out, "traffic_junction"));
}

TEST(Cli, NoSubcommandFails) {
  ScratchDir scratch;
  const CommandResult r = RunCli("", scratch);
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace

namespace tarmac {
namespace {

using tarmac::testing_util::CommandResult;
using tarmac::testing_util::ReadFile;
using tarmac::testing_util::RunCli;
using tarmac::testing_util::ScratchDir;

// A second `train` into a run directory must not destroy the first run by
// accident.
TEST(Cli, TrainRefusesToReplaceARunWithoutForce) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  const std::string args =
      "train --config configs/test/tiny.yaml --quiet --out '" + dir + "'";
  ASSERT_EQ(RunCli(args, scratch).exit_code, 0);
  const std::string before = ReadFile(dir + "/metrics.csv");
  const CommandResult again = RunCli(args + " seed=99", scratch);
  EXPECT_NE(again.exit_code, 0);
  EXPECT_NE(again.err.find("already holds a run"), std::string::npos)
      << again.err;
  EXPECT_EQ(ReadFile(dir + "/metrics.csv"), before);
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint.pt"));
  const CommandResult forced = RunCli(args + " seed=99 --force", scratch);
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(ReadFile(dir + "/metrics.csv"), before);
}

}  // namespace
}  // namespace tarmac

namespace tarmac {
namespace {

// A sweep spec writing to `out`: `head` (jobs, order, seeds lines) and one run
// of the tiny config per name in `names`, each with `overrides`.
std::string tiny_sweep_spec(const std::string& out, const std::string& head,
                            const std::vector<std::string>& names,
                            const std::string& overrides) {
  std::string spec = "out: " + out + "\n" + head + "runs:\n";
  for (const auto& name : names) {
    spec += "  - name: " + name + "\n    config: configs/test/tiny.yaml\n" +
            "    overrides: [" + overrides + "]\n";
  }
  return spec;
}

// A sweep runs every config x seed, skips finished runs and resumes the others.
TEST(Cli, SweepRunsSkipsAndResumes) {
  testing_util::ScratchDir scratch;
  const std::string out = scratch.Sub("sweep");
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(spec, tiny_sweep_spec(out, "jobs: 2\nseeds: [1, 2]\n",
                                                {"tiny"}, "eval.episodes=4"));
  const testing_util::CommandResult first =
      testing_util::RunCli("sweep --spec '" + spec + "'", scratch);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  for (const char* seed : {"seed_1", "seed_2"}) {
    EXPECT_TRUE(
        std::filesystem::exists(out + "/tiny/" + seed + "/final_eval.json"))
        << seed;
  }
  EXPECT_NE(
      testing_util::ReadFile(out + "/tiny/seed_2/config.yaml").find("seed: 2"),
      std::string::npos);
  std::filesystem::remove(out + "/tiny/seed_1/final_eval.json");
  const testing_util::CommandResult second =
      testing_util::RunCli("sweep --spec '" + spec + "'", scratch);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.err.find("seed_1: resuming"), std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find("seed_2: finished, skipped"), std::string::npos)
      << second.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/tiny/seed_1/final_eval.json"));
}

TEST(Cli, SweepOrderBySeedsRunsEveryConfigOfASeedFirst) {
  testing_util::ScratchDir scratch;
  const std::string out = scratch.Sub("sweep");
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(
      spec, tiny_sweep_spec(out, "jobs: 1\norder: seeds\nseeds: [1, 2]\n",
                            {"a", "b"}, "eval.episodes=2, train.updates=1"));
  const testing_util::CommandResult r =
      testing_util::RunCli("sweep --spec '" + spec + "'", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const size_t a2 = r.err.find("a/seed_2: starting");
  const size_t b1 = r.err.find("b/seed_1: starting");
  ASSERT_NE(a2, std::string::npos) << r.err;
  ASSERT_NE(b1, std::string::npos) << r.err;
  EXPECT_LT(b1, a2) << r.err;
}

// --seeds runs a subset of the spec's seeds into the whole sweep's directories.
TEST(Cli, SweepSeedsFlagRunsOnlyThoseSeeds) {
  testing_util::ScratchDir scratch;
  const std::string out = scratch.Sub("sweep");
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(
      spec, tiny_sweep_spec(out, "jobs: 1\nseeds: [1, 2, 3]\n", {"a"},
                            "eval.episodes=2, train.updates=1"));
  const testing_util::CommandResult r =
      testing_util::RunCli("sweep --spec '" + spec + "' --seeds 3,2", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/a/seed_1"));
  EXPECT_TRUE(std::filesystem::exists(out + "/a/seed_2/final_eval.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/a/seed_3/final_eval.json"));
  const testing_util::CommandResult status = testing_util::RunCli(
      "sweep --spec '" + spec + "' --seeds 1 --status", scratch);
  ASSERT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("a/seed_1"), std::string::npos) << status.out;
  EXPECT_EQ(status.out.find("a/seed_2"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("(of 1)"), std::string::npos) << status.out;
}

TEST(Cli, SweepSeedsFlagRejectsASeedNotInTheSpec) {
  testing_util::ScratchDir scratch;
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(
      spec, tiny_sweep_spec(scratch.Sub("sweep"), "seeds: [1, 2]\n", {"a"},
                            "eval.episodes=2"));
  const testing_util::CommandResult r = testing_util::RunCli(
      "sweep --spec '" + spec + "' --seeds 2,7 --status", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("seed 7 is not in the 'seeds'"), std::string::npos)
      << r.err;
}

TEST(Cli, SweepRejectsBadOrder) {
  testing_util::ScratchDir scratch;
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(spec,
                          "out: x\nseeds: [1]\nruns: []\norder: random\n");
  const testing_util::CommandResult r =
      testing_util::RunCli("sweep --spec '" + spec + "'", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("random"), std::string::npos) << r.err;
}

TEST(Cli, SweepRejectsUnknownSpecKey) {
  testing_util::ScratchDir scratch;
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(spec, "out: x\nseeds: [1]\nruns: []\nparallel: 3\n");
  const testing_util::CommandResult r =
      testing_util::RunCli("sweep --spec '" + spec + "'", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("parallel"), std::string::npos) << r.err;
}

// --jobs overrides the spec's job count; --threads reaches every run.
TEST(Cli, SweepJobsAndThreadsFlags) {
  testing_util::ScratchDir scratch;
  const std::string out = scratch.Sub("sweep");
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(spec,
                          tiny_sweep_spec(out, "jobs: 0\nseeds: [1]\n", {"a"},
                                          "eval.episodes=2, train.updates=1"));
  // The spec alone is refused (jobs 0); the flag replaces it.
  EXPECT_NE(
      testing_util::RunCli("sweep --spec '" + spec + "'", scratch).exit_code,
      0);
  const testing_util::CommandResult r = testing_util::RunCli(
      "sweep --spec '" + spec + "' --jobs 1 --threads 1", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/a/seed_1/final_eval.json"));
  // --status starts nothing and names each run's state.
  testing_util::WriteFile(spec,
                          tiny_sweep_spec(out, "seeds: [1, 2]\n", {"a"},
                                          "eval.episodes=2, train.updates=1"));
  const testing_util::CommandResult st =
      testing_util::RunCli("sweep --spec '" + spec + "' --status", scratch);
  ASSERT_EQ(st.exit_code, 0) << st.err;
  EXPECT_NE(st.out.find("a/seed_1"), std::string::npos) << st.out;
  EXPECT_NE(st.out.find("finished, success"), std::string::npos) << st.out;
  EXPECT_NE(
      st.out.find("1 finished, 0 running, 0 interrupted, 1 not started (of 2)"),
      std::string::npos)
      << st.out;
  EXPECT_FALSE(std::filesystem::exists(out + "/a/seed_2"));
  EXPECT_NE(
      testing_util::RunCli("sweep --spec '" + spec + "' --jobs 0", scratch)
          .exit_code,
      0);
}

// Two sweeps of one spec share it: a run whose directory another process
// holds is skipped, not started a second time, and the sweep still succeeds.
TEST(Cli, SweepLeavesRunsLockedByAnotherProcessToIt) {
  testing_util::ScratchDir scratch;
  const std::string out = scratch.Sub("sweep");
  const std::string spec = scratch.Sub("spec.yaml");
  testing_util::WriteFile(
      spec, tiny_sweep_spec(out, "jobs: 1\nseeds: [1, 2]\n", {"a"},
                            "eval.episodes=2, train.updates=1"));
  {
    DirLock held(out + "/a/seed_1");
    const testing_util::CommandResult r =
        testing_util::RunCli("sweep --spec '" + spec + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("a/seed_1: running in another process, skipped"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("1 running in another process"), std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out + "/a/seed_1/metrics.csv"));
    EXPECT_TRUE(std::filesystem::exists(out + "/a/seed_2/final_eval.json"));
  }
  const testing_util::CommandResult after =
      testing_util::RunCli("sweep --spec '" + spec + "'", scratch);
  ASSERT_EQ(after.exit_code, 0) << after.err;
  EXPECT_NE(after.err.find("a/seed_1: starting"), std::string::npos)
      << after.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/a/seed_1/final_eval.json"));
}

// A run directory held by another process is refused before anything in it
// is touched, also with --force.
TEST(Cli, TrainRefusesARunDirectoryInUse) {
  testing_util::ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  const testing_util::CommandResult first = testing_util::RunCli(
      "train --config configs/test/tiny.yaml --out '" + dir +
          "' --quiet train.updates=1 eval.episodes=2",
      scratch);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string before = testing_util::ReadFile(dir + "/metrics.csv");
  {
    DirLock held(dir);
    const testing_util::CommandResult r = testing_util::RunCli(
        "train --config configs/test/tiny.yaml --out '" + dir +
            "' --quiet --force train.updates=1 eval.episodes=2",
        scratch);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("in use by another process"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(dir), std::string::npos) << r.err;
    EXPECT_EQ(testing_util::ReadFile(dir + "/metrics.csv"), before);
    EXPECT_THROW(DirLock again(dir), InputError);
    EXPECT_TRUE(DirLock::held_elsewhere(dir));
  }
  EXPECT_FALSE(DirLock::held_elsewhere(dir));
  EXPECT_FALSE(DirLock::held_elsewhere(scratch.Sub("no_such_run")));
  // Released: the run can be resumed or replaced again.
  const testing_util::CommandResult after = testing_util::RunCli(
      "train --config configs/test/tiny.yaml --out '" + dir +
          "' --quiet --force train.updates=1 eval.episodes=2",
      scratch);
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

}  // namespace
}  // namespace tarmac

TEST(Cli, PpPlanPrintsTheProvenPlanAsJson) {
  // Hand-worked in pp_plan_test.cpp: on a 2x2 grid the two predators meet
  // on one prey cell, then walk round to the other: 1 + 3 over 2 cells.
  ScratchDir scratch;
  const CommandResult r = RunCli(
      "pp-plan --dim 2 --predators 2 --start 0,3 --exact 1000 --json", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["exact_plan"]["expected_steps"].get<double>(), 2.0);
  EXPECT_TRUE(j["exact_plan"]["optimal"].get<bool>());
  EXPECT_EQ(j["exact_plan"]["cells"].size(), 4u);
  // Every start of a 2x2 grid with one predator: sweeps of 1 + 2 + 3.
  const CommandResult all =
      RunCli("pp-plan --dim 2 --predators 1 --exact 1000 --json", scratch);
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const auto a = nlohmann::json::parse(all.out);
  EXPECT_EQ(a["start_sets"].get<int>(), 4);
  EXPECT_EQ(a["start_classes"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(a["best_mean_steps"].get<double>(), 2.0);
  EXPECT_EQ(a["proven_start_sets"].get<int>(), 4);
}

TEST(Cli, PpPlanRefusesBadStarts) {
  ScratchDir scratch;
  const CommandResult twice = RunCli("pp-plan --start 0,0,1", scratch);
  EXPECT_NE(twice.exit_code, 0);
  EXPECT_TRUE(Contains(twice.err, "start cell 0 is given twice")) << twice.err;
  const CommandResult count = RunCli("pp-plan --start 0,1", scratch);
  EXPECT_NE(count.exit_code, 0);
  EXPECT_TRUE(Contains(count.err, "2 cells for 3 predators")) << count.err;
  EXPECT_TRUE(count.out.empty()) << count.out;
}
