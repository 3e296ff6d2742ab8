// SPDX-License-Identifier: MIT
#include "spectrum_commands.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "common_flags.h"
#include "output.h"
#include "progress.h"
#include "railid/core/error.h"
#include "railid/io/initial_json.h"
#include "railid/io/params_json.h"
#include "railid/io/spectrum_json.h"
#include "railid/spectrum/free_response.h"
#include "railid/spectrum/spectrum.h"
#include "railid/spectrum/stability.h"

namespace railid::cli {
namespace {

void AddRegionOptions(CLI::App* cmd, RegionOptions* o) {
  cmd->add_option("--params", o->params_path, "Parameter-set file (JSON)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--fmax",
                  o->fmax_hz,
                  "Upper end of the frequency band [Hz] (default 250)");
  cmd->add_option(
      "--re-min",
      o->re_min,
      "Left edge of the region, Re w [1/s] (default: just right of the "
      "rightmost pinch point)");
  cmd->add_option(
      "--re-max", o->re_max, "Right edge of the region, Re w [1/s]");
  cmd->add_option("--out",
                  o->out_path,
                  "Write the JSON to FILE (atomically) instead of stdout")
      ->type_name("FILE");
}

SpectrumOptions ToSpectrumOptions(const RegionOptions& o) {
  RequireInRange(o.fmax_hz, 0.0, 1e6, "--fmax", "a frequency in (0, 1e6) Hz");
  if (!std::isnan(o.re_min) && !std::isnan(o.re_max) &&
      !(o.re_min < o.re_max)) {
    throw InputError("", "--re-min", "must be less than --re-max (1/s)");
  }
  for (double x : {o.re_min, o.re_max}) {
    if (!std::isnan(x) && !std::isfinite(x)) {
      throw InputError(
          "", "--re-min/--re-max", "expected finite values in 1/s");
    }
  }
  SpectrumOptions s;
  s.fmax_hz = o.fmax_hz;
  s.re_min = o.re_min;
  s.re_max = o.re_max;
  return s;
}

void PrintModes(const Spectrum& s, const std::string& title) {
  std::fprintf(stderr, "%s\n", title.c_str());
  std::fprintf(stderr,
               "  %-16s %12s %10s %5s   %s\n",
               "mode",
               "f [Hz]",
               "zeta",
               "mult",
               "w [1/s]");
  // A near-multiple root is one row, whether the finder separated its
  // zeros or not (ClusterModes).
  bool any_split = false;
  for (const ModeCluster& c : ClusterModes(s)) {
    const CoupledMode& m = s.modes[c.members.front()];
    std::string note;
    if (c.members.size() > 1) {
      char text[96];
      std::snprintf(text,
                    sizeof text,
                    "  (%zu zeros, split %.2g 1/s)",
                    c.members.size(),
                    c.split);
      note = text;
      any_split = true;
    } else if (m.cluster) {
      note = "  (unresolved cluster)";
    } else if (c.multiplicity > 1) {
      note =
          "  (one zero of multiplicity " + std::to_string(c.multiplicity) + ")";
    }
    std::fprintf(stderr,
                 "  %-16s %12.4f %10.4f %5d   %.6g %+.6gi%s\n",
                 m.name.c_str(),
                 m.frequency_hz,
                 m.damping_ratio,
                 c.multiplicity,
                 m.w.real(),
                 m.w.imag(),
                 note.c_str());
  }
  if (any_split) {
    std::fprintf(stderr,
                 "  mult > 1: zeros within %g of each other (relative) are "
                 "one near-multiple root, shown once; the JSON lists each "
                 "zero\n",
                 kNearMultipleRelative);
  }
  std::fprintf(
      stderr,
      "  region Re [%g, %g] x Im [%g, %g] 1/s; certified count %d, found %d%s; "
      "%d evaluations\n",
      s.region.re_min,
      s.region.re_max,
      s.region.im_min,
      s.region.im_max,
      s.certified_count,
      s.found_count,
      s.certified ? "" : " (NOT certified)",
      s.evaluations);
  if (!s.certified) std::fprintf(stderr, "  %s\n", s.message.c_str());
  if (std::isfinite(s.pinch_abscissa)) {
    std::fprintf(stderr,
                 "  zeros left of the rightmost pinch point Re w = %g 1/s are "
                 "not reported "
                 "(they depend on the branch cuts)\n",
                 s.pinch_abscissa);
  }
}

}  // namespace

void RunModes(const RegionOptions& o) {
  CheckOutputPath(o.out_path, {o.params_path});
  const SpectrumOptions options = ToSpectrumOptions(o);
  const Parameters<double> p =
      WithSpeed(LoadParametersFile(o.params_path), o.speed);
  RequireWinklerFoundation(p.track, "spectrum (modes)", o.params_path);
  const Spectrum s = ComputeSpectrum(p, options);
  WriteResult(ModesToJson(s, p).dump(2) + "\n", o.out_path);
  if (!o.quiet)
    PrintModes(s,
               "identify modes: " + o.params_path +
                   ", v = " + std::to_string(p.v) + " m/s");
}

void RunStability(const StabilityCommandOptions& o) {
  CheckOutputPath(o.region.out_path, {o.region.params_path});
  StabilityOptions options;
  options.spectrum = ToSpectrumOptions(o.region);
  RequireInRange(o.v_min, -1e-300, 1e5, "--vmin", "a speed in [0, 1e5) m/s");
  RequireInRange(
      o.v_max, o.v_min, 1e5, "--vmax", "a speed above --vmin, below 1e5 m/s");
  if (o.steps < 2 || o.steps > 10000) {
    throw InputError(
        "", "--steps", std::to_string(o.steps) + ": expected 2..10000 speeds");
  }
  options.v_min = std::max(0.0, o.v_min);
  options.v_max = o.v_max;
  options.steps = o.steps;
  const Parameters<double> p = LoadParametersFile(o.region.params_path);
  ProgressLine progress("identify stability", o.region.quiet, o.verbose);
  RequireWinklerFoundation(p.track, "stability", o.region.params_path);
  const StabilityResult r =
      ComputeStability(p, options, [&](int done, int total) {
        progress.Update(std::to_string(done) + "/" + std::to_string(total) +
                            " speeds, " + FormatDuration(progress.Elapsed()) +
                            " so far",
                        /*event=*/true);
      });
  progress.Finish();
  WriteResult(StabilityToJson(r).dump(2) + "\n", o.region.out_path);
  if (o.region.quiet) return;
  for (const StabilityPoint& point : r.points) {
    std::fprintf(stderr,
                 "  v = %8.3f m/s: max Re w = %+.5g 1/s, %zu modes%s\n",
                 point.v,
                 point.max_real_part,
                 point.spectrum.modes.size(),
                 point.spectrum.certified ? "" : " (NOT certified)");
  }
  if (r.critical_speed) {
    std::fprintf(stderr, "  critical speed %.4f m/s\n", *r.critical_speed);
  } else {
    std::fprintf(stderr,
                 "  no mode reaches Re w = 0 between %g and %g m/s\n",
                 options.v_min,
                 options.v_max);
  }
}

void RunFree(const FreeCommandOptions& o) {
  CheckOutputPath(o.region.out_path, {o.region.params_path, o.initial_path});
  const SpectrumOptions options = ToSpectrumOptions(o.region);
  RequireInRange(
      o.duration, 0.0, 1e4, "--duration", "a duration in (0, 1e4) s");
  RequireInRange(o.rate, 0.0, 1e7, "--rate", "a sample rate in (0, 1e7) Hz");
  if (o.duration * o.rate > 1e6) {
    throw InputError(
        "", "--duration/--rate", "more than 1e6 samples requested");
  }
  const Parameters<double> p =
      WithSpeed(LoadParametersFile(o.region.params_path), o.region.speed);
  RequireWinklerFoundation(p.track, "free-response", o.region.params_path);
  const InitialConditions initial = LoadInitialConditionsFile(o.initial_path);
  const Spectrum s = ComputeSpectrum(p, options);
  const FreeResponse r = ComputeFreeResponse(p, s, initial, o.duration, o.rate);
  WriteResult(FreeResponseToJson(r, s).dump(1) + "\n", o.region.out_path);
  if (!o.region.quiet) {
    std::fprintf(stderr,
                 "identify free: %d modal terms, initial-condition residual "
                 "%.2e, %zu samples\n",
                 r.modal_terms,
                 r.initial_condition_residual,
                 r.time.size());
  }
}

void AddSpectrumCommands(CLI::App& app) {
  auto modes = std::make_shared<RegionOptions>();
  CLI::App* cmd =
      app.add_subcommand("modes",
                         "Every complex eigenfrequency in a band, certified by "
                         "a winding count (railid-modes/1)");
  AddRegionOptions(cmd, modes.get());
  AddQuietFlag(cmd, &modes->quiet);
  AddSpeedOption(cmd, &modes->speed);
  cmd->callback([modes]() { RunModes(*modes); });

  auto stability = std::make_shared<StabilityCommandOptions>();
  cmd = app.add_subcommand("stability",
                           "Modes versus speed (root locus) and the critical "
                           "speed (railid-stability/1)");
  AddRegionOptions(cmd, &stability->region);
  AddQuietVerboseFlags(cmd, &stability->region.quiet, &stability->verbose);
  cmd->add_option("--vmin", stability->v_min, "First speed [m/s]")->required();
  cmd->add_option("--vmax", stability->v_max, "Last speed [m/s]")->required();
  cmd->add_option(
      "--steps", stability->steps, "Speeds on the grid (default 11)");
  cmd->callback([stability]() { RunStability(*stability); });

  auto free = std::make_shared<FreeCommandOptions>();
  cmd = app.add_subcommand(
      "free", "The paper's closed-form free response (railid-free/1)");
  AddRegionOptions(cmd, &free->region);
  AddQuietFlag(cmd, &free->region.quiet);
  AddSpeedOption(cmd, &free->region.speed);
  cmd->add_option("--initial",
                  free->initial_path,
                  "Initial conditions (railid-initial/1)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--duration", free->duration, "Duration [s]")->required();
  cmd->add_option("--rate", free->rate, "Sample rate [Hz]")->required();
  cmd->callback([free]() { RunFree(*free); });
}

}  // namespace railid::cli
