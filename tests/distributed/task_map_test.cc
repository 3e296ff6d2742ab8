// SPDX-License-Identifier: MIT
// ThreadMap against a plain loop over the same tasks: the same results in
// the same order for any thread count, and the same exception (kind, file,
// where, message) when tasks throw.
#include "railid/distributed/task_map.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "testing/test_util.h"

namespace railid {
namespace task_map_test {

constexpr int kTasks = 12;

// A result that depends on k only; later tasks are quicker, so that with
// several threads they finish first and the order of completion differs
// from the index order.
std::string Work(int k) {
  std::this_thread::sleep_for(std::chrono::milliseconds(2 * (kTasks - k)));
  return "{\"k\": " + std::to_string(k) +
         ", \"square\": " + std::to_string(k * k) + "}";
}

std::vector<std::string> PlainLoop(int n, const Task& task) {
  std::vector<std::string> out;
  for (int k = 0; k < n; ++k) out.push_back(task(k));
  return out;
}

TEST(ThreadMap, ResultsInIndexOrderForAnyThreadCount) {
  const std::vector<std::string> reference = PlainLoop(kTasks, Work);
  for (int threads : {1, 2, 3, 8, 64}) {
    EXPECT_EQ(ThreadMap(kTasks, threads, Work), reference)
        << threads << " threads";
  }
  EXPECT_TRUE(ThreadMap(0, 4, Work).empty());
}

TEST(ThreadMap, DoneSeesEachResultOnceAndNeverTwiceAtATime) {
  std::vector<std::string> seen(kTasks);
  std::atomic<int> inside{0};
  int overlaps = 0;
  const std::vector<std::string> results =
      ThreadMap(kTasks, 4, Work, [&](int k, const std::string& result) {
        if (inside.fetch_add(1) != 0) ++overlaps;
        EXPECT_TRUE(seen[k].empty()) << "task " << k << " reported twice";
        seen[k] = result;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        inside.fetch_sub(1);
      });
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(seen, results);
}

TEST(ThreadMap, RethrowsTheInputErrorOfTheFailedTask) {
  const Task task = [](int k) {
    if (k == 5) throw InputError("d5.json", "/record", "task five is bad");
    return Work(k);
  };
  const InputError reference =
      testing::CatchInputError([&] { PlainLoop(kTasks, task); });
  for (int threads : {1, 3}) {
    const InputError e =
        testing::CatchInputError([&] { ThreadMap(kTasks, threads, task); });
    EXPECT_EQ(e.file(), reference.file());
    EXPECT_EQ(e.where(), reference.where());
    EXPECT_EQ(e.detail(), reference.detail());
    EXPECT_STREQ(e.what(), reference.what());
  }
}

TEST(ThreadMap, OnOneThreadStopsAtTheFirstFailureLikeALoop) {
  for (const bool threaded : {false, true}) {
    std::vector<int> ran;
    const Task task = [&](int k) -> std::string {
      ran.push_back(k);
      if (k >= 4) throw std::runtime_error("failed at " + std::to_string(k));
      return "ok";
    };
    std::string message;
    try {
      if (threaded) {
        ThreadMap(kTasks, 1, task);
      } else {
        PlainLoop(kTasks, task);
      }
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    EXPECT_EQ(message, "failed at 4");
    EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3, 4}));
  }
}

TEST(ThreadMap, KeepsTheKindOfOtherExceptions) {
  const Task internal = [](int k) -> std::string {
    if (k == 2) RAILID_CHECK(k != 2, "k = " << k);
    return Work(k);
  };
  EXPECT_THROW(ThreadMap(kTasks, 2, internal), InternalError);
  const Task other = [](int k) -> std::string {
    if (k == 7) throw std::out_of_range("seven");
    return Work(k);
  };
  EXPECT_THROW(ThreadMap(kTasks, 2, other), std::out_of_range);
}

TEST(ThreadMap, RejectsAThreadCountBelowOne) {
  EXPECT_THROW(ThreadMap(kTasks, 0, Work), InternalError);
}

}  // namespace task_map_test
}  // namespace railid
