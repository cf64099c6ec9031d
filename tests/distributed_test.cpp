// Distributed training on c10d/Gloo, end to end through the `tarmac`
// executable: 1, 2 and 4 ranks give the same metrics and weights; a bad split
// of the batch is refused; a killed or hung rank makes the others stop within
// the timeout naming it, and the run resumes with another world size exactly
// where an uninterrupted run would be; two ranks in separate network
// namespaces (two "hosts" joined by a veth pair) train like one process; the
// master port is chosen where no other run's sockets can take it.
#include "tarmac/train/distributed.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "tarmac/train/checkpoint.h"
#include "tarmac/util/subprocess.h"
#include "test_util.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

using testing_util::Contains;
using testing_util::kCliPath;
using testing_util::MakePolicy;
using testing_util::ReadFile;
using testing_util::SameParameters;
using testing_util::ScratchDir;
using testing_util::TinyConfigPath;
using Clock = std::chrono::steady_clock;

// Timeout of the fault tests: small, but above a loaded machine's hiccups
// (5 s was not: under a load of 5 on 2 cores rank 1 once gave up on rank 0's
// store before rank 0 had started serving it).
constexpr int kTimeoutS = 10;
// Updates of the runs that are killed midway: enough that they are still
// running when their first checkpoint appears.
const std::vector<std::string> kLongRun = {
    "train.updates=60", "train.log_interval=2", "train.checkpoint_interval=2",
    "eval.episodes=10"};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// `train --config tiny.yaml --out DIR --quiet` followed by `extra`.
std::vector<std::string> train_args(const std::string& dir,
                                    const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"train", "--config", TinyConfigPath(),
                                   "--out", dir,        "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// `launch --nproc N --` before `train_args`.
std::vector<std::string> launch_args(int nproc, const std::string& dir,
                                     const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"launch", "--nproc", std::to_string(nproc),
                                   "--"};
  const auto train = train_args(dir, extra);
  args.insert(args.end(), train.begin(), train.end());
  return args;
}

// A `tarmac` process (or `exe`) whose stderr goes to a file; killed if still
// running at destruction.
struct Cli {
  pid_t pid = -1;
  std::string err_path;

