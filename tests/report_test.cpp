// `tarmac report` and the aggregation behind it, on hand-made run directories
// whose final values and curves give hand-computable statistics.
#include "tarmac/eval/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tarmac/eval/report_output.h"
#include "tarmac/eval/run_data.h"
#include "test_util.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

using testing_util::CommandResult;
using testing_util::Contains;
using testing_util::ReadFile;
using testing_util::RunCli;
using testing_util::ScratchDir;
using testing_util::ShellQuote;
using testing_util::ThrowsInputError;
using testing_util::WriteFile;

// A fake run: its config values, its logged curve and, if finished, its final
// success rate.
struct FakeRun {
  int seed = 1;
  std::string comm = "tarmac";
  int rounds = 1;
  int value_dim = 32;
  std::vector<double> steps = {100, 200, 300};
  std::vector<double> success = {0.1, 0.5, 0.9};
  double wall_time_s = 10;
  std::optional<double> final_success;
};

// Writes `run` into `dir` as `tarmac train` would (config.yaml, metrics.csv,
// final_eval.json when finished).
void write_run(const std::string& dir, const FakeRun& run) {
  fs::create_directories(dir);
  WriteFile(dir + "/config.yaml",
            "seed: " + std::to_string(run.seed) +
                "\nenv:\n  name: "
                "traffic_junction\nmodel:\n  comm: " +
                run.comm + "\n  rounds: " + std::to_string(run.rounds) +
                "\n  value_dim: " + std::to_string(run.value_dim) + "\n");
  std::string csv = "update,env_steps,success_rate,mean_reward,wall_time_s\n";
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const double time = run.wall_time_s * (i + 1) / run.steps.size();
    csv += std::to_string(i + 1) + "," + std::to_string(run.steps[i]) + "," +
           std::to_string(run.success[i]) + ",-3.5," + std::to_string(time) +
           "\n";
  }
  WriteFile(dir + "/metrics.csv", csv);
  if (run.final_success) {
    WriteFile(dir + "/final_eval.json", "{\"episodes\":1000,\"success_rate\":" +
                                            std::to_string(*run.final_success) +
                                            ",\"mean_reward\":-2.5}");
  }
}

// Three finished seeds of "tarmac" (final success 0.9, 0.95, 1.0; wall times
// 10, 20, 30 s) and one of "none" (0.8), in the sweep layout; returns the
// run directories.
std::vector<std::string> write_sweep(const ScratchDir& scratch) {
  std::vector<std::string> dirs;
  const double finals[3] = {0.9, 0.95, 1.0};
  for (int s = 1; s <= 3; ++s) {
    FakeRun run;
    run.seed = s;
    run.final_success = finals[s - 1];
    run.wall_time_s = 10.0 * s;
    run.success = {0.1 * s, 0.2 * s, 0.3 * s};
    dirs.push_back(scratch.Sub("sweep/tarmac/seed_" + std::to_string(s)));
    write_run(dirs.back(), run);
  }
  FakeRun none;
  none.comm = "none";
  none.final_success = 0.8;
  dirs.push_back(scratch.Sub("sweep/none/seed_1"));
  write_run(dirs.back(), none);
  return dirs;
}

std::vector<RunData> load_all(const std::vector<std::string>& dirs) {
  std::vector<RunData> runs;
  for (const auto& dir : dirs) runs.push_back(load_run(dir));
  return runs;
}

