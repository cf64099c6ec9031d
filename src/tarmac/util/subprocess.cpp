#include "tarmac/util/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace tarmac {

std::string self_executable() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

pid_t start_process(const std::string& exe,
                    const std::vector<std::string>& args, int out_fd,
                    int err_fd) {
  // argv is built before fork: only async-signal-safe calls are allowed in
  // the child of a multi-threaded parent.
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error("fork failed: " +
                             std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    if (out_fd >= 0) dup2(out_fd, STDOUT_FILENO);
    if (err_fd >= 0) dup2(err_fd, STDERR_FILENO);
    // The parent may ignore or catch these; the child starts with defaults.
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv(exe.c_str(), argv.data());
    std::perror("execv");
    _exit(127);
  }
  return pid;
}

void catch_interrupts(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool exited_ok(int status) {
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string describe_exit(int status) {
  if (WIFEXITED(status))
    return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const char* name = sigabbrev_np(WTERMSIG(status));
    return std::string("killed by signal ") +
           (name != nullptr ? std::string("SIG") + name
                            : std::to_string(WTERMSIG(status)));
  }
  return "status " + std::to_string(status);
}

int run_quietly(const std::string& exe, const std::vector<std::string>& args) {
  const int null_fd = open("/dev/null", O_WRONLY | O_CLOEXEC);
  const pid_t pid = start_process(exe, args, null_fd, null_fd);
  if (null_fd >= 0) close(null_fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace tarmac