  Cli(const std::vector<std::string>& args, const std::string& err,
      const std::string& exe = kCliPath)
      : err_path(err) {
    const int fd =
        open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    pid = start_process(exe, args, -1, fd);
    close(fd);
  }
  // Waits for the process; returns its exit code (-1 if killed).
  int wait() {
    int status = 0;
    waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  bool running() const {
    int status = 0;
    return waitpid(pid, &status, WNOHANG) == 0;
  }
  std::string err() const { return ReadFile(err_path); }
  Cli(Cli&& other) noexcept : pid(other.pid), err_path(other.err_path) {
    other.pid = -1;
  }
  Cli(const Cli&) = delete;
  Cli& operator=(const Cli&) = delete;
  ~Cli() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

// The options that make a `train` rank `r` of two meeting at `master`.
std::vector<std::string> rank_options(int r, const std::string& master,
                                      int timeout_s) {
  return {"--world-size", "2",    "--rank",         std::to_string(r),
          "--master",     master, "--dist-timeout", std::to_string(timeout_s)};
}

// Starts ranks 0 and 1 by hand, as on separate machines, as `exe args_of(r)`
// with stderr in rankR.txt of `scratch`.
std::vector<Cli> start_ranks(
    const ScratchDir& scratch,
    const std::function<std::vector<std::string>(int)>& args_of,
    const std::string& exe = kCliPath) {
  std::vector<Cli> ranks;
  for (int r = 0; r < 2; ++r) {
    ranks.emplace_back(args_of(r),
                       scratch.Sub("rank" + std::to_string(r) + ".txt"), exe);
  }
  return ranks;
}

// Runs `tarmac args` to completion; returns the exit code, stderr in `err`.
int run_cli(const std::vector<std::string>& args, const ScratchDir& scratch,
            std::string* err) {
  static int calls = 0;
  Cli cli(args, scratch.Sub("stderr_" + std::to_string(calls++) + ".txt"));
  const int code = cli.wait();
  *err = cli.err();
  return code;
}

// Polls `done` every 10 ms for up to `seconds`; returns whether it came true.
bool wait_for(const std::function<bool()>& done, double seconds) {
  const auto start = Clock::now();
  while (seconds_since(start) < seconds) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

// The pid of the child of `parent` whose command line holds "--rank R".
pid_t rank_pid(pid_t parent, int rank) {
  const std::string needle =
      std::string("--rank") + '\0' + std::to_string(rank) + '\0';
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string stat = ReadFile(entry.path().string() + "/stat");
    const size_t paren = stat.rfind(')');
    if (paren == std::string::npos) continue;
    int ppid = 0;
    char state = 0;
    if (std::sscanf(stat.c_str() + paren + 1, " %c %d", &state, &ppid) != 2 ||
        ppid != parent)
      continue;
    if (ReadFile(entry.path().string() + "/cmdline").find(needle) !=
        std::string::npos)
      return std::stoi(entry.path().filename().string());
  }
  return -1;
}

// metrics.csv of `dir` with the timing columns, which are the last three, cut
// off every line.
std::string metrics_without_timing(const std::string& dir) {
  std::ifstream in(dir + "/metrics.csv");
  EXPECT_TRUE(in.good()) << "no metrics.csv in " << dir;
  std::string line, out;
  std::getline(in, line);
  EXPECT_TRUE(Contains(line, ",wall_time_s,env_steps_per_s,agent_steps_per_s"));
  do {
    size_t cut = line.size();
    for (int i = 0; i < 3 && cut != std::string::npos && cut > 0; ++i)
      cut = line.rfind(',', cut - 1);
    out += line.substr(0, cut) + "\n";
  } while (std::getline(in, line));
  return out;
}

// The policy stored in the checkpoint of run directory `dir`.
Policy saved_policy(const std::string& dir) {
  const std::string path = dir + "/checkpoint.pt";
  Policy policy = MakePolicy(
      Config::from_yaml(read_checkpoint_meta(path).config_yaml, path));
  load_checkpoint(path, policy, nullptr);
  return policy;
}

// Expects run `b` to have ended exactly like run `a`.
void expect_same_run(const std::string& a, const std::string& b) {
  EXPECT_EQ(metrics_without_timing(a), metrics_without_timing(b));
  EXPECT_EQ(ReadFile(a + "/final_eval.json"), ReadFile(b + "/final_eval.json"));
  ASSERT_TRUE(fs::exists(a + "/final_eval.json"));
  EXPECT_TRUE(SameParameters(saved_policy(a), saved_policy(b)));
}

// Trains the killed-run config in one process, uninterrupted, into `dir`.
void train_reference(const std::string& dir, const ScratchDir& scratch) {
  std::string err;
  ASSERT_EQ(run_cli(train_args(dir, kLongRun), scratch, &err), 0) << err;
}

TEST(Distributed, OneTwoAndFourRanksWriteIdenticalRuns) {
  ScratchDir scratch;
  std::string err;
  ASSERT_EQ(run_cli(launch_args(1, scratch.Sub("one"), {}), scratch, &err), 0)
      << err;
  ASSERT_EQ(run_cli(launch_args(2, scratch.Sub("two"), {}), scratch, &err), 0)
      << err;
  expect_same_run(scratch.Sub("one"), scratch.Sub("two"));
  // Four ranks need four slices; one process with four slices is the
  // reference.
  ASSERT_EQ(run_cli(train_args(scratch.Sub("one4"), {"train.shards=4"}),
                    scratch, &err),
            0)
      << err;
  ASSERT_EQ(run_cli(launch_args(4, scratch.Sub("four"), {"train.shards=4"}),
                    scratch, &err),
            0)
      << err;
  expect_same_run(scratch.Sub("one4"), scratch.Sub("four"));
  // The slicing is part of the result, so the comparisons above are not
  // trivially equal.
  EXPECT_NE(metrics_without_timing(scratch.Sub("one")),
            metrics_without_timing(scratch.Sub("four")));
}

TEST(Distributed, BadSplitIsRefusedByEveryRank) {
  ScratchDir scratch;
  std::string err;
  const std::string dir = scratch.Sub("run");
  EXPECT_EQ(run_cli(launch_args(2, dir, {"train.shards=1"}), scratch, &err), 2)
      << err;
  for (const char* rank : {"[rank 0] ", "[rank 1] "}) {
    EXPECT_TRUE(Contains(err, std::string(rank) +
                                  "error: train.shards (1) must be a multiple "
                                  "of the world size (2)"));
  }
  EXPECT_FALSE(fs::exists(dir));
}

// The master port is chosen below the ephemeral range, where the sockets the
// kernel numbers itself (other runs' Gloo listeners and connections) cannot
// take it between the choice and rank 0's bind.
TEST(Distributed, FreePortIsBelowTheEphemeralRangeAndBindable) {
  const auto [first, last] = ephemeral_port_range();
  ASSERT_LE(first, last);
  for (int i = 0; i < 20; ++i) {
    const int port = free_local_port();
    if (first > 10000) {
      EXPECT_GE(port, 10000);
      EXPECT_LT(port, first);
    }
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<uint16_t>(port));
    EXPECT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)),
              0)
        << "port " << port;
    close(fd);
  }
}

