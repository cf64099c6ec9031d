// End-to-end runs of the `tarmac` executable on the tiny config: exit codes,
// output files, the JSON printed by `eval`, and error messages that name the
// offending key or file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kCli = TARMAC_CLI_PATH;
const std::string kSourceDir = TARMAC_SOURCE_DIR;

::testing::AssertionResult Contains(const std::string& text,
                                    const std::string& part) {
  if (text.find(part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\" does not contain \"" << part << "\"";
}

// A fresh directory for the current test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(::testing::TempDir()) /
            (std::string("tarmac_") + info->test_suite_name() + "_" +
             info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string sub(const std::string& name) const {
    return (path_ / name).string();
  }

 private:
  fs::path path_;
};

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CommandResult {
  int exit_code = -1;  // -1 if the process did not exit normally
  std::string out;
  std::string err;
};

// Runs `tarmac ARGS` from the repository root (so that configs/... paths
// resolve), capturing stdout and stderr; `scratch` holds the stderr file.
CommandResult run_cli(const std::string& args, const ScratchDir& scratch) {
  static int calls = 0;
  const std::string err_path =
      scratch.sub("stderr_" + std::to_string(calls++) + ".txt");
  const std::string command = "cd " + quote(kSourceDir) + " && " + quote(kCli) +
                              " " + args + " 2>" + quote(err_path);
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "popen failed for: " << command;
    return result;
  }
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), pipe)) > 0)
    result.out.append(buf, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = read_text(err_path);
  return result;
}

// Trains the tiny config into `dir`; fails the test if training fails.
void train_tiny(const std::string& dir, const ScratchDir& scratch) {
  const CommandResult r = run_cli(
      "train --config configs/test/tiny.yaml --out " + quote(dir) + " --quiet",
      scratch);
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
  const std::string dir = scratch.sub("run");
  const CommandResult r = run_cli(
      "train --config configs/test/tiny.yaml --out " + quote(dir) + " --quiet",
      scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("[train]"), std::string::npos)
      << "--quiet printed progress: " << r.err;
  for (const char* name : {"config.yaml", "metrics.csv", "metrics.jsonl",
                           "checkpoint.pt", "final_eval.json"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + name)) << name;
  }
  EXPECT_TRUE(Contains(read_text(dir + "/config.yaml"), "hidden: 16"));
  const std::string csv = read_text(dir + "/metrics.csv");
  EXPECT_EQ(csv.rfind("update,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4)
      << csv;  // header + updates 2, 4, 6
  const nlohmann::json eval =
      nlohmann::json::parse(read_text(dir + "/final_eval.json"));
  EXPECT_EQ(eval["episodes"], 20);
}

TEST(Cli, TrainPrintsProgressWithoutQuiet) {
  ScratchDir scratch;
  const CommandResult r =
      run_cli("train --config configs/test/tiny.yaml --out " +
                  quote(scratch.sub("run")) + " eval.episodes=0",
              scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "[train] update 6/6"));
  EXPECT_FALSE(fs::exists(scratch.sub("run") +
                          "/final_eval.json"));  // eval.episodes=0 skips it
}

TEST(Cli, EvalPrintsOneJsonObject) {
  ScratchDir scratch;
  const std::string dir = scratch.sub("run");
  train_tiny(dir, scratch);
  const std::string eval_args = "eval --checkpoint " +
                                quote(dir + "/checkpoint.pt") +
                                " --episodes 20 --seed 3 --json";
  const CommandResult first = run_cli(eval_args, scratch);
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

  const CommandResult second = run_cli(eval_args, scratch);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(second.out, first.out);
  // The seed is passed through (so the equality above is not trivial).
  const CommandResult other_seed =
      run_cli("eval --checkpoint " + quote(dir + "/checkpoint.pt") +
                  " --episodes 20 --seed 4 --json",
              scratch);
  ASSERT_EQ(other_seed.exit_code, 0) << other_seed.err;
  EXPECT_NE(other_seed.out, first.out);
}

TEST(Cli, EvalPrintsTable) {
  ScratchDir scratch;
  const std::string dir = scratch.sub("run");
  train_tiny(dir, scratch);
  const CommandResult r =
      run_cli("eval --checkpoint " + quote(dir + "/checkpoint.pt") +
                  " --episodes 5 --seed 3",
              scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "success_rate"));
  EXPECT_TRUE(Contains(r.out, "episodes             5"));
}

TEST(Cli, TrainUnknownKeyFailsBeforeTraining) {
  ScratchDir scratch;
  const std::string dir = scratch.sub("run");
  const CommandResult r =
      run_cli("train --config configs/test/tiny.yaml --out " + quote(dir) +
                  " --quiet train.bogus=1",
              scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "train.bogus"));
  EXPECT_FALSE(fs::exists(dir + "/checkpoint.pt"));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Cli, TrainMissingConfigNamesPath) {
  ScratchDir scratch;
  const CommandResult r =
      run_cli("train --config configs/test/no_such.yaml --out " +
                  quote(scratch.sub("run")) + " --quiet",
              scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "configs/test/no_such.yaml"));
}

TEST(Cli, EvalMissingCheckpointNamesPath) {
  ScratchDir scratch;
  const CommandResult r =
      run_cli("eval --checkpoint /nonexistent.pt --json", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "/nonexistent.pt"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, EvalCorruptCheckpointNamesPath) {
  ScratchDir scratch;
  const std::string path = scratch.sub("corrupt.pt");
  {
    std::ofstream out(path, std::ios::binary);
    out << "this is not a checkpoint";
  }
  const CommandResult r = run_cli("eval --checkpoint " + quote(path), scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.exit_code, -1) << "crashed instead of exiting";
  EXPECT_TRUE(Contains(r.err, path));
}

TEST(Cli, ResumeWithoutCheckpointNamesCheckpoint) {
  ScratchDir scratch;
  const std::string dir = scratch.sub("empty_run");
  fs::create_directories(dir);
  const CommandResult r =
      run_cli("train --out " + quote(dir) + " --resume --quiet", scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, dir + "/checkpoint.pt"));
}

TEST(Cli, ResumeRejectsConfigAndOverrides) {
  ScratchDir scratch;
  const std::string dir = scratch.sub("run");
  const CommandResult r =
      run_cli("train --config configs/test/tiny.yaml --out " + quote(dir) +
                  " --resume --quiet",
              scratch);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, "--resume"));
}

TEST(Cli, InfoPrintsBlas) {
  ScratchDir scratch;
  const CommandResult r = run_cli("info", scratch);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "BLAS"));
  EXPECT_TRUE(Contains(r.out, "traffic_junction"));
}

TEST(Cli, NoSubcommandFails) {
  ScratchDir scratch;
  const CommandResult r = run_cli("", scratch);
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace
