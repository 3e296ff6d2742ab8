// SPDX-License-Identifier: MIT
#include "batch_command.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fit_options.h"
#include "railid/core/error.h"
#include "railid/workflows/batch.h"
#include "railid/distributed/task_map.h"
#include "railid/io/batch_json.h"
#include "railid/io/json_input.h"

namespace railid::cli {
namespace {

struct BatchCommandOptions {
  std::string list_path;
  std::string out_dir;
  FitArguments fit;
  int threads = 1;
  bool threads_given = false;  // -j on the command line
  bool mpi = false;
  bool quiet = false;
};

using Clock = std::chrono::steady_clock;

// The library's option fields -> the flags: the fit's, and PlanBatch's and
// WriteBatch's "out_dir", also on an error that names an output file.
InputError BatchFlags(const InputError& error) {
  if (error.where() == "out_dir")
    return InputError(error.file(), "--out", error.detail());
  return WithFlags(error, FitFieldFlags());
}

template <typename F>
auto WithBatchFlags(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw BatchFlags(e);
  }
}

// "1 dataset", "3 datasets".
std::string Count(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// One line per finished dataset, on the process that writes (stderr).
TaskDone Progress(const BatchCommandOptions& a, const BatchPlan& plan) {
  if (a.quiet) return {};
  auto finished = std::make_shared<int>(0);
  return [&plan, finished](int k, const std::string& fit_document) {
    const nlohmann::json fit = ParseJsonText(fit_document, "fit result");
    std::fprintf(stderr,
                 "identify batch: [%d/%zu] %s: %s, %d iterations\n",
                 ++*finished,
                 plan.entries.size(),
                 plan.entries[k].dataset.c_str(),
                 ToString(BatchStatusOfTermination(
                     fit.at("termination").get<std::string>())),
                 fit.at("iterations").get<int>());
  };
}

void Finish(const BatchCommandOptions& a,
            const BatchPlan& plan,
            const std::vector<std::string>& fits,
            uint64_t seed,
            Clock::time_point start) {
  const nlohmann::ordered_json summary = BatchSummaryToJson(plan, fits, seed);
  WithBatchFlags([&] { WriteBatch(plan, fits, summary); });
  if (!a.quiet) {
    std::fprintf(stderr,
                 "identify batch: %s, %d converged, %d not explained by "
                 "the model (not results), %.2f s; results in %s\n",
                 Count(fits.size(), "dataset").c_str(),
                 summary.at("converged").get<int>(),
                 summary.at("not_explained").get<int>(),
                 std::chrono::duration<double>(Clock::now() - start).count(),
                 a.out_dir.c_str());
  }
}

void AnnouncePlan(const BatchCommandOptions& a, const BatchPlan& plan, const char* how) {
  if (a.quiet) return;
  std::fprintf(stderr,
               "identify batch: %s: %s validated; fitting %s\n",
               a.list_path.c_str(),
               Count(plan.entries.size(), "dataset").c_str(),
               how);
}

#if RAILID_WITH_MPI
// Rank 0 validates options and inputs alone and hands the plan to the other
// ranks; all fit; rank 0 alone reports and writes.
void RunMpi(const BatchCommandOptions& a, Clock::time_point start) {
  MpiSession session;
  const std::optional<std::string> shared = ShareFromRoot([&] {
    if (a.threads_given) {
      throw InputError("",
                       "-j",
                       "-j and --mpi exclude each other: with MPI, start one "
                       "rank per core (mpirun -np P)");
    }
    ToFitOptions(a.fit);
    const BatchPlan plan = WithBatchFlags(
        [&] { return PlanBatch(a.list_path, a.out_dir, a.fit.start); });
    const std::string how = "on " + Count(MpiSize(), "MPI rank");
    AnnouncePlan(a, plan, how.c_str());
    return BatchPlanToJson(plan);
  });
  if (!shared) return;  // rank 0 reports the error
  const BatchPlan plan = BatchPlanFromJson(*shared);
  const FitOptions options = ToFitOptions(a.fit);
  const std::vector<std::string> fits = MpiMap(
      static_cast<int>(plan.entries.size()),
      [&](int k) {
        return WithBatchFlags([&] { return FitBatchEntry(plan, k, options); });
      },
      IsRootRank() ? Progress(a, plan) : TaskDone());
  if (IsRootRank()) Finish(a, plan, fits, options.seed, start);
}
#endif

void RunBatch(const BatchCommandOptions& a) {
  const Clock::time_point start = Clock::now();
  if (a.mpi) {
#if RAILID_WITH_MPI
    RunMpi(a, start);
    return;
#else
    throw InputError("",
                     "--mpi",
                     "this identify was built without MPI (configure with "
                     "-DRAILID_WITH_MPI=ON)");
#endif
  }
  if (a.threads < 1 || a.threads > 256) {
    throw InputError(
        "", "-j", std::to_string(a.threads) + ": expected 1..256 threads");
  }
  const FitOptions options = ToFitOptions(a.fit);
  const BatchPlan plan = WithBatchFlags(
      [&] { return PlanBatch(a.list_path, a.out_dir, a.fit.start); });
  const std::string how = "on " + Count(a.threads, "thread");
  AnnouncePlan(a, plan, how.c_str());
  const std::vector<std::string> fits = ThreadMap(
      static_cast<int>(plan.entries.size()),
      a.threads,
      [&](int k) {
        return WithBatchFlags([&] { return FitBatchEntry(plan, k, options); });
      },
      Progress(a, plan));
  Finish(a, plan, fits, options.seed, start);
}

}  // namespace

void AddBatchCommand(CLI::App& app) {
  auto a = std::make_shared<BatchCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Fit every dataset of a list (one path per line) into a folder: "
      "<stem>.fit.json (railid-fit/1) each and batch.json (railid-batch/1)");
  cmd->add_option("list", a->list_path, "Dataset list (text file)")
      ->required()
      ->type_name("LIST.txt");
  cmd->add_option("--out", a->out_dir, "Output folder (created if missing)")
      ->required()
      ->type_name("DIR");
  CLI::Option* threads = cmd->add_option(
      "-j,--threads", a->threads, "Datasets fitted at once (default 1)");
  cmd->add_flag("--mpi",
                a->mpi,
                "Distribute the datasets over the ranks of an MPI job "
                "(mpirun -np P identify batch ... --mpi)");
  AddFitArguments(*cmd, a->fit);
  cmd->add_flag("-q,--quiet", a->quiet, "Nothing on stderr but errors");
  cmd->callback([a, threads]() {
    a->threads_given = threads->count() > 0;
    RunBatch(*a);
  });
}

}  // namespace railid::cli
