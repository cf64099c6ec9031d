// The ranks of a distributed training run and the few collectives the trainer
// needs, on PyTorch's c10d engine: a TCPStore hosted by rank 0 for the
// rendezvous and ProcessGroupGloo for the data. A world of size 1 uses no
// networking at all and its collectives are local copies. A lost or hung peer
// turns into a PeerLostError naming it within the configured timeout, instead
// of Gloo's half-hour default.
#ifndef TARMAC_TRAIN_DISTRIBUTED_H_
#define TARMAC_TRAIN_DISTRIBUTED_H_

#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace tarmac {

struct DistOptions {
  int world_size = 1;
  int rank = 0;
  // HOST:PORT of rank 0's store; every rank connects there first.
  std::string master = "127.0.0.1:29500";
  // Address this rank's Gloo device binds to and advertises to its peers; ""
  // picks the local address of the route towards the master.
  std::string bind_host;
  // Longest wait for a peer, at start-up and in every collective, including
  // the time to name a lost peer (at least 3 s).
  double timeout_s = 60;
};

// A peer died, hung or never joined; the message names the rank(s).
class PeerLostError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Communicator {
 public:
  // Joins the run described by `options` (world size 1: nothing to join).
  // Throws InputError for inconsistent options and PeerLostError when the
  // other ranks do not all join within the timeout.
  explicit Communicator(const DistOptions& options = DistOptions());
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  // This process's rank, 0 .. world_size() - 1; rank 0 hosts the store.
  int rank() const { return options_.rank; }
  // The number of ranks.
  int world_size() const { return options_.world_size; }

  // Every rank passes a tensor of the same shape and dtype; returns them
  // concatenated along dimension 0 in rank order.
  torch::Tensor all_gather(const torch::Tensor& local);

  // Returns rank 0's `bytes` on every rank (the argument is ignored elsewhere).
  std::string broadcast(const std::string& bytes);

  // Returns when every rank has called it.
  void barrier();

  // Sums equally shaped float tensors over the ranks, in Gloo's order (not
  // reproducible across world sizes; for benchmarks only).
  void all_reduce_sum(torch::Tensor& tensor);

  // Declares that this rank has finished its collectives, so that the others
  // do not report it as lost once it exits.
  void finish();

 private:
  struct Group;  // the c10d store, process group and peer monitor
  // Runs one collective; a failure becomes a PeerLostError naming the lost
  // rank(s).
  template <typename Op>
  void run(const char* what, Op op);

  DistOptions options_;
  std::unique_ptr<Group> group_;
  int64_t collectives_ = 0;
};

// A TCP port on 127.0.0.1 that nothing is bound to right now, chosen at random
// below the kernel's ephemeral range (/proc/sys/net/ipv4/ip_local_port_range),
// so that no socket the kernel numbers itself (outgoing connections, Gloo's
// listeners) can take it before the store binds it. Falls back to a port the
// kernel picks when no such port is free.
int free_local_port();

// The kernel's ephemeral port range [first, last] as read from `path`;
// {32768, 60999} (Linux's default) when the file is missing or malformed.
std::pair<int, int> ephemeral_port_range(
    const std::string& path = "/proc/sys/net/ipv4/ip_local_port_range");

}  // namespace tarmac

#endif  // TARMAC_TRAIN_DISTRIBUTED_H_
