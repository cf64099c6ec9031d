// Helpers shared by the tarmac tests: paths of the repository, the CLI and the
// tiny config; scratch directories and whole-file I/O; string and InputError
// assertions; building and comparing policies; running the `tarmac` executable.
#ifndef TARMAC_TESTS_TEST_UTIL_H_
#define TARMAC_TESTS_TEST_UTIL_H_

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <ios>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "tarmac/util/params.h"

namespace tarmac::testing_util {

// The repository root; the CLI runs here, so that configs/... paths resolve.
inline constexpr char kSourceDir[] = TARMAC_SOURCE_DIR;

// The `tarmac` executable under test.
inline constexpr char kCliPath[] = TARMAC_CLI_PATH;

// The tiny test config relative to kSourceDir, as the CLI tests pass it.
inline constexpr char kTinyConfigRelativePath[] = "configs/test/tiny.yaml";

// The absolute path of the tiny test config.
inline std::string TinyConfigPath() {
  return std::string(kSourceDir) + "/" + kTinyConfigRelativePath;
}

// The tiny test config with `overrides` (key=value) applied.
inline Config TinyConfig(const std::vector<std::string>& overrides = {}) {
  return Config::load(TinyConfigPath(), overrides);
}

// Succeeds when `text` contains `part`; the failure message shows both.
inline ::testing::AssertionResult Contains(const std::string& text,
                                           const std::string& part) {
  if (text.find(part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\" does not contain \"" << part << "\"";
}

// The message of the InputError thrown by `fn`, or a marker when nothing (or
// something else) was thrown, so that a failing expectation shows what
// happened.
template <typename Fn>
std::string InputErrorMessage(Fn fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not an InputError: ") + e.what() + ">";
  }
  return "<no exception>";
}

// Succeeds only when `fn` throws an InputError whose message contains `part`
// (stricter than Contains(InputErrorMessage(fn), part), whose markers could
// contain `part`).
template <typename Fn>
::testing::AssertionResult ThrowsInputError(Fn fn, const std::string& part) {
  try {
    fn();
  } catch (const InputError& e) {
    return Contains(e.what(), part);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure()
           << "threw something other than an InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "threw no exception";
}

// A fresh directory for the current test, removed when it goes out of scope.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            (std::string("tarmac_") + info->test_suite_name() + "_" +
             info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  // A path inside the directory (nothing is created there).
  std::string Sub(const std::string& name) const {
    return (path_ / name).string();
  }
  // The directory itself.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The whole contents of the file at `path`, byte for byte ("" if unreadable).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Replaces the file at `path` with exactly `contents`.
inline void WriteFile(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
}

// A newly initialised policy for `config`'s environment and model settings.
inline Policy MakePolicy(const Config& config) {
  auto probe = make_env(config.env_name(), config.env(), 1);
  return Policy(config.policy_options(probe->spec()));
}

// Succeeds when both policies have the same parameter and buffer names with
// equal values.
inline ::testing::AssertionResult SameParameters(const Policy& a,
                                                 const Policy& b) {
  const auto pa = a->named_parameters();
  const auto pb = b->named_parameters();
  if (pa.size() != pb.size())
    return ::testing::AssertionFailure() << "parameter counts differ";
  for (const auto& p : pa) {
    const torch::Tensor* q = pb.find(p.key());
    if (q == nullptr)
      return ::testing::AssertionFailure() << "missing " << p.key();
    if (!p.value().sizes().equals(q->sizes()) || !torch::equal(p.value(), *q)) {
      return ::testing::AssertionFailure()
             << "parameter " << p.key() << " differs";
    }
  }
  const auto ba = a->named_buffers();
  const auto bb = b->named_buffers();
  for (const auto& p : ba) {
    const torch::Tensor* q = bb.find(p.key());
    if (q == nullptr || !torch::equal(p.value(), *q)) {
      return ::testing::AssertionFailure()
             << "buffer " << p.key() << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

// `s` in single quotes, safe to paste into a shell command.
inline std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// How a command exited and what it printed.
struct CommandResult {
  int exit_code = -1;  // -1 if the process did not exit normally
  std::string out;
  std::string err;
};

// Runs `tarmac ARGS` in kSourceDir, capturing stdout and stderr (the latter
// through a file in `scratch`); `env` goes before the program, e.g.
// "env -u VAR NAME=value".
inline CommandResult RunCli(const std::string& args, const ScratchDir& scratch,
                            const std::string& env = "") {
  static int calls = 0;
  const std::string err_path =
      scratch.Sub("stderr_" + std::to_string(calls++) + ".txt");
  const std::string command = "cd " + ShellQuote(kSourceDir) + " && " + env +
                              " " + ShellQuote(kCliPath) + " " + args + " 2>" +
                              ShellQuote(err_path);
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
  result.err = ReadFile(err_path);
  return result;
}

}  // namespace tarmac::testing_util

#endif  // TARMAC_TESTS_TEST_UTIL_H_