TEST(Distributed, EphemeralRangeIsReadOrDefaults) {
  ScratchDir scratch;
  const std::string path = scratch.Sub("range");
  std::ofstream(path) << "20000\t30000\n";
  EXPECT_EQ(ephemeral_port_range(path), std::make_pair(20000, 30000));
  std::ofstream(path) << "30000 20000\n";  // reversed: malformed
  EXPECT_EQ(ephemeral_port_range(path), std::make_pair(32768, 60999));
  EXPECT_EQ(ephemeral_port_range(scratch.Sub("missing")),
            std::make_pair(32768, 60999));
}

TEST(Distributed, CollectivesConcatenateInRankOrder) {
  const int port = free_local_port();
  std::vector<torch::Tensor> gathered(2);
  std::vector<std::string> received(2);
  std::vector<std::thread> ranks;
  for (int r = 0; r < 2; ++r) {
    ranks.emplace_back([&, r] {
      DistOptions options;
      options.world_size = 2;
      options.rank = r;
      options.master = "127.0.0.1:" + std::to_string(port);
      options.timeout_s = 20;
      Communicator comm(options);
      gathered[r] = comm.all_gather(torch::full({2, 3}, 10.0 * r + 1));
      received[r] = comm.broadcast(r == 0 ? std::string("from 0\0!", 8) : "");
      comm.barrier();
      comm.finish();
    });
  }
  for (auto& t : ranks) t.join();
  const torch::Tensor expected =
      torch::cat({torch::full({2, 3}, 1.0), torch::full({2, 3}, 11.0)});
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(torch::equal(gathered[r], expected)) << gathered[r];
    EXPECT_EQ(received[r], std::string("from 0\0!", 8));
  }
}

// A run of two ranks started by `launch`, whose rank 1 is killed with SIGKILL
// once the first checkpoint is written: rank 0 stops within the timeout with
// an error naming rank 1, its checkpoint stays loadable, and one process
// resumes the run to exactly the uninterrupted result.
TEST(Distributed, KilledRankStopsSurvivorAndRunResumesAlone) {
  ScratchDir scratch;
  train_reference(scratch.Sub("reference"), scratch);
  const std::string dir = scratch.Sub("run");
  std::vector<std::string> extra = kLongRun;
  extra.insert(extra.end(), {"--dist-timeout", std::to_string(kTimeoutS)});
  Cli launch(launch_args(2, dir, extra), scratch.Sub("launch.txt"));
  ASSERT_TRUE(wait_for([&] { return fs::exists(dir + "/checkpoint.pt"); }, 60))
      << launch.err();
  const pid_t victim = rank_pid(launch.pid, 1);
  ASSERT_GT(victim, 0) << "rank 1 not found";
  ASSERT_TRUE(launch.running()) << "the run finished before it was killed";
  kill(victim, SIGKILL);
  const auto killed = Clock::now();
  EXPECT_NE(launch.wait(), 0);
  const double stop_s = seconds_since(killed);
  EXPECT_LT(stop_s, kTimeoutS) << launch.err();
  EXPECT_TRUE(Contains(launch.err(),
                       "[rank 0] error: rank 0 lost contact with rank 1"));
  const CheckpointMeta meta = read_checkpoint_meta(dir + "/checkpoint.pt");
  EXPECT_GE(meta.update, 2);
  EXPECT_LT(meta.update, 60);
  saved_policy(dir);  // loads

  std::string err;
  ASSERT_EQ(
      run_cli({"train", "--out", dir, "--resume", "--quiet"}, scratch, &err), 0)
      << err;
  expect_same_run(scratch.Sub("reference"), dir);
}

