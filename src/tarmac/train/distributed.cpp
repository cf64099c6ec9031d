#include "tarmac/train/distributed.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <vector>

#include "tarmac/train/peer_monitor.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

using std::chrono::milliseconds;

// Heartbeat period: a twentieth of the timeout, so that a lost rank is named
// well within it, but at most a second (ample for detection) and at least
// 50 ms (no busy store).
milliseconds heartbeat_period(milliseconds timeout) {
  return std::clamp(timeout / 20, milliseconds(50), milliseconds(1000));
}

// The address of this machine on the route towards `host`. Connecting a UDP
// socket only looks up the route; nothing is sent.
std::string local_address_towards(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) !=
          0 ||
      found == nullptr) {
    throw InputError("cannot resolve the master host '" + host + "'");
  }
  std::string address;
  const int fd = socket(found->ai_family, SOCK_DGRAM, 0);
  sockaddr_storage local{};
  socklen_t length = sizeof(local);
  if (fd >= 0 && connect(fd, found->ai_addr, found->ai_addrlen) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&local), &length) == 0) {
    char text[INET6_ADDRSTRLEN] = {0};
    const void* raw =
        local.ss_family == AF_INET
            ? static_cast<const void*>(
                  &reinterpret_cast<sockaddr_in*>(&local)->sin_addr)
            : static_cast<const void*>(
                  &reinterpret_cast<sockaddr_in6*>(&local)->sin6_addr);
    if (inet_ntop(local.ss_family, raw, text, sizeof(text)) != nullptr)
      address = text;
  }
  if (fd >= 0) close(fd);
  freeaddrinfo(found);
  if (address.empty()) {
    throw InputError("no route from this machine to the master host '" + host +
                     "' (set the bind address explicitly)");
  }
  return address;
}

// Below this, the waits left after naming a lost rank are too short to connect.
constexpr double kMinTimeoutS = 3;

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", seconds);
  return text;
}

// Splits "HOST:PORT" (IPv6 hosts in brackets); throws InputError naming
// `what` when malformed.
void split_host_port(const std::string& address, const std::string& what,
                     std::string* host, int* port) {
  const size_t colon = address.rfind(':');
  const std::string port_text =
      colon == std::string::npos ? "" : address.substr(colon + 1);
  char* end = nullptr;
  const long value = std::strtol(port_text.c_str(), &end, 10);
  if (colon == std::string::npos || colon == 0 || port_text.empty() ||
      *end != '\0' || value < 1 || value > 65535) {
    throw InputError(what + " '" + address + "' is not HOST:PORT");
  }
  *host = address.substr(0, colon);
  if (host->size() > 2 && host->front() == '[' && host->back() == ']')
    *host = host->substr(1, host->size() - 2);
  *port = static_cast<int>(value);
}

}  // namespace

struct Communicator::Group {
  c10::intrusive_ptr<c10d::Store> store;
  std::unique_ptr<PeerMonitor> monitor;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> gloo;
};

Communicator::Communicator(const DistOptions& options) : options_(options) {
  const int world = options_.world_size, rank = options_.rank;
  if (world < 1) throw InputError("the world size must be at least 1");
  if (rank < 0 || rank >= world) {
    throw InputError("rank " + std::to_string(rank) +
                     " is outside the world of size " + std::to_string(world));
  }
  if (!(options_.timeout_s >= kMinTimeoutS)) {
    throw InputError("the distributed timeout must be at least " +
                     seconds_text(kMinTimeoutS));
  }
  if (world == 1) return;
  std::string host;
  int port = 0;
  split_host_port(options_.master, "the master address", &host, &port);
  const std::string bind = options_.bind_host.empty()
                               ? local_address_towards(host, port)
                               : options_.bind_host;
  const milliseconds timeout(
      static_cast<int64_t>(std::llround(options_.timeout_s * 1000)));
  const milliseconds period = heartbeat_period(timeout);
  // The longest a heartbeat store operation may block (c10d counts connection
  // timeouts in whole seconds, so a second is the least that can connect).
  const milliseconds stall = std::max(2 * period, milliseconds(1000));
  // Every wait gives up early enough that naming the lost rank, stopping the
  // heartbeat and exiting still fit in the timeout.
  const milliseconds wait_limit =
      timeout - PeerMonitor::kDiagnosisPeriods * period - stall - period;
  const std::string me = "rank " + std::to_string(rank);
  group_ = std::make_unique<Group>();

  auto connect_store = [&](milliseconds store_timeout, bool server) {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<uint16_t>(port);
    store_options.isServer = server;
    store_options.waitWorkers = false;
    store_options.timeout = store_timeout;
    return c10::make_intrusive<c10d::TCPStore>(host, store_options);
  };
  try {
    group_->store = connect_store(wait_limit, rank == 0);
    // A connection of its own, so that a frozen store host stalls the
    // heartbeat for `stall` at most.
    group_->monitor = std::make_unique<PeerMonitor>(connect_store(stall, false),
                                                    rank, world, period);
  } catch (const std::exception& e) {
    throw PeerLostError(me +
                        (rank == 0 ? " could not serve the store on port "
                                   : " could not reach rank 0's store at ") +
                        (rank == 0 ? std::to_string(port) : options_.master) +
                        " within " + seconds_text(options_.timeout_s) + ": " +
                        error_message(e));
  }

  auto gloo_options = c10d::ProcessGroupGloo::Options::create(wait_limit);
  gloo_options->threads = 1;
  gloo_options->devices.push_back(
      c10d::ProcessGroupGloo::createDeviceForHostname(bind));
  run("the rendezvous", [&] {
    group_->gloo = c10::make_intrusive<c10d::ProcessGroupGloo>(
        c10::make_intrusive<c10d::PrefixStore>("gloo", group_->store), rank,
        world, gloo_options);
  });
}

