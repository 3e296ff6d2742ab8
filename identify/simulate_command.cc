// SPDX-License-Identifier: MIT
#include "simulate_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common_flags.h"
#include "option_names.h"
#include "output.h"
#include "progress.h"
#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/data/band.h"
#include "railid/fe/fe_support.h"
#include "railid/io/dataset_json.h"
#include "railid/io/fe_support_json.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"

namespace railid::cli {
namespace {

struct SimulateCommandOptions {
  std::string params_path;
  std::string irregularity_path;
  std::string engine = "exact";
  std::string support;       // "" (default), continuous, discrete
  std::string contact;       // "" (default), linear, hertz
  std::string support_path;  // railid-fe-support/1 file
  double duration = 10.0;
  double rate = 2048.0;
  std::vector<double> x0;        // empty or one value
  std::vector<double> speed;     // empty or one value: overrides v
  std::vector<std::string> set;  // NAME=VALUE overrides
  std::string noise = "0";
  uint64_t seed = 1;
  int oversampling = 2;
  std::vector<double> dx;
  std::string description;
  std::vector<std::string> free;
  std::vector<double> band;
  std::string out_path;
  std::string before = "zero";
  bool strict = false;
  bool quiet = false;
  bool verbose = false;
};

// "FE: simulated 2.31 of 7.85 s (the record starts at 1.2 s), 29 %, 25 s
// so far, ETA 61 s".
std::string FeProgressText(const FeProgress& at, double elapsed_s) {
  const double done = at.total > 0.0 ? at.simulated / at.total : 1.0;
  const double eta = done > 0.0 ? elapsed_s * (1.0 - done) / done : NAN;
  char text[200];
  std::snprintf(text,
                sizeof text,
                "FE: simulated %.3f of %.3f s (the record starts at %.3f s), "
                "%.0f %%, %s so far, ETA %s",
                at.simulated,
                at.total,
                at.lead_in,
                100.0 * done,
                FormatDuration(elapsed_s).c_str(),
                done > 0.0 ? FormatDuration(eta).c_str() : "?");
  return text;
}

// The flag of each SimulateOptions field that names an error.
const FieldFlags kSimulateFlags = {{"sample_rate", "--rate"},
                                   {"duration", "--duration"},
                                   {"noise_sigma", "--noise"},
                                   {"noise_relative", "--noise"},
                                   {"oversampling", "--oversampling"},
                                   {"x0", "--x0"},
                                   {"profile_dx", "--dx"},
                                   {"free", "--free"},
                                   {"band_hz", "--band"},
                                   {"fe_support", "--support"},
                                   {"fe_contact", "--contact"}};

// Simulate with its errors naming the flags instead of the fields.
SimulationResult SimulateNamingFlags(const Parameters<double>& p,
                                     const std::string& params_file,
                                     const IrregularityInput& irregularity,
                                     const std::string& irregularity_file,
                                     const SimulateOptions& o) {
  try {
    return Simulate(p, params_file, irregularity, irregularity_file, o);
  } catch (const InputError& e) {
    throw WithFlags(e, kSimulateFlags);
  }
}

// "150" (N) or "2%" (of the dynamic rms).
void ParseNoise(const std::string& text, SimulateOptions* o) {
  std::string number = text;
  const bool relative = !number.empty() && number.back() == '%';
  if (relative) number.pop_back();
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (number.empty() || used != number.size() || !std::isfinite(x) || x < 0.0) {
    throw InputError(
        "",
        "--noise",
        "\"" + text +
            "\": expected a standard deviation in N (\"150\") or "
            "a percentage of the dynamic force rms (\"2%\"), >= 0");
  }
  if (relative) {
    o->noise_relative = x / 100.0;
  } else {
    o->noise_sigma = x;
  }
}

// The engine and, for the finite-element one, its support and contact.
void ParseEngine(const SimulateCommandOptions& a,
                 const Parameters<double>& p,
                 SimulateOptions* o) {
  if (a.engine != "exact" && a.engine != "fe") {
    throw InputError("",
                     "--engine",
                     "\"" + a.engine +
                         "\": expected \"exact\" (frequency domain) or "
                         "\"fe\" (finite-element track, time domain)");
  }
  const bool fe = a.engine == "fe";
  for (const auto& [option, value] :
       {std::pair<std::string, std::string>{"--support", a.support},
        {"--contact", a.contact},
        {"--support-file", a.support_path}}) {
    if (!fe && !value.empty()) {
      throw InputError("",
                       option,
                       "belongs to the finite-element engine; expected "
                       "--engine fe as well");
    }
  }
  if (!fe) return;
  o->engine = SimulationEngine::kFe;
  if (!a.support.empty() && a.support != "continuous" &&
      a.support != "discrete") {
    throw InputError("",
                     "--support",
                     "\"" + a.support +
                         "\": expected \"continuous\" (the parameter set's "
                         "Winkler foundation) or \"discrete\" (rail seats "
                         "every 0.6 m, Zhai's values)");
  }
  if (!a.contact.empty() && a.contact != "linear" && a.contact != "hertz") {
    throw InputError("",
                     "--contact",
                     "\"" + a.contact +
                         "\": expected \"linear\" (sH, kH) or \"hertz\" "
                         "(C_H delta^3/2 with loss of contact)");
  }
  o->fe_contact =
      a.contact == "hertz" ? FeContactLaw::kHertz : FeContactLaw::kLinear;
  if (!a.support_path.empty()) {
    o->fe_support = LoadFeSupportFile(a.support_path, p);
    if (!a.support.empty() && a.support != ToString(o->fe_support->type)) {
      throw InputError(a.support_path,
                       "/type",
                       std::string("\"") + ToString(o->fe_support->type) +
                           "\" contradicts --support " + a.support +
                           "; expected the same support type (or no "
                           "--support)");
    }
  } else if (a.support == "discrete") {
    o->fe_support = DiscreteSupport();
  } else {
    o->fe_support = ContinuousSupport(p);
  }
}

void RunSimulate(const SimulateCommandOptions& a) {
  std::vector<std::string> inputs = {a.params_path, a.irregularity_path};
  if (!a.support_path.empty()) inputs.push_back(a.support_path);
  CheckOutputPath(a.out_path, inputs);
  SimulateOptions o;
  o.duration = a.duration;
  o.sample_rate = a.rate;
  if (!a.x0.empty()) o.x0 = a.x0[0];
  ParseNoise(a.noise, &o);
  o.noise_seed = a.seed;
  if (a.before != "zero" && a.before != "refuse") {
    throw InputError("",
                     "--before",
                     "\"" + a.before +
                         "\": expected \"zero\" (r = 0 before the profile's "
                         "first point) or \"refuse\"");
  }
  o.before = a.before == "zero" ? BeforeProfile::kZero : BeforeProfile::kRefuse;
  o.oversampling = a.oversampling;
  if (!a.dx.empty()) o.profile_dx = a.dx[0];
  o.description = a.description;
  o.free = a.free;
  if (!a.band.empty()) {
    if (a.band.size() != 2)
      throw InputError(
          "", "--band", "expected two frequencies F_LO,F_HI in Hz");
    o.band_hz = std::array<double, 2>{a.band[0], a.band[1]};
    if (CheckBand(*o.band_hz, a.rate) != BandFault::kNone) {
      throw InputError("",
                       "--band",
                       FormatNumber(a.band[0]) + "," + FormatNumber(a.band[1]) +
                           " Hz: expected 0 <= F_LO < F_HI <= " +
                           FormatNumber(a.rate / 2.0) +
                           " Hz (the Nyquist frequency of --rate " +
                           FormatNumber(a.rate) + " Hz)");
    }
  }
  Parameters<double> p = LoadParametersFile(a.params_path);
  RequireWinklerFoundation(p.track, "simulate (exact and fe)", a.params_path);
  p = ApplyParameterOverrides(p, a.set, "--set");
  p = WithSpeed(p, a.speed);
  ParseEngine(a, p, &o);
  const IrregularityInput irregularity =
      LoadIrregularityFile(a.irregularity_path);
  if (o.description.empty()) {
    std::string engine = "exact engine";
    if (o.engine == SimulationEngine::kFe) {
      engine = std::string("fe engine, ") + ToString(o.fe_support->type) +
               " support" +
               (a.support_path.empty() ? "" : " (" + a.support_path + ")") +
               ", " + ToString(o.fe_contact) + " contact";
    }
    o.description = "Synthetic record (identify simulate, " + engine + ") of " +
                    a.params_path + " on " + a.irregularity_path;
  }
  ProgressLine progress("identify simulate", a.quiet, a.verbose);
  if (progress.enabled() && o.engine == SimulationEngine::kFe) {
    o.fe_progress = [&progress](const FeProgress& at) {
      progress.Update(FeProgressText(at, progress.Elapsed()));
    };
  }
  const SimulationResult r = SimulateNamingFlags(
      p, a.params_path, irregularity, a.irregularity_path, o);
  progress.Finish();
  const Dataset& d = r.dataset;
  if (r.min_contact.force < 0.0) {
    char what[320];
    std::snprintf(what,
                  sizeof what,
                  "the record is tensile: wheel %d pulls on the rail with "
                  "%.4g kN at t = %.6g s (x0 + v t = %.6g m); the linear "
                  "Hertz contact is invalid there (a real wheel lifts off)",
                  r.min_contact.wheel,
                  -r.min_contact.force / 1e3,
                  r.min_contact.t,
                  d.record.x0 + p.v * r.min_contact.t);
    if (a.strict)
      throw InputError("",
                       "--strict",
                       std::string(what) +
                           "; expected a compressive record (lower the "
                           "irregularity or the speed, or drop --strict)");
    // Printed even with --quiet: the dataset is outside the model's validity.
    std::cerr << "identify simulate: warning: " << what << "\n";
  }
  if (!a.quiet) {
    for (const std::string& note : r.notes)
      std::cerr << "identify simulate: note: " << note << "\n";
    std::fprintf(stderr,
                 "identify simulate: %zu samples per wheel at %g Hz (%g s), "
                 "carbody centre from x0 = %.6g m at v = %g m/s\n",
                 d.record.size(),
                 d.record.sample_rate,
                 d.record.duration(),
                 d.record.x0,
                 p.v);
    std::fprintf(stderr,
                 "  lead-in %.3f s (decay rate %.4g 1/s, set by %s); "
                 "irregularity over [%.6g, %.6g] m, %zu points every %.6g m\n",
                 r.lead_in.seconds,
                 r.lead_in.decay_rate,
                 r.lead_in.limited_by.c_str(),
                 r.span[0],
                 r.span[1],
                 d.irregularity->values.size(),
                 d.irregularity->dx);
    if (r.fe) {
      const FeRecord& fe = *r.fe;
      const FeDiscretisation& d = fe.discretisation;
      std::fprintf(stderr,
                   "  finite elements: %s support, %s contact; element %.4g m "
                   "(shortest wavelength %.4g m at f_max %g Hz), dt %.4g s "
                   "(%d steps per sample), window %.4g m (%d DOFs, margin %.3g "
                   "m, absorbers 2 x %.3g m)\n",
                   ToString(o.fe_support->type),
                   ToString(o.fe_contact),
                   d.element_size,
                   d.shortest_wavelength,
                   d.max_frequency,
                   d.time_step,
                   d.substeps,
                   fe.window_length,
                   fe.dofs,
                   d.margin,
                   d.absorber_length);
      std::fprintf(stderr,
                   "  %ld time steps from the static start, %d "
                   "factorisations; smallest contact force %.6g N%s\n",
                   fe.steps,
                   fe.factorisations,
                   fe.min_contact_force,
                   fe.contact_loss_steps > 0
                       ? (", contact lost at " +
                          std::to_string(fe.contact_loss_steps) + " steps")
                             .c_str()
                       : "");
      std::fprintf(stderr,
                   "  dynamic force rms %.6g N, noise sigma %.6g N\n",
                   r.dynamic_rms,
                   r.noise_sigma);
    } else {
      std::fprintf(stderr,
                   "  FFT window %zu samples, %d exact evaluations of H(f); "
                   "dynamic force rms %.6g N, noise sigma %.6g N; smallest "
                   "contact force %.6g N (wheel %d, t = %.6g s)\n",
                   r.fft_size,
                   r.frf_evaluations,
                   r.dynamic_rms,
                   r.noise_sigma,
                   r.min_contact.force,
                   r.min_contact.wheel,
                   r.min_contact.t);
    }
  }
  WriteResult(DatasetToJson(d).dump() + "\n", a.out_path);
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto a = std::make_shared<SimulateCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Synthesise a wheel-rail force record for a rail irregularity "
      "(railid-dataset/1)");
  cmd->add_option("--params", a->params_path, "Parameter-set file (JSON)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--irregularity",
                  a->irregularity_path,
                  "Irregularity: a sampled profile or a generator spec (JSON, "
                  "docs/irregularity.md)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--engine",
                  a->engine,
                  "exact (frequency domain) or fe (finite-element track, "
                  "Newmark time stepping; docs/fe-engine.md)")
      ->capture_default_str();
  cmd->add_option("--support",
                  a->support,
                  "fe: continuous (the parameter set's s, k; default) or "
                  "discrete (rail seats, Zhai's values)");
  cmd->add_option("--contact",
                  a->contact,
                  "fe: linear (sH, kH; default) or hertz (C_H delta^3/2, "
                  "loss of contact)");
  cmd->add_option("--support-file",
                  a->support_path,
                  "fe: support description (railid-fe-support/1: values, "
                  "segments along the track)")
      ->type_name("FILE");
  AddSpeedOption(cmd, &a->speed);
  cmd->add_option("--duration", a->duration, "Record length T [s]")
      ->capture_default_str();
  cmd->add_option("--rate", a->rate, "Sample rate [Hz]")->capture_default_str();
  cmd->add_option("--x0",
                  a->x0,
                  "Carbody-centre position at the first sample [m] (default: "
                  "the earliest one the irregularity's lead-in allows)")
      ->expected(1);
  cmd->add_option("--noise",
                  a->noise,
                  "Gaussian noise: standard deviation in N, or \"2%\" of the "
                  "dynamic force rms")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the noise")
      ->capture_default_str();
  cmd->add_option("--oversampling",
                  a->oversampling,
                  "Internal rate = this x the sample rate")
      ->capture_default_str();
  cmd->add_option("--dx",
                  a->dx,
                  "Grid of a generated profile [m] (default v / internal rate)")
      ->expected(1);
  cmd->add_option(
         "--set",
         a->set,
         "Override parameters: NAME=VALUE[,NAME=VALUE...] (paper names, "
         "SI units), e.g. kH=5e4")
      ->delimiter(',');
  cmd->add_option("--description", a->description, "Dataset description");
  cmd->add_option("--free",
                  a->free,
                  "Write a fit block freeing these parameters (e.g. s,k,sH,kH)")
      ->delimiter(',');
  cmd->add_option(
         "--band", a->band, "Fit band F_LO,F_HI [Hz] for the fit block")
      ->delimiter(',');
  cmd->add_option("--out",
                  a->out_path,
                  "Write the dataset to FILE (atomically) instead of stdout")
      ->type_name("FILE");
  cmd->add_option("--before",
                  a->before,
                  "A sampled profile that starts after the lead-in does: zero "
                  "(r = 0 there, as a run from rest sees it; a note gives the "
                  "transient) or refuse")
      ->capture_default_str();
  cmd->add_flag("--strict",
                a->strict,
                "Refuse (exit code 2) a record with a tensile contact force");
  AddQuietVerboseFlags(cmd, &a->quiet, &a->verbose);
  cmd->callback([a]() { RunSimulate(*a); });
}

}  // namespace railid::cli
