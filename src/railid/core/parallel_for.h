// SPDX-License-Identifier: MIT
// Runs task(0) .. task(n - 1) on up to `threads` threads (the caller's thread
// is one of them) and returns once all have finished. Each task writes its own
// result slot, so the results do not depend on the thread count or on the
// order in which tasks finish. The first exception (lowest task index that
// threw) is rethrown after all threads have joined; tasks not yet started
// when one throws are skipped.
#ifndef RAILID_CORE_PARALLEL_FOR_H_
#define RAILID_CORE_PARALLEL_FOR_H_

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace railid {

template <typename Task>
void ParallelFor(int n, int threads, Task&& task) {
  if (n <= 0) return;
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  int error_index = n;
  std::exception_ptr error;
  const auto work = [&] {
    for (;;) {
      const int k = next.fetch_add(1);
      if (k >= n || failed.load()) return;
      try {
        task(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (k < error_index) {
          error_index = k;
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };
  const int count = std::max(1, std::min(threads, n));
  std::vector<std::thread> pool;
  pool.reserve(count - 1);
  for (int t = 1; t < count; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace railid

#endif  // RAILID_CORE_PARALLEL_FOR_H_