Communicator::~Communicator() = default;

template <typename Op>
void Communicator::run(const char* what, Op op) {
  if (group_ == nullptr) {
    op();
    return;
  }
  group_->monitor->set_collectives(++collectives_);
  try {
    op();
  } catch (const std::exception& e) {
    // Gloo reports a lost peer as gloo::IoException, which is no c10::Error.
    std::string lost = group_->monitor->describe_lost_ranks();
    if (lost.empty()) lost = "another rank";
    throw PeerLostError("rank " + std::to_string(options_.rank) +
                        " lost contact with " + lost + " in " + what + " (" +
                        error_message(e) + ")");
  }
}

torch::Tensor Communicator::all_gather(const torch::Tensor& local) {
  if (group_ == nullptr) return local.clone();
  std::vector<at::Tensor> inputs = {local.contiguous()};
  std::vector<int64_t> shape = local.sizes().vec();
  shape[0] *= options_.world_size;
  torch::Tensor gathered = torch::empty(shape, local.options());
  // Gloo copies each rank's part straight into its slice of the result.
  std::vector<std::vector<at::Tensor>> outputs = {
      gathered.chunk(options_.world_size, 0)};
  run("an all-gather",
      [&] { group_->gloo->allgather(outputs, inputs)->wait(); });
  return gathered;
}

std::string Communicator::broadcast(const std::string& bytes) {
  if (group_ == nullptr) return bytes;
  std::vector<at::Tensor> size = {
      torch::tensor({static_cast<int64_t>(bytes.size())}, torch::kInt64)};
  run("a broadcast", [&] { group_->gloo->broadcast(size)->wait(); });
  std::vector<at::Tensor> data = {
      torch::empty({size[0].item<int64_t>()}, torch::kUInt8)};
  if (options_.rank == 0)
    std::memcpy(data[0].data_ptr<uint8_t>(), bytes.data(), bytes.size());
  run("a broadcast", [&] { group_->gloo->broadcast(data)->wait(); });
  return std::string(reinterpret_cast<const char*>(data[0].data_ptr<uint8_t>()),
                     data[0].numel());
}

void Communicator::barrier() {
  if (group_ == nullptr) return;
  run("a barrier", [&] { group_->gloo->barrier()->wait(); });
}

void Communicator::all_reduce_sum(torch::Tensor& tensor) {
  if (group_ == nullptr) return;
  std::vector<at::Tensor> tensors = {tensor};
  run("an all-reduce", [&] { group_->gloo->allreduce(tensors)->wait(); });
}

void Communicator::finish() {
  if (group_ != nullptr) group_->monitor->mark_done();
}

std::pair<int, int> ephemeral_port_range(const std::string& path) {
  std::ifstream in(path);
  int first = 0, last = 0;
  if (in >> first >> last && 0 < first && first <= last && last <= 65535)
    return {first, last};
  return {32768, 60999};
}

int free_local_port() {
  // Binds `port` (0: the kernel picks) on 127.0.0.1 and returns the port
  // bound, or -1.
  auto bind_loopback = [](int port) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return -1;
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<uint16_t>(port));
    socklen_t length = sizeof(address);
    int bound = -1;
    if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
        getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
      bound = ntohs(address.sin_port);
    }
    close(fd);
    return bound;
  };
  // True when `port` is free on every address of both families (c10d's store
  // may listen on all of them); without IPv6 only 127.0.0.1 is checked.
  auto free_everywhere = [&](int port) {
    if (bind_loopback(port) != port) return false;
    const int fd = socket(AF_INET6, SOCK_STREAM, 0);
    if (fd < 0) return true;
    const int dual_stack = 0;
    setsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &dual_stack, sizeof(dual_stack));
    sockaddr_in6 address{};
    address.sin6_family = AF_INET6;
    address.sin6_addr = in6addr_any;
    address.sin6_port = htons(static_cast<uint16_t>(port));
    // Any other failure than a taken port means this machine has no IPv6.
    const bool ok =
        bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 ||
        errno != EADDRINUSE;
    close(fd);
    return ok;
  };
  // Below the ephemeral range and above the well-known services. A random
  // start keeps processes that pick at the same moment apart; this choice is
  // no part of any result.
  constexpr int kLowest = 10000;
  const int highest = ephemeral_port_range().first - 1;
  if (highest >= kLowest) {
    const int span = highest - kLowest + 1;
    const int start = static_cast<int>(std::random_device()() % span);
    for (int i = 0; i < std::min(span, 200); ++i) {
      const int port = kLowest + (start + i) % span;
      if (free_everywhere(port)) return port;
    }
  }
  const int port = bind_loopback(0);
  if (port <= 0) throw std::runtime_error("no free TCP port on 127.0.0.1");
  return port;
}

}  // namespace tarmac
