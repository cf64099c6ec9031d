#include "tarmac/train/peer_monitor.h"

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

namespace tarmac {
namespace {

using Clock = std::chrono::steady_clock;

// Values of the per-rank status key.
constexpr int64_t kRunning = 0;
constexpr int64_t kDone = 1;
constexpr int64_t kGaveUp = 2;

// A rank counts as silent once its heartbeat has not moved for this many
// periods. Live ranks are seen to beat every period, so this leaves two periods
// of slack for a loaded machine.
constexpr int kSilentPeriods = 3;
// describe_lost_ranks() waits long enough that a rank killed just after a beat
// has been silent for kSilentPeriods, although its last beat was read up to
// one period late.
static_assert(PeerMonitor::kDiagnosisPeriods >= kSilentPeriods + 2);

std::string key(const char* what, int rank) {
  return std::string("tarmac/") + what + "/" + std::to_string(rank);
}

std::vector<uint8_t> bytes(int64_t value) {
  const std::string s = std::to_string(value);
  return std::vector<uint8_t>(s.begin(), s.end());
}

std::string list_ranks(const std::vector<int>& ranks) {
  std::string out = ranks.size() == 1 ? "rank " : "ranks ";
  for (size_t i = 0; i < ranks.size(); ++i) {
    out += (i > 0 ? ", " : "") + std::to_string(ranks[i]);
  }
  return out;
}

}  // namespace

std::string error_message(const std::exception& e) {
  // c10::Error's what() carries a multi-line C++ backtrace.
  if (const auto* c10_error = dynamic_cast<const c10::Error*>(&e))
    return c10_error->what_without_backtrace();
  return e.what();
}

struct PeerMonitor::State {
  c10::intrusive_ptr<c10d::Store> store;
  int rank = 0, world_size = 1;
  std::chrono::milliseconds period{1000};

  std::mutex mutex;
  std::condition_variable wake;
  bool stop = false;
  int64_t collectives = 0;
  int64_t status = kRunning;
  // What this rank last read about each rank, and when each heartbeat moved.
  std::vector<int64_t> beat, peer_collectives, peer_status;
  std::vector<Clock::time_point> beat_changed;
  Clock::time_point store_ok;
  std::string store_error;
  std::thread thread;

  void exchange() {
    int64_t collectives_now, status_now;
    {
      std::lock_guard<std::mutex> lock(mutex);
      collectives_now = collectives;
      status_now = status;
    }
    store->add(key("beat", rank), 1);
    store->set(key("collectives", rank), bytes(collectives_now));
    store->set(key("status", rank), bytes(status_now));
    for (int k = 0; k < world_size; ++k) {
      if (k == rank) continue;
      // add(key, 0) reads a counter without blocking on a missing key.
      const int64_t b = store->add(key("beat", k), 0);
      const int64_t c = store->add(key("collectives", k), 0);
      const int64_t s = store->add(key("status", k), 0);
      std::lock_guard<std::mutex> lock(mutex);
      if (b != beat[k]) {
        beat[k] = b;
        beat_changed[k] = Clock::now();
      }
      peer_collectives[k] = c;
      peer_status[k] = s;
    }
    std::lock_guard<std::mutex> lock(mutex);
    store_ok = Clock::now();
  }

  void loop() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stop) {
      lock.unlock();
      try {
        exchange();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> error_lock(mutex);
        store_error = error_message(e);
      }
      lock.lock();
      wake.wait_for(lock, period, [this] { return stop; });
    }
  }

  void join() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    wake.notify_all();
    if (thread.joinable()) thread.join();
  }
};

PeerMonitor::PeerMonitor(c10::intrusive_ptr<c10d::Store> store, int rank,
                         int world_size, std::chrono::milliseconds period)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.store = std::move(store);
  s.rank = rank;
  s.world_size = world_size;
  s.period = period;
  s.beat.assign(world_size, -1);
  s.peer_collectives.assign(world_size, 0);
  s.peer_status.assign(world_size, kRunning);
  s.beat_changed.assign(world_size, Clock::now());
  s.store_ok = Clock::now();
  // c10d's TCPStore puts its timeout on the socket only inside wait() and
  // get(); without this wait, a frozen store host would block add() and set()
  // forever.
  s.store->add(key("beat", rank), 1);
  s.store->wait({key("beat", rank)});
  s.thread = std::thread([&s] { s.loop(); });
}

PeerMonitor::~PeerMonitor() { state_->join(); }

void PeerMonitor::set_collectives(int64_t count) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->collectives = count;
}

void PeerMonitor::mark_done() {
  State& s = *state_;
  s.join();
  try {
    s.store->set(key("status", s.rank), bytes(kDone));
  } catch (const std::exception&) {
    // The others have gone already; nobody is left to tell.
  }
}

std::string PeerMonitor::describe_lost_ranks() {
  State& s = *state_;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.status = kGaveUp;
  }
  std::this_thread::sleep_for(s.period * kDiagnosisPeriods);
  std::lock_guard<std::mutex> lock(s.mutex);
  const auto now = Clock::now();
  const auto silent_after = s.period * kSilentPeriods;
  auto seconds = [](Clock::duration d) {
    return std::chrono::duration<double>(d).count();
  };
  char text[256];
  if (s.rank != 0 && now - s.store_ok > silent_after) {
    std::snprintf(text, sizeof(text),
                  "rank 0 (it hosts the store, which has not answered for "
                  "%.1f s: %s)",
                  seconds(now - s.store_ok), s.store_error.c_str());
    return text;
  }
  std::vector<int> silent, never_joined, behind;
  double silent_for = 0;
  for (int k = 0; k < s.world_size; ++k) {
    if (k == s.rank || s.peer_status[k] != kRunning) continue;
    if (s.beat[k] <= 0) {
      never_joined.push_back(k);
    } else if (now - s.beat_changed[k] > silent_after) {
      silent.push_back(k);
      silent_for = std::max(silent_for, seconds(now - s.beat_changed[k]));
    } else if (s.peer_collectives[k] < s.collectives) {
      behind.push_back(k);
    }
  }
  std::string out;
  auto append = [&](const std::string& part) {
    out += (out.empty() ? "" : "; ") + part;
  };
  if (!never_joined.empty())
    append(list_ranks(never_joined) + " (never joined)");
  if (!silent.empty()) {
    std::snprintf(text, sizeof(text), " (no heartbeat for %.1f s)", silent_for);
    append(list_ranks(silent) + text);
  }
  if (out.empty() && !behind.empty()) {
    // Alive but stuck: a hung main thread keeps its heartbeat thread beating.
    append(list_ranks(behind) + " (alive but never reached collective " +
           std::to_string(s.collectives) + ")");
  }
  return out;
}

}  // namespace tarmac
