// `tarmac launch --nproc N -- train ...`: runs N ranks of one distributed
// training run on this machine (like torchrun), as child `tarmac train`
// processes that meet at 127.0.0.1 on a free port. Their output is forwarded
// line by line with a "[rank R] " prefix; SIGINT and SIGTERM are passed on.
// When a rank fails, the others normally stop by themselves within the
// distributed timeout; whoever is still running after it is terminated.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "tarmac/train/distributed.h"
#include "tarmac/util/params.h"
#include "tarmac/util/subprocess.h"

namespace tarmac::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Grace between SIGTERM and SIGKILL for ranks left after the timeout.
constexpr std::chrono::seconds kKillGrace(5);

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(seconds));
}

std::atomic<int> g_signal{0};
void on_launch_signal(int sig) { g_signal.store(sig); }

// One output stream of one rank, cut into lines that get the rank's prefix.
struct Stream {
  int fd = -1;
  FILE* sink = nullptr;
  std::string prefix, pending;

  void emit(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), sink);
    std::fflush(sink);
  }
  // Reads what is available; returns false at end of file.
  bool pump() {
    char buf[4096];
    const ssize_t n = read(fd, buf, sizeof(buf));
    if (n < 0 && errno == EINTR) return true;
    if (n <= 0) {
      if (!pending.empty()) emit(prefix + pending + "\n");
      pending.clear();
      close(fd);
      fd = -1;
      return false;
    }
    pending.append(buf, static_cast<size_t>(n));
    size_t start = 0, end;
    while ((end = pending.find('\n', start)) != std::string::npos) {
      emit(prefix + pending.substr(start, end - start + 1));
      start = end + 1;
    }
    pending.erase(0, start);
    return true;
  }
};

// The value of option `name` in `args` ("--name V" or "--name=V"), or "".
std::string option_value(const std::vector<std::string>& args,
                         const std::string& name) {
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name && i + 1 < args.size()) return args[i + 1];
    if (args[i].rfind(name + "=", 0) == 0)
      return args[i].substr(name.size() + 1);
  }
  return "";
}

bool mentions(const std::vector<std::string>& args, const std::string& part) {
  for (const auto& a : args) {
    if (a.rfind(part, 0) == 0) return true;
  }
  return false;
}

// Forwards the ranks' output until all have exited and closed it, passes
// interrupt signals on, and terminates the ranks still running once the
// timeout has passed after a failure or an interrupt. Returns the waitpid()
// status of every rank that failed.
std::map<int, int> supervise(std::map<pid_t, int> running,
                             std::vector<Stream>& streams, double timeout_s,
                             bool* interrupted) {
  std::map<int, int> failed;  // rank -> waitpid status
  Clock::time_point deadline = Clock::time_point::max();
  bool terminated = false;
  auto open_streams = [&] {
    for (const auto& s : streams) {
      if (s.fd >= 0) return true;
    }
    return false;
  };
  while (!running.empty() || open_streams()) {
    std::vector<pollfd> fds;
    std::vector<Stream*> polled;
    for (auto& s : streams) {
      if (s.fd < 0) continue;
      fds.push_back({s.fd, POLLIN, 0});
      polled.push_back(&s);
    }
    if (!fds.empty()) {
      if (poll(fds.data(), fds.size(), 100) > 0) {
        for (size_t i = 0; i < fds.size(); ++i) {
          if (fds[i].revents != 0) polled[i]->pump();
        }
      }
    } else {
      usleep(100000);
    }
    if (const int sig = g_signal.exchange(0); sig != 0) {
      *interrupted = true;
      for (const auto& kv : running) kill(kv.first, sig);
      if (deadline == Clock::time_point::max()) deadline = after(timeout_s);
    }
    int status = 0;
    pid_t pid;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
      const int rank = running[pid];
      running.erase(pid);
      if (exited_ok(status)) continue;
      failed[rank] = status;
      if (deadline == Clock::time_point::max() && !running.empty()) {
        std::fprintf(stderr,
                     "[launch] rank %d failed (%s); the other ranks "
                     "stop within %g s\n",
                     rank, describe_exit(status).c_str(), timeout_s);
        // A little beyond the ranks' own timeout, so they can report first.
        deadline = after(timeout_s + 1);
      }
    }
    if (!running.empty() && Clock::now() > deadline) {
      const int sig = terminated ? SIGKILL : SIGTERM;
      for (const auto& kv : running) {
        std::fprintf(stderr, "[launch] rank %d still running; sending %s\n",
                     kv.second, terminated ? "SIGKILL" : "SIGTERM");
        kill(kv.first, sig);
      }
      terminated = true;
      deadline = Clock::now() + kKillGrace;
    }
  }
  return failed;
}

}  // namespace