// The other way round: a single process killed midway is resumed by two ranks.
TEST(Distributed, RunResumesWithMoreRanks) {
  ScratchDir scratch;
  train_reference(scratch.Sub("reference"), scratch);
  const std::string dir = scratch.Sub("run");
  Cli alone(train_args(dir, kLongRun), scratch.Sub("alone.txt"));
  ASSERT_TRUE(wait_for([&] { return fs::exists(dir + "/checkpoint.pt"); }, 60))
      << alone.err();
  ASSERT_TRUE(alone.running()) << "the run finished before it was killed";
  kill(alone.pid, SIGKILL);
  alone.wait();
  std::string err;
  ASSERT_EQ(run_cli({"launch", "--nproc", "2", "--", "train", "--out", dir,
                     "--resume", "--quiet"},
                    scratch, &err),
            0)
      << err;
  expect_same_run(scratch.Sub("reference"), dir);
}

// Ranks started by hand, as on separate machines: when rank 1 freezes
// (SIGSTOP: alive but silent), rank 0 stops within the timeout naming it.
TEST(Distributed, HungRankIsNamedWithinTimeout) {
  ScratchDir scratch;
  const std::string master = "127.0.0.1:" + std::to_string(free_local_port());
  std::vector<Cli> ranks = start_ranks(scratch, [&](int r) {
    std::vector<std::string> extra = kLongRun;
    for (const auto& o : rank_options(r, master, kTimeoutS)) extra.push_back(o);
    return train_args(scratch.Sub("run"), extra);
  });
  const std::string ckpt = scratch.Sub("run") + "/checkpoint.pt";
  ASSERT_TRUE(wait_for([&] { return fs::exists(ckpt); }, 60)) << ranks[0].err();
  ASSERT_TRUE(ranks[0].running()) << "the run finished before rank 1 froze";
  kill(ranks[1].pid, SIGSTOP);
  const auto frozen = Clock::now();
  EXPECT_EQ(ranks[0].wait(), 1);
  EXPECT_LT(seconds_since(frozen), kTimeoutS) << ranks[0].err();
  EXPECT_TRUE(Contains(ranks[0].err(),
                       "error: rank 0 lost contact with rank 1 (no heartbeat"));
  saved_policy(scratch.Sub("run"));  // loads
}

TEST(Distributed, RankWithAnotherConfigIsRefused) {
  ScratchDir scratch;
  const std::string master = "127.0.0.1:" + std::to_string(free_local_port());
  std::vector<Cli> ranks = start_ranks(scratch, [&](int r) {
    std::vector<std::string> extra = rank_options(r, master, kTimeoutS);
    extra.push_back(r == 0 ? "seed=7" : "seed=8");
    return train_args(scratch.Sub("run" + std::to_string(r)), extra);
  });
  EXPECT_EQ(ranks[1].wait(), 2);
  EXPECT_TRUE(Contains(ranks[1].err(),
                       "rank 1's config differs from rank 0's: 'seed: 8' "
                       "here, 'seed: 7' on rank 0"));
  EXPECT_NE(ranks[0].wait(), 0);
  EXPECT_TRUE(Contains(ranks[0].err(), "lost contact with rank 1"));
}

