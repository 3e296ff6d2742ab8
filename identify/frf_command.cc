// SPDX-License-Identifier: MIT
#include "frf_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <string>

#include "common_flags.h"
#include "output.h"
#include "railid/core/error.h"
#include "railid/io/params_json.h"
#include "railid/io/response_json.h"
#include "railid/response/frf.h"

namespace railid::cli {

void RunFrf(const FrfOptions& o) {
  CheckOutputPath(o.out_path, {o.params_path});
  std::vector<double> f = o.frequencies;
  const bool range = o.n > 0 || o.f_min != 0.0 || o.f_max != 0.0;
  if (range == !f.empty()) {
    throw InputError(
        "",
        "--freq",
        "give either --freq F1,F2,... or --fmin, --fmax and --n (Hz)");
  }
  if (range) {
    RequireInRange(o.f_min, 0.0, 1e6, "--fmin", "a frequency in (0, 1e6) Hz");
    RequireInRange(o.f_max,
                   o.f_min - 1e-300,
                   1e6,
                   "--fmax",
                   "a frequency >= --fmin, below 1e6 Hz");
    if (o.n < 1 || o.n > 1000000)
      throw InputError(
          "", "--n", std::to_string(o.n) + ": expected 1..1e6 points");
    for (int k = 0; k < o.n; ++k)
      f.push_back(o.n == 1 ? o.f_min
                           : o.f_min + (o.f_max - o.f_min) * k / (o.n - 1));
  }
  for (double x : f)
    RequireInRange(x, 0.0, 1e6, "--freq", "frequencies in (0, 1e6) Hz");
  const Parameters<double> p =
      WithSpeed(LoadParametersFile(o.params_path), o.speed);
  RequireWinklerFoundation(p.track, "FRF", o.params_path);
  if (!(p.v > 0.0)) {
    throw InputError(
        o.params_path,
        "/v",
        "0 m/s: the response to a rail irregularity needs the vehicle to move; "
        "expected v > 0 m/s");
  }
  const CoupledModel model = BuildCoupledModel(p);
  std::vector<FrequencyResponse> responses;
  for (double x : f) {
    responses.push_back(ComputeFrequencyResponse(model, x));
    if (!responses.back().ok) {
      throw InputError(o.params_path,
                       "/track",
                       "the track has no decaying response at " +
                           std::to_string(x) +
                           " Hz (a root of P on Re lambda = 0: undamped "
                           "track?); expected k > 0");
    }
  }
  WriteResult(FrequencyResponsesToJson(responses, p).dump(2) + "\n",
              o.out_path);
  if (!o.quiet) {
    // The largest contact-force response, to see at a glance where the
    // system resonates.
    std::size_t peak = 0;
    for (std::size_t k = 1; k < responses.size(); ++k) {
      if (std::abs(responses[k].contact_force[0]) >
          std::abs(responses[peak].contact_force[0]))
        peak = k;
    }
    std::fprintf(stderr,
                 "identify frf: %zu frequencies %g-%g Hz at v = %g m/s; "
                 "largest |H_F1| %.4g N/m at %g Hz\n",
                 responses.size(),
                 f.front(),
                 f.back(),
                 p.v,
                 std::abs(responses[peak].contact_force[0]),
                 responses[peak].frequency_hz);
  }
}

void AddFrfCommand(CLI::App& app) {
  auto o = std::make_shared<FrfOptions>();
  CLI::App* cmd = app.add_subcommand("frf",
                                     "Exact frequency responses to a harmonic "
                                     "rail irregularity (railid-frf/1)");
  cmd->add_option("--params", o->params_path, "Parameter-set file (JSON)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--freq", o->frequencies, "Frequencies [Hz], comma separated")
      ->delimiter(',');
  cmd->add_option("--fmin", o->f_min, "First frequency [Hz] of a linear grid");
  cmd->add_option("--fmax", o->f_max, "Last frequency [Hz] of a linear grid");
  cmd->add_option("--n", o->n, "Points of the linear grid");
  cmd->add_option("--out",
                  o->out_path,
                  "Write the JSON to FILE (atomically) instead of stdout")
      ->type_name("FILE");
  AddQuietFlag(cmd, &o->quiet);
  AddSpeedOption(cmd, &o->speed);
  cmd->callback([o]() { RunFrf(*o); });
}

}  // namespace railid::cli
