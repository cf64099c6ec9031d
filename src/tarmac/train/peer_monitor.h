// Liveness of the ranks of a distributed run, kept in the run's c10d store.
// Every rank bumps its own heartbeat counter once per period from a background
// thread and reads the other ranks' counters, the number of collectives each
// has entered, and whether each has finished or given up. Gloo only says that
// a connection broke or a receive timed out; this is how a survivor tells
// which rank it lost.
#ifndef TARMAC_TRAIN_PEER_MONITOR_H_
#define TARMAC_TRAIN_PEER_MONITOR_H_

#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <torch/csrc/distributed/c10d/Store.hpp>

namespace tarmac {

class PeerMonitor {
 public:
  // Starts the heartbeat of `rank` among `world_size` ranks. `store` must be a
  // connection used by nothing else, with a short timeout (about two periods),
  // so that a frozen store host cannot stall the heartbeat for long.
  PeerMonitor(c10::intrusive_ptr<c10d::Store> store, int rank, int world_size,
              std::chrono::milliseconds period);
  // Stops the heartbeat thread (within the store's timeout).
  ~PeerMonitor();
  PeerMonitor(const PeerMonitor&) = delete;
  PeerMonitor& operator=(const PeerMonitor&) = delete;

  // Records that this rank has entered its `count`-th collective.
  void set_collectives(int64_t count);

  // Stops the heartbeat and tells the other ranks that this rank finished
  // normally, so that they do not report it as lost when it goes away.
  void mark_done();

  // Heartbeat periods that describe_lost_ranks() waits.
  static constexpr int kDiagnosisPeriods = 5;

  // To be called after a collective or the rendezvous failed: tells the other
  // ranks that this one gave up, waits kDiagnosisPeriods, then names the
  // ranks that stopped beating, or else those that never reached this rank's
  // last collective, e.g. "rank 1 (no heartbeat for 1.2 s)". Returns "" when
  // every other rank still looks alive.
  std::string describe_lost_ranks();

 private:
  struct State;  // the heartbeat thread and what it has seen
  std::unique_ptr<State> state_;
};

// The message of `e` on one line (c10::Error without its backtrace).
std::string error_message(const std::exception& e);

}  // namespace tarmac

#endif  // TARMAC_TRAIN_PEER_MONITOR_H_
