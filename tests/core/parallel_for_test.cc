// SPDX-License-Identifier: MIT
#include "railid/core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace railid {
namespace parallel_for_test {

// A task whose result depends only on its index.
double Work(int k) {
  double x = k;
  for (int i = 0; i < 1000; ++i) x = x * 0.999 + 1.0 / (1.0 + i + k);
  return x;
}

TEST(ParallelFor, EveryThreadCountGivesThePlainLoopsResults) {
  constexpr int kTasks = 257;
  std::vector<double> serial(kTasks);
  for (int k = 0; k < kTasks; ++k) serial[k] = Work(k);
  for (const int threads : {1, 2, 3, 8, 1000}) {
    std::vector<double> out(kTasks, -1.0);
    ParallelFor(kTasks, threads, [&](int k) { out[k] = Work(k); });
    EXPECT_EQ(out, serial) << threads << " threads";
  }
}

TEST(ParallelFor, RunsEachTaskOnceOnAtMostTheThreadsAsked) {
  constexpr int kTasks = 64;
  std::vector<std::atomic<int>> runs(kTasks);
  std::mutex mutex;
  std::set<std::thread::id> ids;
  ParallelFor(kTasks, 3, [&](int k) {
    ++runs[k];
    const std::lock_guard<std::mutex> lock(mutex);
    ids.insert(std::this_thread::get_id());
  });
  for (int k = 0; k < kTasks; ++k) EXPECT_EQ(runs[k].load(), 1) << k;
  EXPECT_LE(ids.size(), 3u);
  // One thread: the caller's own, no other started.
  ids.clear();
  ParallelFor(kTasks, 1, [&](int) {
    const std::lock_guard<std::mutex> lock(mutex);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(ids, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ParallelFor, NoTasksRunsNothing) {
  int calls = 0;
  ParallelFor(0, 4, [&](int) { ++calls; });
  ParallelFor(-3, 4, [&](int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, RethrowsTheLowestFailingTaskForAnyThreadCount) {
  for (const int threads : {1, 2, 4}) {
    try {
      ParallelFor(100, threads, [](int k) {
        if (k == 37 || k == 60) throw std::runtime_error(std::to_string(k));
      });
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "37") << threads << " threads";
    }
  }
}

}  // namespace parallel_for_test
}  // namespace railid