// The width and height stored in a PNG file's IHDR chunk (0, 0 if absent).
std::pair<int, int> png_size(const std::string& path) {
  const std::string bytes = ReadFile(path);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](size_t at) {
    int v = 0;
    for (size_t i = 0; i < 4; ++i) {
      v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    }
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(Report, DefaultGroupNameUsesTheSweepLayout) {
  EXPECT_EQ(default_group_name("runs/tj_easy/tarmac1/seed_3"), "tarmac1");
  EXPECT_EQ(default_group_name("runs/tj_easy/tarmac1/seed_3/"), "tarmac1");
  EXPECT_EQ(default_group_name("runs/tj_easy_none"), "tj_easy_none");
  EXPECT_EQ(default_group_name("runs/seed_x"), "seed_x");
}

// A log whose clock restarted at a resume (wall_time_s 10, 20, then 5, 15)
// took 20 + 15 s; a continuous one, its last value.
TEST(Report, TrainingTimeAddsTheSegmentsOfARestartedClock) {
  ScratchDir scratch;
  const std::string dir = scratch.Sub("run");
  fs::create_directories(dir);
  WriteFile(
      dir + "/metrics.csv",
      "update,env_steps,wall_time_s\n1,10,10\n2,20,20\n3,30,5\n4,40,15\n");
  EXPECT_DOUBLE_EQ(load_run(dir).training_time_s(), 35.0);
  WriteFile(dir + "/metrics.csv",
            "update,env_steps,wall_time_s\n1,10,10\n2,20,20\n3,30,25\n");
  EXPECT_DOUBLE_EQ(load_run(dir).training_time_s(), 25.0);
  WriteFile(dir + "/metrics.csv", "update,env_steps\n1,10\n");
  EXPECT_TRUE(std::isnan(load_run(dir).training_time_s()));
}

TEST(Report, GroupsSeedsAndComputesTheStatistics) {
  ScratchDir scratch;
  const Report report = build_report(load_all(write_sweep(scratch)), {});
  ASSERT_EQ(report.groups.size(), 2u);
  EXPECT_TRUE(report.warnings.empty());
  const GroupReport& g = report.groups[0];
  EXPECT_EQ(g.name, "tarmac");
  ASSERT_EQ(g.runs.size(), 3u);
  EXPECT_EQ(g.runs[1].seed, "2");
  EXPECT_DOUBLE_EQ(g.runs[1].value, 0.95);
  EXPECT_NEAR(g.mean, 0.95, 1e-12);
  // Deviations -0.05, 0, 0.05: sample sd 0.05, SE 0.05 / sqrt(3).
  EXPECT_NEAR(g.standard_error, 0.05 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(g.iqm, 0.95, 1e-12);  // n = 3 trims nothing
  EXPECT_GE(g.iqm_ci.low, 0.9);
  EXPECT_LE(g.iqm_ci.low, 0.95);
  EXPECT_GE(g.iqm_ci.high, 0.95);
  EXPECT_LE(g.iqm_ci.high, 1.0);
  EXPECT_LT(g.iqm_ci.low, g.iqm_ci.high);
  EXPECT_DOUBLE_EQ(g.mean_env_steps, 300);
  EXPECT_NEAR(g.mean_wall_time_s, 20, 1e-9);
  EXPECT_EQ(g.config.at("model.comm"), "tarmac");
  EXPECT_EQ(g.config.count("seed"), 0u);  // differs between the runs
  const GroupReport& none = report.groups[1];
  EXPECT_EQ(none.name, "none");
  EXPECT_EQ(none.runs.size(), 1u);
  EXPECT_DOUBLE_EQ(none.mean, 0.8);
  EXPECT_TRUE(std::isnan(none.standard_error));  // undefined for one seed
  EXPECT_TRUE(std::isnan(none.iqm_ci.low));
}

TEST(Report, CurveIsTheMeanOverSeedsWithAStandardErrorBand) {
  ScratchDir scratch;
  const Report report = build_report(load_all(write_sweep(scratch)), {});
  const Curve& c = report.groups[0].curve;
  EXPECT_EQ(c.runs, 3);
  EXPECT_EQ(c.band, "mean +- SE");
  EXPECT_EQ(c.x, (std::vector<double>{100, 200, 300}));
  // At step 200 the seeds logged 0.2, 0.4, 0.6: mean 0.4, SE 0.2 / sqrt(3).
  EXPECT_NEAR(c.mean[1], 0.4, 1e-9);
  EXPECT_NEAR(c.high[1] - c.mean[1], 0.2 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(c.mean[1] - c.low[1], 0.2 / std::sqrt(3.0), 1e-9);
  const Curve& single = report.groups[1].curve;
  EXPECT_EQ(single.band, "none");
  EXPECT_EQ(single.mean, (std::vector<double>{0.1, 0.5, 0.9}));
}

// The learning curve of one group of two finished seeds logged at
// (steps_a, success_a) and (steps_b, success_b).
Curve CurveOfTwoSeeds(const std::vector<double>& steps_a,
                      const std::vector<double>& success_a,
                      const std::vector<double>& steps_b,
                      const std::vector<double>& success_b) {
  ScratchDir scratch;
  FakeRun a, b;
  a.steps = steps_a;
  a.success = success_a;
  a.final_success = 0.5;
  b.steps = steps_b;
  b.success = success_b;
  b.final_success = 0.6;
  write_run(scratch.Sub("r/seed_1"), a);
  write_run(scratch.Sub("r/seed_2"), b);
  return build_report(
             load_all({scratch.Sub("r/seed_1"), scratch.Sub("r/seed_2")}), {})
      .groups.at(0)
      .curve;
}

TEST(Report, CurvesOfSeedsLoggedAtDifferentStepsAreInterpolated) {
  const Curve c = CurveOfTwoSeeds({100, 200, 300, 400}, {0.0, 0.2, 0.4, 0.9},
                                  {150, 300}, {0.1, 0.4});
  EXPECT_EQ(c.band, "min-max");
  // Steps 100 and 400 are left out: only the first seed covers them, and a
  // mean over one seed there would make the line jump.
  EXPECT_EQ(c.x, (std::vector<double>{150, 200, 300}));
  EXPECT_NEAR(c.mean[0], 0.1, 1e-9);  // a interpolated: 0.1; b: 0.1
  EXPECT_NEAR(c.mean[1], 0.2, 1e-9);  // a: 0.2; b: 0.1 + 50/150 * 0.3
  EXPECT_NEAR(c.low[2], 0.4, 1e-9);
  EXPECT_NEAR(c.high[2], 0.4, 1e-9);
}

TEST(Report, CurvesOfSeedsWithNoCommonStepsShowEachWhereItHasData) {
  const Curve c =
      CurveOfTwoSeeds({100, 200}, {0.0, 0.2}, {300, 400}, {0.4, 0.6});
  EXPECT_EQ(c.x, (std::vector<double>{100, 200, 300, 400}));
  EXPECT_NEAR(c.mean[1], 0.2, 1e-9);
  EXPECT_NEAR(c.mean[2], 0.4, 1e-9);
}

TEST(Report, UnfinishedRunIsWarnedAboutAndLeftOut) {
  ScratchDir scratch;
  std::vector<std::string> dirs = write_sweep(scratch);
  FakeRun unfinished;
  unfinished.seed = 4;
  unfinished.steps = {100, 200};
  unfinished.success = {0.9, 0.9};
  dirs.push_back(scratch.Sub("sweep/tarmac/seed_4"));
  write_run(dirs.back(), unfinished);
  const std::vector<RunData> runs = load_all(dirs);

  const Report report = build_report(runs, {});
  const GroupReport& g = report.groups.at(0);
  EXPECT_EQ(g.runs.size(), 3u);
  EXPECT_NEAR(g.mean, 0.95, 1e-12);
  EXPECT_EQ(g.unfinished, std::vector<std::string>{dirs.back()});
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_TRUE(Contains(report.warnings[0], "seed_4"));
  EXPECT_TRUE(Contains(report.warnings[0], "unfinished"));
  EXPECT_EQ(g.curve.runs, 3);
  EXPECT_NEAR(g.curve.mean[0], 0.2, 1e-9);

  ReportOptions options;
  options.include_unfinished = true;
  const Report with_unfinished = build_report(runs, options);
  const GroupReport& with = with_unfinished.groups.at(0);
  EXPECT_EQ(with.runs.size(), 3u);  // still not in the final statistics
  EXPECT_EQ(with.curve.runs, 4);
  EXPECT_NEAR(with.curve.mean[0], (0.1 + 0.2 + 0.3 + 0.9) / 4, 1e-9);
  EXPECT_NEAR(with.curve.mean[2], 0.6, 1e-9);  // seed 4 stopped at step 200
}

TEST(Report, UnknownMetricNamesTheAvailableOnes) {
  ScratchDir scratch;
  ReportOptions options;
  options.metric = "sucess_rate";
  const std::vector<RunData> runs = load_all(write_sweep(scratch));
  EXPECT_TRUE(ThrowsInputError([&] { build_report(runs, options); },
                               "no metric 'sucess_rate' (available: episodes, "
                               "mean_reward, success_rate)"));
  options.metric = "success_rate";
  options.curve_metric = "entropy";
  EXPECT_TRUE(ThrowsInputError([&] { build_report(runs, options); },
                               "metrics.csv has no column 'entropy'"));
}

TEST(Report, GroupsByConfigValues) {
  ScratchDir scratch;
  std::vector<std::string> dirs;
  for (int rounds : {1, 2}) {
    for (int seed : {1, 2}) {
      FakeRun run;
      run.seed = seed;
      run.rounds = rounds;
      run.final_success = 0.5 + 0.1 * rounds + 0.01 * seed;
      dirs.push_back(scratch.Sub("run_r" + std::to_string(rounds) + "_s" +
                                 std::to_string(seed)));
      write_run(dirs.back(), run);
    }
  }
  ReportOptions options;
  options.group_by = {"model.comm", "model.rounds"};
  const Report report = build_report(load_all(dirs), options);
  ASSERT_EQ(report.groups.size(), 2u);
  EXPECT_EQ(report.groups[0].name, "comm=tarmac, rounds=1");
  EXPECT_EQ(report.groups[1].name, "comm=tarmac, rounds=2");
  EXPECT_NEAR(report.groups[1].mean, 0.715, 1e-12);
  // A key the runs' config.yaml lacks (an option added later) has its default.
  options.group_by = {"model.rounds", "model.round_timing"};
  EXPECT_EQ(build_report(load_all(dirs), options).groups[0].name,
            "rounds=1, round_timing=next_step");
  options.group_by = {"model.missing"};
  EXPECT_TRUE(ThrowsInputError([&] { build_report(load_all(dirs), options); },
                               "config.yaml has no key 'model.missing'"));
}

TEST(Report, MarkdownShowsPercentAndThePaperColumn) {
  ScratchDir scratch;
  const std::string paper_path = scratch.Sub("paper.yaml");
  WriteFile(paper_path, "tarmac: 99.9\nnot_a_group: 50\n");
  ReportOptions options;
  options.paper = read_paper_file(paper_path);
  const Report report = build_report(load_all(write_sweep(scratch)), options);
  const std::string md = report_markdown(report);
  EXPECT_TRUE(Contains(md, "| tarmac | 3 | 95.0 ± 2.9 | 95.0 ["));
  EXPECT_TRUE(
      Contains(md, "s1: 90.0, s2: 95.0, s3: 100.0 | 300 | 20 s | 99.9 |"));
  EXPECT_TRUE(Contains(md, "| none | 1 | 80.0 | 80.0 | s1: 80.0 |"));
  EXPECT_TRUE(Contains(md, "paper (%)"));
  // An entry of another setting is expected in a shared paper file.
  EXPECT_FALSE(Contains(md, "not_a_group"));
  WriteFile(paper_path, "not_a_group: 50\nother: 1\n");
  options.paper = read_paper_file(paper_path);
  EXPECT_TRUE(Contains(
      report_markdown(build_report(load_all(write_sweep(scratch)), options)),
      "no paper number matches a group (paper file: not_a_group, other)"));
  WriteFile(paper_path, "tarmac: high\n");
  EXPECT_TRUE(ThrowsInputError([&] { read_paper_file(paper_path); },
                               paper_path + ": the value of 'tarmac'"));
}

TEST(Report, CommandWritesTheReportFiles) {
  ScratchDir scratch;
  const std::vector<std::string> dirs = write_sweep(scratch);
  FakeRun unfinished;
  unfinished.seed = 9;
  write_run(scratch.Sub("sweep/tarmac/seed_9"), unfinished);
  const std::string out = scratch.Sub("report");
  std::string args = "report";
  for (const auto& dir : dirs) args += " " + ShellQuote(dir);
  args += " " + ShellQuote(scratch.Sub("sweep/tarmac/seed_9"));
  args += " --out " + ShellQuote(out) + " --width 640 --height 480";
  const CommandResult r = RunCli(args, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "warning: "));
  EXPECT_TRUE(Contains(r.err, "seed_9: unfinished"));
  EXPECT_TRUE(Contains(r.out, "| tarmac | 3 (+1 unfinished) |"));
  EXPECT_EQ(png_size(out + "/curves.png"), std::make_pair(640, 480));
  EXPECT_FALSE(fs::exists(out + "/xy.png"));
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/report.json"));
  EXPECT_EQ(j["metric"], "success_rate");
  ASSERT_EQ(j["groups"].size(), 2u);
  const nlohmann::json& g = j["groups"][0];
  EXPECT_EQ(g["name"], "tarmac");
  EXPECT_EQ(g["n"], 3);
  EXPECT_NEAR(g["mean"].get<double>(), 0.95, 1e-12);
  EXPECT_NEAR(g["standard_error"].get<double>(), 0.05 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(g["iqm"].get<double>(), 0.95, 1e-12);
  EXPECT_EQ(g["runs"][2]["value"], 1.0);
  EXPECT_EQ(g["unfinished"].size(), 1u);
  EXPECT_TRUE(g["paper"].is_null());
  EXPECT_EQ(j["warnings"].size(), 1u);
  EXPECT_TRUE(Contains(ReadFile(out + "/report.md"), "| tarmac | 3 (+1"));
}

TEST(Report, CommandDrawsTheXyPlot) {
  ScratchDir scratch;
  std::string args = "report";
  for (int rounds : {1, 2}) {
    for (int dim : {1, 4, 16, 64}) {
      FakeRun run;
      run.rounds = rounds;
      run.value_dim = dim;
      run.final_success = 0.6 + 0.05 * rounds + 0.002 * dim;
      const std::string dir = scratch.Sub("r" + std::to_string(rounds) + "_v" +
                                          std::to_string(dim));
      write_run(dir, run);
      args += " " + ShellQuote(dir);
    }
  }
  const std::string out = scratch.Sub("report");
  const CommandResult r = RunCli(
      args + " --out " + ShellQuote(out) +
          " --xy-plot model.value_dim,model.rounds --width 800 --height 600",
      scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(png_size(out + "/xy.png"), std::make_pair(800, 600));
  // Grouped by directory, every group is one point; grouped by rounds alone,
  // a group mixes value_dim values.
  const CommandResult mixed = RunCli(
      args + " --out " + ShellQuote(out) +
          " --group-by model.rounds --xy-plot model.value_dim,model.rounds",
      scratch);
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_TRUE(Contains(mixed.err, "no common 'model.value_dim'"));
}

TEST(Report, CommandErrorsNameTheFile) {
  ScratchDir scratch;
  const std::string out = " --out " + ShellQuote(scratch.Sub("report"));
  const std::string missing = scratch.Sub("nothing_here");
  CommandResult r = RunCli("report " + ShellQuote(missing) + out, scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "error: run directory '" + missing + "'"));

  const std::string empty = scratch.Sub("empty_dir");
  fs::create_directories(empty);
  r = RunCli("report " + ShellQuote(empty) + out, scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, empty + "' is not a run directory"));

  FakeRun run;
  run.final_success = 0.9;
  const std::string bad_csv = scratch.Sub("bad_csv");
  write_run(bad_csv, run);
  WriteFile(bad_csv + "/metrics.csv",
            "update,env_steps,success_rate\n1,100,0.5\n2,200,oops\n");
  r = RunCli("report " + ShellQuote(bad_csv) + out, scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, bad_csv + "/metrics.csv:3: column "
                                        "'success_rate' is not a number"));

  const std::string bad_json = scratch.Sub("bad_json");
  write_run(bad_json, run);
  WriteFile(bad_json + "/final_eval.json", "{\"episodes\": 10,");
  r = RunCli("report " + ShellQuote(bad_json) + out, scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(
      Contains(r.err, bad_json + "/final_eval.json: not a JSON object"));

  r = RunCli("report " + ShellQuote(bad_json) + out + " --xy-plot only_one",
             scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--xy-plot takes two config keys"));
}

}  // namespace
}  // namespace tarmac
