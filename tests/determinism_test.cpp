// Reproducibility of training and evaluation on the tiny config: same seed,
// same metrics and weights; thread count and evaluation batching change
// nothing; a stopped and resumed run ends exactly like an uninterrupted one.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tarmac/eval/evaluate.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/config.h"
#include "tarmac/train/trainer.h"
#include "test_util.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

using testing_util::MakePolicy;
using testing_util::ReadFile;
using testing_util::SameParameters;
using testing_util::ScratchDir;
using testing_util::TinyConfig;

const std::vector<std::string> kTimingColumns = {
    "wall_time_s", "env_steps_per_s", "agent_steps_per_s"};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  return out;
}

// The rows of metrics.csv in `dir` without the timing columns, each as its text
// (the numbers as printed, so equality is exact). Fails the test if the file or
// a timing column is missing.
std::vector<std::string> deterministic_rows(const std::string& dir) {
  std::ifstream in(dir + "/metrics.csv");
  EXPECT_TRUE(in.good()) << "no metrics.csv in " << dir;
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  std::vector<bool> timing(header.size(), false);
  int found = 0;
  for (size_t i = 0; i < header.size(); ++i) {
    for (const auto& t : kTimingColumns) {
      if (header[i] == t) {
        timing[i] = true;
        ++found;
      }
    }
  }
  EXPECT_EQ(found, static_cast<int>(kTimingColumns.size()))
      << "header: " << line;
  std::vector<std::string> rows = {line};
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line, ',');
    EXPECT_EQ(fields.size(), header.size()) << line;
    std::string kept;
    for (size_t i = 0; i < fields.size() && i < header.size(); ++i) {
      if (!timing[i]) kept += fields[i] + ",";
    }
    rows.push_back(kept);
  }
  return rows;
}

// The lines of metrics.jsonl in `dir` without the timing keys.
std::vector<std::string> deterministic_json_rows(const std::string& dir) {
  std::ifstream in(dir + "/metrics.jsonl");
  EXPECT_TRUE(in.good()) << "no metrics.jsonl in " << dir;
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    for (const auto& t : kTimingColumns) {
      EXPECT_TRUE(j.contains(t)) << line;
      j.erase(t);
    }
    rows.push_back(j.dump());
  }
  return rows;
}

// The config stored in the checkpoint at `path`.
Config checkpoint_config(const std::string& path) {
  return Config::from_yaml(read_checkpoint_meta(path).config_yaml, path);
}

// The policy saved in the checkpoint at `path`, built from its stored config.
Policy checkpoint_policy(const std::string& path) {
  Policy policy = MakePolicy(checkpoint_config(path));
  load_checkpoint(path, policy, nullptr);
  return policy;
}

// Succeeds when the runs in `dir_a` and `dir_b` saved equal parameters.
::testing::AssertionResult same_parameters(const std::string& dir_a,
                                           const std::string& dir_b) {
  return SameParameters(checkpoint_policy(dir_a + "/checkpoint.pt"),
                        checkpoint_policy(dir_b + "/checkpoint.pt"));
}

void train(const Config& config, const std::string& dir) {
  Trainer trainer(config, dir, /*resume=*/false, /*progress=*/false);
  ASSERT_TRUE(trainer.run());
}

void resume(const std::string& dir) {
  Trainer trainer(Config(), dir, /*resume=*/true, /*progress=*/false);
  ASSERT_TRUE(trainer.run());
}