void add_launch_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "launch", "Run N local ranks of a distributed `train` (like torchrun)");
  auto nproc = std::make_shared<int>(1);
  auto port = std::make_shared<int>(0);
  auto command = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--nproc", *nproc, "number of ranks to start")
      ->required()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--master-port", *port,
                  "port of rank 0's store on 127.0.0.1 (default: a free one)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("command", *command,
                  "after `--`: the train command, e.g. -- train --config FILE "
                  "--out DIR")
      ->required();
  cmd->callback([=] {
    std::vector<std::string> base = *command;
    if (base.empty() || base[0] != "train") {
      throw InputError(
          "launch runs `train`: tarmac launch --nproc N -- train --config "
          "FILE --out DIR");
    }
    for (const std::string own : {"--world-size", "--rank", "--master"}) {
      for (const auto& a : base) {
        if (a == own || a.rfind(own + "=", 0) == 0) {
          throw InputError("launch sets " + own +
                           " itself; drop it from the train command");
        }
      }
    }
    const std::string timeout_text = option_value(base, "--dist-timeout");
    double timeout_s = DistOptions().timeout_s;
    if (!timeout_text.empty()) {
      try {
        timeout_s = std::stod(timeout_text);
      } catch (const std::exception&) {
        throw InputError("--dist-timeout '" + timeout_text +
                         "' is not a number of seconds");
      }
    }
    // Ranks already fill the cores; results do not depend on the thread count.
    if (*nproc > 1 && !mentions(base, "--threads") &&
        !mentions(base, "train.threads=")) {
      base.insert(base.end(), {"--threads", "1"});
    }
    const std::string master =
        "127.0.0.1:" + std::to_string(*port > 0 ? *port : free_local_port());
    const std::string exe = self_executable();
    catch_interrupts(on_launch_signal);

    std::map<pid_t, int> running;  // pid -> rank
    std::vector<Stream> streams;
    for (int rank = 0; rank < *nproc; ++rank) {
      int out_pipe[2], err_pipe[2];
      if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0)
        throw std::runtime_error("pipe failed");
      std::vector<std::string> args = base;
      args.insert(args.end(), {"--world-size", std::to_string(*nproc), "--rank",
                               std::to_string(rank), "--master", master});
      running[start_process(exe, args, out_pipe[1], err_pipe[1])] = rank;
      close(out_pipe[1]);
      close(err_pipe[1]);
      const std::string prefix = "[rank " + std::to_string(rank) + "] ";
      streams.push_back({out_pipe[0], stdout, prefix, ""});
      streams.push_back({err_pipe[0], stderr, prefix, ""});
    }

    bool interrupted = false;
    const std::map<int, int> failed =
        supervise(std::move(running), streams, timeout_s, &interrupted);
    if (interrupted) {
      throw std::runtime_error(
          "interrupted; the ranks kept their last checkpoint (continue with "
          "--resume)");
    }
    if (!failed.empty()) {
      std::string text;
      for (const auto& kv : failed) {
        text += (text.empty() ? "" : ", ") + std::string("rank ") +
                std::to_string(kv.first) + " " + describe_exit(kv.second);
      }
      // Ranks that all refused their input make an input error.
      bool input_error = true;
      for (const auto& kv : failed) {
        input_error = input_error && WIFEXITED(kv.second) &&
                      WEXITSTATUS(kv.second) == 2 &&
                      failed.size() == static_cast<size_t>(*nproc);
      }
      if (input_error) throw InputError("launch failed: " + text);
      throw std::runtime_error("launch failed: " + text);
    }
  });
}

}  // namespace tarmac::cli
