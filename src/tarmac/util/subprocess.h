// Child processes of the `tarmac` executable (sweeps, local distributed ranks,
// benchmarks): starting them, relaying interrupt signals and reading how they
// ended. POSIX only.
#ifndef TARMAC_UTIL_SUBPROCESS_H_
#define TARMAC_UTIL_SUBPROCESS_H_

#include <sys/types.h>

#include <string>
#include <vector>

namespace tarmac {

// The absolute path of the running executable (/proc/self/exe).
std::string self_executable();

// Starts `exe` with arguments `args` (argv[1...]) and returns its pid. The
// child's stdout and stderr go to `out_fd` and `err_fd` when they are >= 0,
// else to this process's. Descriptors meant for this process only should be
// close-on-exec.
pid_t start_process(const std::string& exe,
                    const std::vector<std::string>& args, int out_fd = -1,
                    int err_fd = -1);

// Installs `handler` for SIGINT and SIGTERM without SA_RESTART, so that a
// blocking waitpid() or poll() returns with EINTR and the caller can pass the
// signal on to its children.
void catch_interrupts(void (*handler)(int));

// True when a waitpid() status means a normal exit with code 0.
bool exited_ok(int status);

// "exit code N" or "killed by signal NAME" for a waitpid() status.
std::string describe_exit(int status);

// Runs `exe` with `args` to completion, its output discarded, and returns its
// waitpid() status.
int run_quietly(const std::string& exe, const std::vector<std::string>& args);

}  // namespace tarmac

#endif  // TARMAC_UTIL_SUBPROCESS_H_
