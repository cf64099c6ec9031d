// Runs independent tasks on a few threads. Which thread runs a task never
// changes a result: tasks write only their own outputs, and callers combine
// them in task order.
#ifndef TARMAC_UTIL_PARALLEL_H_
#define TARMAC_UTIL_PARALLEL_H_

#include <algorithm>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace tarmac {

// Calls task(i) for i in [0, count) on up to `threads` worker threads and
// rethrows the first exception a task threw, after all tasks have finished.
inline void parallel_for(int count, int threads,
                         const std::function<void(int)>& task) {
  // Tasks always run on fresh worker threads, never on the caller's: LibTorch
  // keeps per-thread state (its OpenMP team among it) that made results on the
  // main thread differ in the last bit from results on workers, which would
  // make them depend on the thread count.
  const int workers = std::max(1, std::min(threads, count));
  std::vector<std::exception_ptr> errors(workers);
  auto work = [&](int w) {
    try {
      for (int i = w; i < count; i += workers) task(i);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work, w);
  for (auto& t : pool) t.join();
  for (auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace tarmac

#endif  // TARMAC_UTIL_PARALLEL_H_