// Number of complete data lines (after the header) in a CSV file that may be
// being written.
int data_rows(const std::string& path) {
  const std::string text = ReadFile(path);
  const int lines =
      static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

// Expects the run in `b` to have ended exactly like the run in `a`.
void expect_same_run(const std::string& a, const std::string& b) {
  const std::vector<std::string> rows_a = deterministic_rows(a);
  EXPECT_EQ(rows_a, deterministic_rows(b));
  EXPECT_EQ(deterministic_json_rows(a), deterministic_json_rows(b));
  EXPECT_TRUE(same_parameters(a, b));
  ASSERT_TRUE(fs::exists(a + "/final_eval.json"));
  ASSERT_TRUE(fs::exists(b + "/final_eval.json"));
  EXPECT_EQ(ReadFile(a + "/final_eval.json"), ReadFile(b + "/final_eval.json"));
  const CheckpointMeta meta_a = read_checkpoint_meta(a + "/checkpoint.pt");
  const CheckpointMeta meta_b = read_checkpoint_meta(b + "/checkpoint.pt");
  EXPECT_EQ(meta_a.update, meta_b.update);
  EXPECT_EQ(meta_a.env_steps, meta_b.env_steps);
}

TEST(Determinism, SameSeedSameMetricsAndWeights) {
  ScratchDir dir;
  const Config config = TinyConfig();
  train(config, dir.Sub("a"));
  train(config, dir.Sub("b"));
  const std::vector<std::string> rows = deterministic_rows(dir.Sub("a"));
  EXPECT_EQ(rows.size(), 4u);  // header + updates 2, 4, 6
  expect_same_run(dir.Sub("a"), dir.Sub("b"));
  EXPECT_EQ(read_checkpoint_meta(dir.Sub("a") + "/checkpoint.pt").update, 6);
}

TEST(Determinism, DifferentSeedDifferentMetrics) {
  ScratchDir dir;
  train(TinyConfig(), dir.Sub("a"));
  train(TinyConfig({"seed=8"}), dir.Sub("b"));
  const std::vector<std::string> a = deterministic_rows(dir.Sub("a"));
  const std::vector<std::string> b = deterministic_rows(dir.Sub("b"));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0], b[0]);  // same columns
  for (size_t i = 1; i < a.size(); ++i) EXPECT_NE(a[i], b[i]) << "row " << i;
  EXPECT_FALSE(same_parameters(dir.Sub("a"), dir.Sub("b")));
}

TEST(Determinism, ThreadCountDoesNotChangeResults) {
  // Shorter than the other runs: two threads on a busy two-core machine are
  // slow.
  ScratchDir dir;
  const std::vector<std::string> common = {"train.updates=4",
                                           "eval.episodes=10"};
  std::vector<std::string> one = common, two = common;
  one.push_back("train.threads=1");
  two.push_back("train.threads=2");
  train(TinyConfig(one), dir.Sub("one"));
  train(TinyConfig(two), dir.Sub("two"));
  expect_same_run(dir.Sub("one"), dir.Sub("two"));
}

// IC3Net's LSTM (model.rnn=lstm) carries a memory cell through the rollout,
// blanked for cars entering a slot and detached at BPTT boundaries: its runs
// repeat exactly and do not depend on the thread count either.
TEST(Determinism, LstmRunsRepeatAndIgnoreThreads) {
  ScratchDir dir;
  const std::vector<std::string> common = {
      "model.rnn=lstm", "train.bptt=3", "train.updates=4", "eval.episodes=10"};
  std::vector<std::string> one = common, two = common;
  one.push_back("train.threads=1");
  two.push_back("train.threads=2");
  train(TinyConfig(one), dir.Sub("a"));
  train(TinyConfig(one), dir.Sub("b"));
  train(TinyConfig(two), dir.Sub("two"));
  expect_same_run(dir.Sub("a"), dir.Sub("b"));
  expect_same_run(dir.Sub("a"), dir.Sub("two"));
  // And it is another model than the GRU run of the same seed.
  train(TinyConfig({"train.bptt=3", "train.updates=4", "eval.episodes=10"}),
        dir.Sub("gru"));
  EXPECT_NE(deterministic_rows(dir.Sub("a")),
            deterministic_rows(dir.Sub("gru")));
}

