// SPDX-License-Identifier: MIT
#include "profile_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common_flags.h"
#include "fit_options.h"
#include "option_names.h"
#include "output.h"
#include "progress.h"
#include "railid/core/error.h"
#include "railid/distributed/task_map.h"
#include "railid/identification/line_profile.h"
#include "railid/io/atomic_file.h"
#include "railid/io/dataset_json.h"
#include "railid/io/line_profile_json.h"

namespace railid::cli {
namespace {

// More threads than this is a typing error, not a machine.
constexpr int kMaxThreads = 1024;

// The library's option fields -> the flags of this command.
const FieldFlags& ProfileFlags() {
  static const FieldFlags flags = {{"window", "--window"},
                                   {"step", "--step"},
                                   {"chain", "--chain"},
                                   {"free", "--free"},
                                   {"band_hz", "--band"},
                                   {"global_evaluations", "--evaluations"}};
  return flags;
}

template <typename F>
auto WithProfileFlags(F&& f) -> decltype(f()) {
  return CallWithFlags(ProfileFlags(), std::forward<F>(f));
}

struct ProfileCommandOptions {
  std::string dataset_path;
  double window = 100.0;
  double step = 50.0;
  int chain = 8;
  std::vector<std::string> free;
  std::string method = "local";
  std::vector<double> band;
  int evaluations = 400;
  uint64_t seed = 1;
  double poor_nrmse = 0.3;
  bool no_fallback = false;
  bool no_check = false;
  int threads = 1;
  std::string out_path;
  std::string plot_dir;
  bool verbose = false;
  bool quiet = false;
  bool mpi = false;
};

#if RAILID_WITH_MPI
// Every rank loads the dataset (a shared filesystem) and fits the chains
// rank 0 hands out; rank 0 alone validates first (one error message), then
// merges the chains in order and writes: the bytes -j 1 writes.
void RunMpi(const ProfileCommandOptions& a,
            const LineProfileOptions& o,
            const DatasetLoadOptions& load) {
  if (!a.plot_dir.empty()) {
    throw InputError("",
                     "--plot",
                     "not with --mpi: draw the written result with "
                     "tools/plot_profile.py");
  }
  MpiSession session;
  const std::optional<std::string> validated = ShareFromRoot([&] {
    const Dataset dataset = LoadDatasetFile(a.dataset_path, load);
  RequireWinklerFoundation(
      dataset.params.track, "profile", a.dataset_path, "/params");
    WithProfileFlags([&] { return PlanLineProfile(dataset, o); });
    return std::string();
  });
  if (!validated) return;  // rank 0 reports the error
  const Dataset dataset = LoadDatasetFile(a.dataset_path, load);
  RequireWinklerFoundation(
      dataset.params.track, "profile", a.dataset_path, "/params");
  const ProfilePlan plan =
      WithProfileFlags([&] { return PlanLineProfile(dataset, o); });
  const int windows = static_cast<int>(plan.windows.size());
  const int chains = ChainCount(windows, o.chain);
  if (IsRootRank() && !a.quiet) {
    std::fprintf(stderr,
                 "identify profile: %s: %d windows in %d chains on %d MPI "
                 "ranks\n",
                 a.dataset_path.c_str(),
                 windows,
                 chains,
                 MpiSize());
  }
  int done = 0;
  const std::vector<std::string> parts = MpiMap(
      chains,
      [&](int c) {
        return WithProfileFlags(
            [&] { return FitChainToJsonText(dataset, plan, c, o); });
      },
      [&](int c, const std::string&) {
        if (a.quiet) return;
        std::fprintf(stderr,
                     "identify profile: chain %d/%d (#%d) done\n",
                     ++done,
                     chains,
                     c);
      });
  if (!IsRootRank()) return;
  const nlohmann::ordered_json result =
      LineProfileFromChainTexts(plan, o, dataset, parts);
  WriteResult(result.dump(2) + "\n", a.out_path);
}
#endif

void RunProfile(const ProfileCommandOptions& a) {
  CheckOutputPath(a.out_path, {a.dataset_path});
  LineProfileOptions o;
  o.window = a.window;
  o.step = a.step;
  o.chain = a.chain;
  o.fit.free = a.free;
  if (a.method == "local") {
    o.fit.method = FitMethod::kLocal;
  } else if (a.method == "global") {
    o.fit.method = FitMethod::kGlobal;
  } else {
    throw InputError("",
                     "--method",
                     "\"" + a.method +
                         "\": expected local (each chain starts from the "
                         "dataset's values) or global (from a global search)");
  }
  o.fit.band_hz = BandArgument(a.band);
  o.fit.global_evaluations = a.evaluations;
  o.fit.seed = a.seed;
  o.fit.check_plausibility = !a.no_check;
  WithProfileFlags([&] { o.fit.Validate(); });
  RequireInRange(a.poor_nrmse, 0.0, 1e3, "--poor-nrmse", "0 < nrmse [-]");
  o.poor_nrmse = a.poor_nrmse;
  o.fallback = !a.no_fallback;
  if (a.threads < 1 || a.threads > kMaxThreads) {
    throw InputError("",
                     "-j",
                     std::to_string(a.threads) + ": expected 1.." +
                         std::to_string(kMaxThreads) + " threads");
  }
  DatasetLoadOptions load;
  load.allow_missing_samples = true;
  if (a.mpi) {
#if RAILID_WITH_MPI
    RunMpi(a, o, load);
    return;
#else
    throw InputError("",
                     "--mpi",
                     "this identify was built without MPI (configure with "
                     "-DRAILID_WITH_MPI=ON)");
#endif
  }
  const Dataset dataset = LoadDatasetFile(a.dataset_path, load);
  RequireWinklerFoundation(
      dataset.params.track, "profile", a.dataset_path, "/params");
  if (!a.quiet) {
    std::fprintf(
        stderr,
        "identify profile: %s: %zu samples per wheel at %g Hz, v = "
        "%g m/s, x = %g-%g m\n",
        a.dataset_path.c_str(),
        dataset.record.size(),
        dataset.record.sample_rate,
        dataset.params.v,
        dataset.record.x0,
        dataset.record.x0 + dataset.params.v *
                                static_cast<double>(dataset.record.size()) /
                                dataset.record.sample_rate);
  }
  ProgressLine progress("identify profile", a.quiet, a.verbose);
  const LineProfileSummary s = WithProfileFlags([&] {
    return FitLineProfile(dataset, o, a.threads, [&](const std::string& line) {
      progress.Update(line, /*event=*/true);
    });
  });
  progress.Finish();
  const nlohmann::ordered_json result = LineProfileToJson(s, o, dataset);
  if (!a.plot_dir.empty()) std::filesystem::create_directories(a.plot_dir);
  WriteResult(result.dump(2) + "\n", a.out_path);
  if (!a.quiet) {
    std::fprintf(stderr,
                 "identify profile: %zu windows (%d ok, of which %d not "
                 "explained; %d bad data, %d "
                 "failed, %d global fallbacks) in %.2f s on %d thread%s, "
                 "%.3g windows/s; %.6g m dropped at the end\n",
                 s.windows.size(),
                 s.ok,
                 s.not_explained,
                 s.bad_data,
                 s.failed,
                 s.fallbacks,
                 s.time_s,
                 s.threads,
                 s.threads == 1 ? "" : "s",
                 static_cast<double>(s.windows.size()) / s.time_s,
                 s.plan.dropped_tail_m);
  }
  if (!a.plot_dir.empty()) {
    const std::string result_path = a.plot_dir + "/profile.json";
    WriteFileAtomically(result_path, result.dump(2) + "\n");
    const std::string command = std::string("/usr/bin/python3 ") +
                                RAILID_TOOLS_DIR + "/plot_profile.py '" +
                                result_path + "' --out '" + a.plot_dir + "'";
    if (std::system(command.c_str()) != 0) {
      throw InputError("",
                       "--plot",
                       "tools/plot_profile.py failed to draw into " +
                           a.plot_dir +
                           " (matplotlib from /usr/bin/python3 is needed)");
    }
    if (!a.quiet) {
      std::fprintf(
          stderr, "identify profile: plot in %s\n", a.plot_dir.c_str());
    }
  }
}

}  // namespace

void AddProfileCommand(CLI::App& app) {
  auto a = std::make_shared<ProfileCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "profile",
      "Track parameters along the line, one fit per window of a long record "
      "(railid-dataset/1 in, railid-line-profile/1 out)");
  cmd->add_option("dataset", a->dataset_path, "Dataset file (JSON)")
      ->required()
      ->type_name("DATASET");
  cmd->add_option("--window", a->window, "Window length along the track [m]")
      ->capture_default_str();
  cmd->add_option("--step", a->step, "Distance between window starts [m]")
      ->capture_default_str();
  cmd->add_option("--chain",
                  a->chain,
                  "Windows per warm-start chain (the parallel task)")
      ->capture_default_str();
  cmd->add_option(
         "--free", a->free, "Parameters to fit (paper names), e.g. s,k")
      ->delimiter(',');
  cmd->add_option("--method",
                  a->method,
                  "Start of each chain: local (dataset's values) or global")
      ->capture_default_str();
  cmd->add_option("--band", a->band, "Residual band F_LO,F_HI [Hz]")
      ->delimiter(',');
  cmd->add_option("--evaluations",
                  a->evaluations,
                  "Budget of each global search (chain starts, fallbacks)")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the global search")
      ->capture_default_str();
  cmd->add_option("--poor-nrmse",
                  a->poor_nrmse,
                  "A local fit with a larger nrmse is rerun globally [-]")
      ->capture_default_str();
  cmd->add_flag(
      "--no-fallback", a->no_fallback, "Never rerun poor fits globally");
  AddNoCheckFlag(*cmd, a->no_check);
  cmd->add_option("-j,--threads", a->threads, "Threads (chains in parallel)")
      ->capture_default_str();
  cmd->add_option("--out", a->out_path, "Write the result to FILE (atomically)")
      ->type_name("FILE");
  cmd->add_option(
         "--plot", a->plot_dir, "Write profile.json and profile.png to DIR")
      ->type_name("DIR");
  cmd->add_flag("--mpi",
                a->mpi,
                "Distribute the chains over the ranks of an MPI job "
                "(mpirun -np P identify profile ... --mpi; MPI build only)");
  AddQuietVerboseFlags(cmd, &a->quiet, &a->verbose);
  cmd->callback([a]() { RunProfile(*a); });
}

}  // namespace railid::cli
