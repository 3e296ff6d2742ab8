// SPDX-License-Identifier: MIT
// MpiMap's transport: plain MPI point-to-point messages in MPI_COMM_WORLD.
// Workers (ranks > 0) send a request, then loop: receive an index (-1:
// stop), run the task, send back the index and the result (or the failure),
// which is also the request for the next index. Rank 0's main thread polls
// for these messages and answers each with the next index; its worker thread
// takes indices from the same counter. Variable-length messages are sized
// with MPI_Probe / MPI_Get_count, so no length has to be sent separately.
#include <mpi.h>

#include <chrono>
#include <climits>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/distributed/task_map.h"
#include "railid/io/json_input.h"

namespace railid {
namespace {

constexpr int kRoot = 0;
// Worker -> root: first request (empty), result (index + result bytes),
// failure (index + the exception as JSON). Root -> worker: next index.
constexpr int kTagReady = 1;
constexpr int kTagResult = 2;
constexpr int kTagFailure = 3;
constexpr int kTagTask = 4;
constexpr int kStop = -1;
constexpr int kHeaderBytes = sizeof(int);
// Rank 0's main thread waits this long between polls for messages: short
// against a task (a fit takes seconds), long enough that polling costs no
// CPU that the worker thread on the same core needs (a blocking MPI_Probe
// spins in Open MPI).
constexpr std::chrono::milliseconds kPollInterval{1};

// Set by MpiSession, so that MpiRank() is a plain read, safe on any thread
// (under MPI_THREAD_FUNNELED only the main thread may call MPI).
int g_rank = 0;
int g_size = 1;
bool g_initialised = false;

using json = nlohmann::json;

json FailureToJson(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return {{"kind", "input"},
            {"file", e.file()},
            {"where", e.where()},
            {"detail", e.detail()}};
  } catch (const InternalError& e) {
    return {{"kind", "internal"}, {"message", e.what()}};
  } catch (const std::exception& e) {
    return {{"kind", "other"}, {"message", e.what()}};
  } catch (...) {
    return {{"kind", "other"}, {"message", "unknown exception"}};
  }
}

// The exception FailureToJson described, of the same kind and message.
std::exception_ptr FailureFromJson(const std::string& text) {
  const json j = ParseJsonText(text, "MPI failure message");
  const std::string kind = j.at("kind").get<std::string>();
  if (kind == "input") {
    return std::make_exception_ptr(
        InputError(j.at("file").get<std::string>(),
                   j.at("where").get<std::string>(),
                   j.at("detail").get<std::string>()));
  }
  const std::string message = j.at("message").get<std::string>();
  if (kind == "internal")
    return std::make_exception_ptr(InternalError(message));
  return std::make_exception_ptr(std::runtime_error(message));
}

// Index header + payload. Messages may name files with any bytes: the JSON
// dump replaces invalid UTF-8 instead of throwing.
std::string Message(int index, const std::string& payload) {
  std::string m(kHeaderBytes, '\0');
  std::memcpy(m.data(), &index, kHeaderBytes);
  return m + payload;
}

std::string FailureMessage(int index, const std::exception_ptr& error) {
  return Message(index,
                 FailureToJson(error).dump(
                     -1, ' ', false, json::error_handler_t::replace));
}

std::vector<std::string> Worker(const Task& task) {
  MPI_Send(nullptr, 0, MPI_CHAR, kRoot, kTagReady, MPI_COMM_WORLD);
  for (;;) {
    int k = kStop;
    MPI_Recv(
        &k, 1, MPI_INT, kRoot, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k == kStop) return {};
    std::string message;
    int tag = kTagResult;
    try {
      message = Message(k, task(k));
      if (message.size() > static_cast<std::size_t>(INT_MAX)) {
        throw InternalError("the result of task " + std::to_string(k) +
                            " exceeds MPI's 2 GiB message size");
      }
    } catch (...) {
      message = FailureMessage(k, std::current_exception());
      tag = kTagFailure;
    }
    MPI_Send(message.data(),
             static_cast<int>(message.size()),
             MPI_CHAR,
             kRoot,
             tag,
             MPI_COMM_WORLD);
  }
}

std::vector<std::string> Root(int n, const Task& task, const TaskDone& done) {
  std::vector<std::string> results(n);
  std::mutex mutex;  // guards everything below but `results`
  int next = 0;
  bool stop = false;
  int failed_index = n;
  std::exception_ptr failure;
  std::deque<int> finished_here;  // by the worker thread, not yet reported
  bool worker_finished = false;

  const auto take = [&] {
    const std::lock_guard<std::mutex> lock(mutex);
    return stop || next >= n ? kStop : next++;
  };
  const auto fail = [&](int k, std::exception_ptr error) {
    const std::lock_guard<std::mutex> lock(mutex);
    stop = true;
    if (k < failed_index) {
      failed_index = k;
      failure = std::move(error);
    }
  };
  // `done` runs on the main thread only; its own exceptions fail task k.
  const auto report = [&](int k) {
    if (!done) return;
    try {
      done(k, results[k]);
    } catch (...) {
      fail(k, std::current_exception());
    }
  };
  const auto report_finished_here = [&] {
    for (;;) {
      int k = kStop;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (finished_here.empty()) return;
        k = finished_here.front();
        finished_here.pop_front();
      }
      report(k);
    }
  };