// A run stopped through the stop flag (as on SIGINT) and resumed ends exactly
// like an uninterrupted run. The flag is raised by a watcher thread once the
// run has logged two rows; the point where the trainer notices it varies, but
// any point must give the same final result. Checkpoints come every 2 updates
// and rows every update, so the stopped run may have logged rows beyond its
// checkpoint, which the resumed run must replace.
TEST(Determinism, StoppedAndResumedRunMatchesUninterruptedRun) {
  ScratchDir dir;
  const Config config =
      TinyConfig({"train.updates=12", "train.log_interval=1",
                  "train.checkpoint_interval=2", "eval.episodes=10"});
  train(config, dir.Sub("a"));

  const std::string b = dir.Sub("b");
  bool stopped = false;
  // The watcher is nearly always in time; a run that finished before it reacted
  // is repeated.
  for (int attempt = 0; attempt < 5 && !stopped; ++attempt) {
    fs::remove_all(b);
    std::atomic<bool> stop{false};
    std::atomic<bool> finished{false};
    std::thread watcher([&] {
      while (!finished.load()) {
        if (data_rows(b + "/metrics.csv") >= 2) {
          stop.store(true);
          return;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
    bool completed = false;
    {
      Trainer trainer(config, b, /*resume=*/false, /*progress=*/false);
      completed = trainer.run(&stop);
    }
    finished.store(true);
    watcher.join();
    stopped = !completed;
    ::testing::Test::RecordProperty("attempts", attempt + 1);
  }
  ASSERT_TRUE(stopped)
      << "the run never stopped early; the test did not exercise resuming";
  EXPECT_FALSE(fs::exists(b + "/final_eval.json"));
  const int64_t stopped_at = read_checkpoint_meta(b + "/checkpoint.pt").update;
  EXPECT_GE(stopped_at, 2);
  EXPECT_LT(stopped_at, 12);
  ::testing::Test::RecordProperty("stopped_at_update",
                                  static_cast<int>(stopped_at));

  resume(b);
  expect_same_run(dir.Sub("a"), b);
}

// Deterministic variant of the test above: the run is cut at update 4 by
// running a 4-update config and then rewriting the checkpoint's stored config
// to the 6-update one, as if a 6-update run had been stopped there. A metrics
// row for update 5, logged after the checkpoint, is added to check that
// resuming replaces it.
TEST(Determinism, ResumeFromMidRunCheckpointMatchesUninterruptedRun) {
  ScratchDir dir;
  const std::vector<std::string> common = {"train.log_interval=1",
                                           "train.checkpoint_interval=2"};
  const Config full = TinyConfig(common);
  std::vector<std::string> cut_overrides = common;
  cut_overrides.push_back("train.updates=4");
  // The cut run must repeat the first 4 updates of the full one, so nothing may
  // depend on train.updates before the end (an annealed entropy coefficient
  // would).
  if (full.main().has("train.entropy_coef_final")) {
    ASSERT_LT(full.get_double("train.entropy_coef_final"), 0);
  }
  train(full, dir.Sub("a"));
  const std::string b = dir.Sub("b");
  train(TinyConfig(cut_overrides), b);

  const std::string ckpt = b + "/checkpoint.pt";
  CheckpointMeta meta = read_checkpoint_meta(ckpt);
  ASSERT_EQ(meta.update, 4);
  {
    Policy policy = MakePolicy(full);
    torch::optim::RMSprop optimizer(
        policy->parameters(),
        torch::optim::RMSpropOptions(full.get_double("train.lr"))
            .alpha(full.get_double("train.rmsprop_alpha"))
            .eps(full.get_double("train.rmsprop_eps")));
    load_checkpoint(ckpt, policy, &optimizer);
    meta.config_yaml = full.to_yaml();
    save_checkpoint(ckpt, policy, &optimizer, meta);
  }
  fs::remove(b + "/final_eval.json");
  // A stale row for update 5, in both logs.
  {
    std::vector<std::string> csv = split(ReadFile(b + "/metrics.csv"), '\n');
    std::vector<std::string> fields = split(csv.back(), ',');
    ASSERT_EQ(fields[0], "4");
    fields[0] = "5";
    std::ofstream out(b + "/metrics.csv", std::ios::app);
    for (size_t i = 0; i < fields.size(); ++i)
      out << (i ? "," : "") << fields[i];
    out << "\n";
    std::vector<std::string> jsonl =
        split(ReadFile(b + "/metrics.jsonl"), '\n');
    nlohmann::ordered_json row = nlohmann::ordered_json::parse(jsonl.back());
    row["update"] = 5;
    std::ofstream json_out(b + "/metrics.jsonl", std::ios::app);
    json_out << row.dump() << "\n";
  }
  ASSERT_EQ(data_rows(b + "/metrics.csv"), 5);
  // As if the first 4 updates had taken 1000 s of training.
  std::vector<std::string> csv = split(ReadFile(b + "/metrics.csv"), '\n');
  const std::vector<std::string> header = split(csv[0], ',');
  const size_t wall_col =
      std::find(header.begin(), header.end(), "wall_time_s") - header.begin();
  ASSERT_LT(wall_col, header.size());
  std::vector<std::string> row4 = split(csv[4], ',');
  ASSERT_EQ(row4[0], "4");
  row4[wall_col] = "1000";
  csv[4] = "";
  for (size_t i = 0; i < row4.size(); ++i) csv[4] += (i ? "," : "") + row4[i];
  {
    std::ofstream out(b + "/metrics.csv", std::ios::trunc);
    for (const std::string& line : csv) out << line << "\n";
  }

  resume(b);
  expect_same_run(dir.Sub("a"), b);
  EXPECT_EQ(data_rows(b + "/metrics.csv"), 6);
  // The resumed rows count the training time from the start of the run.
  csv = split(ReadFile(b + "/metrics.csv"), '\n');
  for (int update : {5, 6}) {
    const std::vector<std::string> row = split(csv[update], ',');
    ASSERT_EQ(row[0], std::to_string(update));
    EXPECT_GE(std::stod(row[wall_col]), 1000.0) << "update " << update;
  }
}

TEST(Determinism, ResumingACompletedRunChangesNothing) {
  ScratchDir dir;
  const std::string a = dir.Sub("a");
  train(TinyConfig(), a);
  const std::vector<std::string> rows = deterministic_rows(a);
  const std::string eval = ReadFile(a + "/final_eval.json");
  Trainer trainer(Config(), a, /*resume=*/true, /*progress=*/false);
  EXPECT_TRUE(trainer.run());
  EXPECT_EQ(deterministic_rows(a), rows);
  EXPECT_EQ(ReadFile(a + "/final_eval.json"), eval);
}

// Resumes the run in `dir` with train.updates changed to `updates`.
void resume_with_updates(const std::string& dir, int64_t updates) {
  RunOptions options;
  options.resume = true;
  options.progress = false;
  options.resume_updates = updates;
  Trainer trainer(Config(), dir, options);
  ASSERT_TRUE(trainer.run());
}

// A finished run extended to more updates ends exactly like a run configured
// with that many from the start, and the finished run's model and evaluation
// are kept under the update they belong to.
TEST(Determinism, ExtendedRunMatchesALongerRun) {
  ScratchDir dir;
  const Config config = TinyConfig({"eval.episodes=10"});
  Config longer = config;
  longer.set("train.updates", "10");
  train(longer, dir.Sub("a"));
  const std::string b = dir.Sub("b");
  train(config, b);  // 6 updates
  const std::string first_eval = ReadFile(b + "/final_eval.json");
  const std::string first_ckpt = ReadFile(b + "/checkpoint.pt");

  resume_with_updates(b, 10);
  expect_same_run(dir.Sub("a"), b);
  EXPECT_EQ(ReadFile(b + "/final_eval.update6.json"), first_eval);
  EXPECT_EQ(ReadFile(b + "/checkpoint.update6.pt"), first_ckpt);
  EXPECT_EQ(checkpoint_config(b + "/checkpoint.pt").get_int("train.updates"),
            10);
  EXPECT_EQ(Config::load(b + "/config.yaml").get_int("train.updates"), 10);

  // A fresh run in the directory removes what the extension kept.
  train(config, b);
  EXPECT_FALSE(fs::exists(b + "/final_eval.update6.json"));
  EXPECT_FALSE(fs::exists(b + "/checkpoint.update6.pt"));
}

// train.entropy_coef_updates gives the entropy schedule its own length: the
// coefficient falls linearly to train.entropy_coef_final at that update and
// stays there, whatever train.updates is.
TEST(Determinism, EntropyScheduleHasItsOwnHorizon) {
  ScratchDir dir;
  Trainer trainer(TinyConfig({"train.updates=10", "train.entropy_coef=0.01",
                              "train.entropy_coef_final=0",
                              "train.entropy_coef_updates=5"}),
                  dir.Sub("run"), /*resume=*/false, /*progress=*/false);
  EXPECT_DOUBLE_EQ(trainer.entropy_coef(0), 0.01);
  EXPECT_DOUBLE_EQ(trainer.entropy_coef(2), 0.005);
  EXPECT_DOUBLE_EQ(trainer.entropy_coef(4), 0.0);
  EXPECT_DOUBLE_EQ(trainer.entropy_coef(9), 0.0);
  Trainer whole_run(TinyConfig({"train.updates=11", "train.entropy_coef=0.01",
                                "train.entropy_coef_final=0"}),
                    dir.Sub("whole"), /*resume=*/false, /*progress=*/false);
  EXPECT_DOUBLE_EQ(whole_run.entropy_coef(5), 0.005);
}

// With its own horizon the entropy schedule does not depend on train.updates,
// so such a run may be extended, and it ends like a longer run.
TEST(Determinism, RunWithEntropyHorizonCanBeExtended) {
  ScratchDir dir;
  const Config config = TinyConfig(
      {"eval.episodes=10", "train.entropy_coef=0.05",
       "train.entropy_coef_final=0", "train.entropy_coef_updates=4"});
  Config longer = config;
  longer.set("train.updates", "10");
  train(longer, dir.Sub("a"));
  const std::string b = dir.Sub("b");
  train(config, b);  // 6 updates
  resume_with_updates(b, 10);
  expect_same_run(dir.Sub("a"), b);
}

// A run whose length is no multiple of the log interval ends on a short
// metrics row; extended, it still reaches the weights and evaluation of a run
// configured with the longer length.
TEST(Determinism, ExtendedRunOfOddLengthReachesTheSameWeights) {
  ScratchDir dir;
  train(TinyConfig({"eval.episodes=10", "train.updates=9"}), dir.Sub("a"));
  const std::string b = dir.Sub("b");
  train(TinyConfig({"eval.episodes=10", "train.updates=5"}), b);
  resume_with_updates(b, 9);
  EXPECT_TRUE(same_parameters(dir.Sub("a"), b));
  EXPECT_EQ(ReadFile(dir.Sub("a") + "/final_eval.json"),
            ReadFile(b + "/final_eval.json"));
  EXPECT_TRUE(fs::exists(b + "/checkpoint.update5.pt"));
}

// Refused extensions name the reason and leave the run as it was.
TEST(Determinism, ExtensionIsRefusedWhenItWouldChangeThePast) {
  ScratchDir dir;
  const std::string run = dir.Sub("run");
  train(TinyConfig({"eval.episodes=10", "train.lr_final=0.0001"}), run);
  const std::string eval = ReadFile(run + "/final_eval.json");
  const std::string config_text = ReadFile(run + "/config.yaml");
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { resume_with_updates(run, 10); },
      "train.lr_final is set, so its linear schedule is spread over "
      "train.updates"));
  const std::string entropy = dir.Sub("entropy");
  train(TinyConfig({"eval.episodes=10", "train.entropy_coef_final=0"}),
        entropy);
  EXPECT_TRUE(
      testing_util::ThrowsInputError([&] { resume_with_updates(entropy, 10); },
                                     "train.entropy_coef_final is set"));
  const std::string plain = dir.Sub("plain");
  train(TinyConfig({"eval.episodes=10"}), plain);
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { resume_with_updates(plain, 4); },
      "train.updates=4 is before update 6, which the checkpoint has already "
      "reached; give at least 6"));
  EXPECT_EQ(ReadFile(run + "/final_eval.json"), eval);
  EXPECT_EQ(ReadFile(run + "/config.yaml"), config_text);
  for (const std::string& d : {run, entropy, plain}) {
    EXPECT_FALSE(fs::exists(d + "/final_eval.update6.json"));
    EXPECT_FALSE(fs::exists(d + "/checkpoint.update6.pt"));
  }
}