// Ranks whose CPU kernels round differently (here: ATen's AVX2 kernels against
// its plain ones) end up with different weights; every rank stops at once
// rather than train on.
TEST(Distributed, RanksWhoseWeightsDivergeStop) {
  if (ReadFile("/proc/cpuinfo").find(" avx2") == std::string::npos)
    GTEST_SKIP() << "this CPU has no AVX2 kernels to compare with";
  ScratchDir scratch;
  const std::string master = "127.0.0.1:" + std::to_string(free_local_port());
  std::vector<Cli> ranks = start_ranks(
      scratch,
      [&](int r) {
        std::vector<std::string> args = {
            std::string("ATEN_CPU_CAPABILITY=") + (r == 0 ? "avx2" : "default"),
            kCliPath};
        for (const auto& a : train_args(scratch.Sub("run"),
                                        rank_options(r, master, kTimeoutS))) {
          args.push_back(a);
        }
        return args;
      },
      "/usr/bin/env");
  for (auto& rank : ranks) {
    EXPECT_EQ(rank.wait(), 1);
    EXPECT_TRUE(Contains(rank.err(),
                         "the weights of rank 1 differ from rank "
                         "0's"));
  }
}

// Runs `command` through the shell; true when it exits with 0.
bool shell(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

// The path of iproute2's `ip`, or "" when it is not installed.
std::string ip_path() {
  for (const char* path :
       {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (access(path, X_OK) == 0) return path;
  }
  return "";
}

// Two network namespaces joined by a veth pair with one address at each end,
// deleted again (with the pair) on destruction.
class TwoHosts {
 public:
  explicit TwoHosts(const std::string& ip) {
    const std::string id = std::to_string(getpid() % 100000);
    ns_ = {"tarmac_a_" + id, "tarmac_b_" + id};
    const std::string dev[2] = {"tmva" + id, "tmvb" + id};
    ok_ = shell(ip + " netns add " + ns_[0]) &&
          shell(ip + " netns add " + ns_[1]) &&
          shell(ip + " link add " + dev[0] + " netns " + ns_[0] +
                " type veth peer name " + dev[1] + " netns " + ns_[1]);
    for (int i = 0; i < 2 && ok_; ++i) {
      const std::string in_ns = ip + " -n " + ns_[i];
      ok_ = shell(in_ns + " addr add " + address(i) + "/24 dev " + dev[i]) &&
            shell(in_ns + " link set " + dev[i] + " up") &&
            shell(in_ns + " link set lo up");
    }
    ip_ = ip;
  }
  ~TwoHosts() {
    for (const auto& ns : ns_) shell(ip_ + " netns del " + ns);
  }
  bool ok() const { return ok_; }
  const std::string& ns(int i) const { return ns_[i]; }
  static std::string address(int i) {
    return i == 0 ? "10.231.7.1" : "10.231.7.2";
  }

 private:
  std::string ip_;
  std::vector<std::string> ns_;
  bool ok_ = false;
};

// Rank 0 in one namespace, rank 1 in the other, meeting at rank 0's veth
// address: their Gloo traffic can only cross the veth pair.
TEST(Distributed, TwoNetworkNamespacesTrainLikeOneProcess) {
  if (geteuid() != 0) GTEST_SKIP() << "creating network namespaces needs root";
  const std::string ip = ip_path();
  if (ip.empty()) GTEST_SKIP() << "iproute2's `ip` is not installed";
  TwoHosts hosts(ip);
  if (!hosts.ok()) {
    GTEST_SKIP() << "cannot create network namespaces with a veth pair here";
  }
  ScratchDir scratch;
  std::string err;
  ASSERT_EQ(run_cli(train_args(scratch.Sub("alone"), {}), scratch, &err), 0)
      << err;
  std::vector<Cli> ranks = start_ranks(
      scratch,
      [&](int r) {
        std::vector<std::string> args = {"netns", "exec", hosts.ns(r),
                                         kCliPath};
        for (const auto& a :
             train_args(scratch.Sub("host" + std::to_string(r)),
                        rank_options(r, TwoHosts::address(0) + ":29500", 30))) {
          args.push_back(a);
        }
        return args;
      },
      ip);
  for (auto& rank : ranks) EXPECT_EQ(rank.wait(), 0) << rank.err();
  expect_same_run(scratch.Sub("alone"), scratch.Sub("host0"));
  EXPECT_FALSE(fs::exists(scratch.Sub("host1"))) << "rank 1 wrote a run";
}

}  // namespace
}  // namespace tarmac
