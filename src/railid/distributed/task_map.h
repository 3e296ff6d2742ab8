// SPDX-License-Identifier: MIT
// "Run tasks 0..n-1, each returning a string (a serialised JSON result), and
// collect the results in index order", on threads (ThreadMap) or, in an MPI
// build, on the ranks of an MPI job (MpiMap). A task's result depends only on
// its index, never on where or when it ran, so both give the same vector;
// callers write files from it on one process (docs/distributed.md).
//
// Users: `identify batch` (one task per dataset, returning the dataset's
// railid-fit/1 document). Hook for `identify profile --mpi`: it is to call
// MpiMap with one task per chain of windows (windows warm-started from their
// neighbour stay in one task, so the chain's result does not depend on the
// rank count), each returning the chain's JSON, and merge the chains on rank
// 0 in index order exactly as its threaded path does with ThreadMap.
#ifndef RAILID_DISTRIBUTED_TASK_MAP_H_
#define RAILID_DISTRIBUTED_TASK_MAP_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace railid {

/// A task: index -> serialised result. May throw.
using Task = std::function<std::string(int)>;
/// Told of each finished task (index, result); calls never overlap. May be
/// empty. Used for progress lines.
using TaskDone = std::function<void(int, const std::string&)>;

/// Runs task(0..n-1) on `threads` threads (railid::ParallelFor) and returns
/// the results in index order. When tasks throw, the tasks not yet started
/// are skipped and the exception of the lowest-index failed task is rethrown
/// unchanged, after all threads have joined (with one thread: exactly what
/// a plain loop does). n >= 0, threads >= 1.
std::vector<std::string> ThreadMap(int n,
                                   int threads,
                                   const Task& task,
                                   const TaskDone& done = {});

#if RAILID_WITH_MPI

/// MPI_Init_thread (MPI_THREAD_FUNNELED: threads allowed, only the main
/// thread calls MPI) on construction, MPI_Finalize on destruction. One per
/// process, around everything that uses MpiMap. Throws InputError when the
/// MPI library cannot provide MPI_THREAD_FUNNELED.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

/// This process's rank in MPI_COMM_WORLD (0 when MPI is not initialised).
int MpiRank();
/// Number of ranks (1 when MPI is not initialised).
int MpiSize();
/// Rank 0: the one that prints, writes files and receives MpiMap's results.
bool IsRootRank();

/// Runs `make` on rank 0 and hands its string to every rank. On rank 0:
/// make()'s value, or its exception rethrown after the other ranks were told.
/// On the others: the value, or nullopt when make() threw on rank 0 (which
/// reports the error; they should quietly stop). Collective: every rank calls
/// it. Lets rank 0 alone validate inputs (one error message, no rank left
/// waiting when validation fails).
std::optional<std::string> ShareFromRoot(
    const std::function<std::string()>& make);

/// Runs task(0..n-1) across all ranks with dynamic load balancing: rank 0
/// hands out the next index to whichever rank asks (ranks send their result
/// with the request for more, so fast ranks take more tasks) and runs tasks
/// itself on a worker thread; its main thread only communicates. Rank 0
/// returns the results in index order (the same vector as ThreadMap), the
/// other ranks an empty vector; `done` is called on rank 0 only.
/// When a task throws on any rank, its kind (railid::InputError with file,
/// where and detail; railid::InternalError; anything else as
/// std::runtime_error) and message go to rank 0, which hands out no more
/// tasks, waits for the running ones (they cannot be interrupted), tells
/// every rank to stop and rethrows the lowest-index failure; the other ranks
/// return an empty vector. Collective: every rank calls it with the same n.
std::vector<std::string> MpiMap(int n,
                                const Task& task,
                                const TaskDone& done = {});

#endif  // RAILID_WITH_MPI

}  // namespace railid

#endif  // RAILID_DISTRIBUTED_TASK_MAP_H_