// A new (non-resumed) run in the directory of an earlier one must not leave
// that run's checkpoint and final evaluation behind: a later --resume would
// continue the old run under the new run's metrics, and final_eval.json would
// describe the old run.
TEST(Determinism, FreshRunReplacesPreviousRun) {
  ScratchDir dir;
  const std::string run = dir.Sub("run");
  train(TinyConfig(), run);
  ASSERT_TRUE(fs::exists(run + "/checkpoint.pt"));
  const std::atomic<bool> stop{true};  // stopped before its first update
  Trainer trainer(TinyConfig({"seed=9"}), run, /*resume=*/false,
                  /*progress=*/false);
  EXPECT_FALSE(trainer.run(&stop));
  EXPECT_FALSE(fs::exists(run + "/final_eval.json"));
  EXPECT_FALSE(fs::exists(run + "/checkpoint.pt"));
}

// train.init_from starts a new run from a trained model's weights: with a
// learning rate of 0 nothing moves them, so the run ends on the source's
// weights and evaluation, which a run from fresh weights does not.
TEST(Determinism, InitFromStartsFromTheSourceWeights) {
  ScratchDir dir;
  const std::string source = dir.Sub("source");
  train(TinyConfig(), source);
  const std::string tuned = dir.Sub("tuned");
  train(TinyConfig({"train.lr=0", "seed=8", "train.updates=4",
                    "train.init_from=" + source + "/checkpoint.pt"}),
        tuned);
  EXPECT_TRUE(same_parameters(source, tuned));
  EXPECT_EQ(ReadFile(source + "/final_eval.json"),
            ReadFile(tuned + "/final_eval.json"));
  EXPECT_EQ(read_checkpoint_meta(tuned + "/checkpoint.pt").update, 4);
  const std::string fresh = dir.Sub("fresh");
  train(TinyConfig({"train.lr=0", "seed=8", "train.updates=4"}), fresh);
  EXPECT_FALSE(same_parameters(source, fresh));
  // Resuming the tuned run does not load the source again.
  resume(tuned);
  EXPECT_TRUE(same_parameters(source, tuned));
}

