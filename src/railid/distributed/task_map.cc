// SPDX-License-Identifier: MIT
#include "railid/distributed/task_map.h"

#include <mutex>

#include "railid/core/check.h"
#include "railid/core/parallel_for.h"

namespace railid {

std::vector<std::string> ThreadMap(int n,
                                   int threads,
                                   const Task& task,
                                   const TaskDone& done) {
  RAILID_CHECK(n >= 0, "n = " << n);
  RAILID_CHECK(threads >= 1, "threads = " << threads);
  std::vector<std::string> results(n);
  std::mutex done_mutex;
  ParallelFor(n, threads, [&](int k) {
    results[k] = task(k);  // each task its own slot: no lock needed
    if (done) {
      const std::lock_guard<std::mutex> lock(done_mutex);
      done(k, results[k]);
    }
  });
  return results;
}

}  // namespace railid