  // Each slot of `results` is written by one thread only (the one that ran
  // the task: the worker thread, or the main thread receiving it), and read
  // after that thread has published the index under `mutex` or joined.
  std::thread worker([&] {
    for (int k = take(); k != kStop; k = take()) {
      try {
        results[k] = task(k);
        const std::lock_guard<std::mutex> lock(mutex);
        finished_here.push_back(k);
      } catch (...) {
        fail(k, std::current_exception());
      }
    }
    const std::lock_guard<std::mutex> lock(mutex);
    worker_finished = true;
  });

  int active = g_size - 1;  // ranks not yet told to stop
  for (;;) {
    report_finished_here();
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (active == 0 && worker_finished) break;
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(kPollInterval);
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string message(length, '\0');
    MPI_Recv(message.data(),
             length,
             MPI_CHAR,
             status.MPI_SOURCE,
             status.MPI_TAG,
             MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG != kTagReady) {
      RAILID_CHECK(length >= kHeaderBytes, "message of " << length << " bytes");
      int k = kStop;
      std::memcpy(&k, message.data(), kHeaderBytes);
      RAILID_CHECK(k >= 0 && k < n, "task index " << k);
      if (status.MPI_TAG == kTagResult) {
        results[k] = message.substr(kHeaderBytes);
        report(k);
      } else {
        fail(k, FailureFromJson(message.substr(kHeaderBytes)));
      }
    }
    int k = take();
    MPI_Send(&k, 1, MPI_INT, status.MPI_SOURCE, kTagTask, MPI_COMM_WORLD);
    if (k == kStop) --active;
  }
  worker.join();
  report_finished_here();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace

MpiSession::MpiSession() {
  RAILID_CHECK(!g_initialised, "one MpiSession per process");
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    // "mpi": the process-wide request for MPI (the CLI's --mpi).
    throw InputError("",
                     "mpi",
                     "the MPI library does not allow threads "
                     "(MPI_THREAD_FUNNELED), which rank 0's worker needs");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  g_initialised = true;
}

MpiSession::~MpiSession() {
  MPI_Finalize();
  g_rank = 0;
  g_size = 1;
  g_initialised = false;
}

int MpiRank() { return g_rank; }
int MpiSize() { return g_size; }
bool IsRootRank() { return g_rank == kRoot; }

std::optional<std::string> ShareFromRoot(
    const std::function<std::string()>& make) {
  RAILID_CHECK(g_initialised, "ShareFromRoot outside an MpiSession");
  long long length = -1;  // -1: make() failed on rank 0
  std::string value;
  std::exception_ptr error;
  if (IsRootRank()) {
    try {
      value = make();
      if (value.size() > static_cast<std::size_t>(INT_MAX))
        throw InternalError("ShareFromRoot: over MPI's 2 GiB message size");
      length = static_cast<long long>(value.size());
    } catch (...) {
      error = std::current_exception();
    }
  }
  MPI_Bcast(&length, 1, MPI_LONG_LONG, kRoot, MPI_COMM_WORLD);
  if (error) std::rethrow_exception(error);
  if (length < 0) return std::nullopt;
  value.resize(static_cast<std::size_t>(length));
  MPI_Bcast(
      value.data(), static_cast<int>(length), MPI_CHAR, kRoot, MPI_COMM_WORLD);
  return value;
}

std::vector<std::string> MpiMap(int n, const Task& task, const TaskDone& done) {
  RAILID_CHECK(g_initialised, "MpiMap outside an MpiSession");
  RAILID_CHECK(n >= 0, "n = " << n);
  return IsRootRank() ? Root(n, task, done) : Worker(task);
}

}  // namespace railid