// A bad train.init_from is refused before the run's directory changes.
TEST(Determinism, InitFromErrorsNameTheProblemAndKeepTheRun) {
  ScratchDir dir;
  const std::string run = dir.Sub("run");
  train(TinyConfig(), run);
  const std::string ckpt = ReadFile(run + "/checkpoint.pt");
  const std::string eval = ReadFile(run + "/final_eval.json");
  auto start = [&](const std::vector<std::string>& overrides) {
    Trainer trainer(TinyConfig(overrides), run, /*resume=*/false,
                    /*progress=*/false);
  };
  EXPECT_TRUE(testing_util::Contains(
      testing_util::InputErrorMessage(
          [&] { start({"train.init_from=" + run + "/checkpoint.pt"}); }),
      "is this run's own checkpoint"));
  EXPECT_TRUE(testing_util::Contains(
      testing_util::InputErrorMessage(
          [&] { start({"train.init_from=" + dir.Sub("none") + "/x.pt"}); }),
      "x.pt' does not exist"));
  const std::string other = dir.Sub("other");
  train(TinyConfig({"model.hidden=24", "eval.episodes=0"}), other);
  EXPECT_TRUE(testing_util::Contains(
      testing_util::InputErrorMessage(
          [&] { start({"train.init_from=" + other + "/checkpoint.pt"}); }),
      "does not match the model of its config: parameter"));
  EXPECT_EQ(ReadFile(run + "/checkpoint.pt"), ckpt);
  EXPECT_EQ(ReadFile(run + "/final_eval.json"), eval);
}

class EvaluationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    train(TinyConfig({"eval.episodes=0"}), dir_.Sub("run"));
    const std::string path = dir_.Sub("run") + "/checkpoint.pt";
    config_ = checkpoint_config(path);
    policy_ = checkpoint_policy(path);
  }

  ScratchDir dir_;
  Config config_;
  Policy policy_{nullptr};
};

TEST_F(EvaluationTest, ResultsDoNotDependOnBatching) {
  for (bool greedy : {false, true}) {
    const EvalResult r7 = evaluate(policy_, config_, 20, 3, greedy, 7);
    const EvalResult r20 = evaluate(policy_, config_, 20, 3, greedy, 20);
    const EvalResult r1 = evaluate(policy_, config_, 20, 3, greedy, 1);
    EXPECT_EQ(r7.episodes, 20);
    EXPECT_EQ(r20.episodes, 20);
    EXPECT_EQ(eval_result_json(r7), eval_result_json(r20))
        << "greedy " << greedy;
    EXPECT_EQ(eval_result_json(r1), eval_result_json(r20))
        << "greedy " << greedy;
    EXPECT_EQ(r7.mean_reward, r20.mean_reward);
    EXPECT_EQ(r7.success_rate, r20.success_rate);
    EXPECT_EQ(r7.mean_episode_length, r20.mean_episode_length);
  }
}

TEST_F(EvaluationTest, SeedSelectsEpisodes) {
  const EvalResult a = evaluate(policy_, config_, 20, 3, false, 10);
  const EvalResult again = evaluate(policy_, config_, 20, 3, false, 10);
  const EvalResult other = evaluate(policy_, config_, 20, 4, false, 10);
  EXPECT_EQ(eval_result_json(a), eval_result_json(again));
  EXPECT_NE(eval_result_json(a), eval_result_json(other));
}

// evaluate() builds fresh environments and never calls set_epoch, so an
// arrival-rate curriculum stays at its starting rate p_arrive_min: a config
// with a curriculum is evaluated on far easier episodes than the same config
// without one (src/tarmac/eval/evaluate.cpp); see the report. Enable once
// evaluation runs at the curriculum's final rate.
TEST_F(EvaluationTest, CurriculumEvaluatesAtTargetArrivalRate) {
  const Config target = TinyConfig({"env.p_arrive=0.3"});
  const Config curriculum = TinyConfig(
      {"env.p_arrive=0.3", "env.p_arrive_min=0.05", "env.curr_end=10"});
  EXPECT_EQ(eval_result_json(evaluate(policy_, curriculum, 20, 3, false, 10)),
            eval_result_json(evaluate(policy_, target, 20, 3, false, 10)));
}

}  // namespace
}  // namespace tarmac
