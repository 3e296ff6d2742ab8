// SPDX-License-Identifier: MIT
#include "railid/identification/fit.h"

#include <ceres/problem.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/coupled/plausibility.h"
#include "railid/data/band.h"
#include "railid/identification/fit_stages.h"

namespace railid {

const char* ToString(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::kDirectL:
      return "direct_l";
    case GlobalAlgorithm::kCrs2Lm:
      return "crs2_lm";
    case GlobalAlgorithm::kMlslLds:
      return "mlsl_lds";
    case GlobalAlgorithm::kIsres:
      return "isres";
  }
  return "?";
}

const char* ToString(FitLoss loss) {
  switch (loss) {
    case FitLoss::kNone:
      return "none";
    case FitLoss::kHuber:
      return "huber";
    case FitLoss::kCauchy:
      return "cauchy";
  }
  return "?";
}

const char* ToString(TerminationKind kind) {
  switch (kind) {
    case TerminationKind::kConverged:
      return "CONVERGENCE";
    case TerminationKind::kNoConvergence:
      return "NO_CONVERGENCE";
    case TerminationKind::kFailure:
      return "FAILURE";
  }
  return "?";
}

const char* ToString(FitMethod method) {
  return method == FitMethod::kGlobal ? "global" : "local";
}

std::string FitTermination::ToString() const {
  return std::string(railid::ToString(kind)) + ": " + message;
}

void FitOptions::Validate() const {
  if (global_evaluations < 1 || global_evaluations > 1000000) {
    throw InputError("", "global_evaluations", "expected 1..1e6 evaluations");
  }
  verdict.Validate();
  const double spacing = model_check.sleeper_spacing;
  if (!(spacing >= 0.0) || !std::isfinite(spacing)) {
    throw InputError("",
                     "model_check.sleeper_spacing",
                     std::to_string(spacing) +
                         " m: expected a spacing >= 0 m (0: no line test)");
  }
}

namespace {

// The free set, its bounds and the residual band: options, then the
// dataset's fit block, then the built-in defaults. Everything here is checked
// before any model evaluation, so bad input costs nothing.
struct FitSetup {
  std::vector<FreeParameter> free;
  std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
  ResidualOptions residual;
};

// The band of the residual into `setup`, checked; InputError at the option
// field "band_hz" or at /fit/band_hz of the dataset.
void ResolveBand(const Dataset& dataset,
                 const FitOptions& options,
                 FitSetup* setup) {
  setup->residual = options.residual;
  std::string band_file;
  std::string band_where = "band_hz";
  bool user_band = true;
  if (options.band_hz) {
    setup->residual.band_hz = *options.band_hz;
  } else if (dataset.fit && dataset.fit->band_hz) {
    setup->residual.band_hz = *dataset.fit->band_hz;
    band_file = dataset.file;
    band_where = "/fit/band_hz";
  } else {
    user_band = false;
  }
  const std::array<double, 2>& band = setup->residual.band_hz;
  // A band given by the user must lie below the record's Nyquist frequency
  // (the built-in default is clipped to the record instead).
  const double rate = dataset.record.sample_rate;
  const BandFault fault = CheckBand(
      band, user_band ? rate : std::numeric_limits<double>::infinity());
  if (fault == BandFault::kNotOrdered) {
    throw InputError(band_file, band_where, "expected 0 <= f_lo < f_hi Hz");
  }
  if (fault == BandFault::kAboveNyquist) {
    const double nyquist = rate / 2.0;
    char text[200];
    std::snprintf(text,
                  sizeof text,
                  "the band %g - %g Hz reaches above the record's Nyquist "
                  "frequency %g Hz (sample rate %g Hz): expected f_hi <= %g Hz",
                  band[0],
                  band[1],
                  nyquist,
                  rate,
                  nyquist);
    throw InputError(band_file, band_where, text);
  }
}

FitSetup ResolveFitSetup(const Dataset& dataset, const FitOptions& options) {
  options.Validate();
  FitSetup setup;
  std::vector<std::string> names = options.free;
  std::string where = "free";
  std::string file;
  if (names.empty() && dataset.fit) {
    names = dataset.fit->free;
    where = "/fit/free";
    file = dataset.file;
  }
  if (names.empty()) names = DefaultFreeParameters();
  // The option bounds on their own first, so that a bad one is reported
  // where it was given rather than at the free list.
  for (const auto& b : options.bounds) {
    MakeFreeParameters({b.first}, {b}, dataset.params, "", "bounds");
  }
  if (dataset.fit) setup.bounds = dataset.fit->bounds;
  for (const auto& b : options.bounds) setup.bounds.push_back(b);
  setup.free =
      MakeFreeParameters(names, setup.bounds, dataset.params, file, where);
  ResolveBand(dataset, options, &setup);
  return setup;
}

// Global when the dataset gives bounds for every free parameter (unless the
// options choose).
FitMethod ChooseMethod(const Dataset& dataset,
                       const FitSetup& setup,
                       const FitOptions& options) {
  bool all_bounded = dataset.fit.has_value();
  for (const FreeParameter& f : setup.free) {
    bool given = false;
    for (const auto& b : setup.bounds) given = given || b.first == f.name;
    all_bounded = all_bounded && given;
  }
  return options.method.value_or(all_bounded ? FitMethod::kGlobal
                                             : FitMethod::kLocal);
}

double Rms(const std::vector<double>& x, double mean) {
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return std::sqrt(s / static_cast<double>(x.size()));
}

// The model check, the parameters and the modelled record at `u`, and the
// fit quality in the time domain, full band of the model.
void AssessQuality(const RecordResidual& residual,
                   const std::vector<double>& u,
                   const FitOptions& options,
                   FitSummary* out) {
  FitQuality& quality = out->quality;
  quality.model_check = DiagnoseFit(residual, u, options.model_check);
  for (const std::string& note : quality.model_check.notes)
    out->notes.push_back("model check: " + note);
  out->params = residual.ParametersAt(u.data());
  quality.model_record = residual.ModelRecord(u.data());
  const std::array<std::vector<double>, 4>& model = quality.model_record;
  for (int i = 0; i < 4; ++i) {
    // The residual's record: without the samples a late profile skips.
    const std::vector<double>& measured =
        residual.dataset().record.contact_force[i];
    double mean = 0.0;
    for (double x : measured) mean += x;
    mean /= static_cast<double>(measured.size());
    std::vector<double> difference(measured.size());
    for (std::size_t k = 0; k < measured.size(); ++k)
      difference[k] = measured[k] - model[i][k];
    quality.nrmse_time[i] = Rms(difference, 0.0) / Rms(measured, mean);
  }
  quality.min_contact =
      SmallestContactForce(model, residual.dataset().record.sample_rate);
  if (quality.min_contact.force < 0.0) {
    char note[256];
    std::snprintf(note,
                  sizeof note,
                  "the model record at the estimate is tensile: wheel %d at "
                  "t = %.6g s, %.4g kN; the linear Hertz contact pulls the "
                  "wheel onto the rail there, where a real wheel lifts off",
                  quality.min_contact.wheel,
                  quality.min_contact.t,
                  quality.min_contact.force / 1e3);
    out->notes.push_back(note);
  }
}

// The checks of a fit of `free`: no speed check when v is fitted (the
// registration search finds it).
PlausibilityLimits PlausibilityLimitsFor(
    const std::vector<FreeParameter>& free) {
  PlausibilityLimits limits;
  for (const FreeParameter& f : free)
    if (f.name == "v") limits.check_speed = false;
  return limits;
}

}  // namespace

std::vector<FreeParameter> CheckFitInputs(const Dataset& dataset,
                                          const FitOptions& options) {
  std::vector<FreeParameter> free = ResolveFitSetup(dataset, options).free;
  if (options.check_plausibility)
    CheckPlausibility(dataset, PlausibilityLimitsFor(free));
  return free;
}

FitSummary Fit(const Dataset& dataset, const FitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FitSummary out;
  const FitSetup setup = ResolveFitSetup(dataset, options);
  // A record in kN or a profile in mm would be fitted to the bounds with a
  // confident look: refused before any work (coupled/plausibility.h).
  if (options.check_plausibility)
    CheckPlausibility(dataset, PlausibilityLimitsFor(setup.free));
  out.plausibility_checked = options.check_plausibility;
  out.seed = options.seed;
  out.free = setup.free;
  const int n = static_cast<int>(out.free.size());

  const RecordResidual residual(dataset, out.free, setup.residual);
  out.band_hz = residual.band_hz();
  out.notes = residual.notes();
  for (const std::string& note : out.notes)
    if (options.progress) options.progress("note: " + note);
  out.lead_in = residual.lead_in();
  out.skipped_samples = residual.skipped_samples();
  out.transient_parameters = residual.transient_parameters();
  out.num_residuals = residual.num_residuals();

  Parameters<double> initial = dataset.params;
  std::vector<double> u(n);
  for (int m = 0; m < n; ++m) {
    out.initial.push_back(out.free[m].ValueIn(initial));
    u[m] = out.free[m].Normalised(out.initial[m]);
  }
  out.method = ChooseMethod(dataset, setup, options);
  fit_internal::RunRegistrationSearch(residual, options, &u, &out.registration);
  int evaluations = out.registration.search.speeds;
  if (out.method == FitMethod::kGlobal) {
    fit_internal::RunGlobalSearch(residual, out.free, options, &u, &out.global);
    evaluations += out.global.evaluations;
  }
  double sigma = 0.0;
  std::unique_ptr<RecordResidual> refined;  // outlives `last`, which uses it
  std::unique_ptr<ceres::Problem> last = fit_internal::RunLocalStages(
      residual, out.free, options, &u, &evaluations, &out.local, &sigma);
  const RecordResidual* final_residual = &residual;
  double measured_power = 0.0;
  for (double x : residual.measured_components()) measured_power += x * x;
  const bool explains =
      2.0 * out.local.cost <= options.verdict.max_unexplained * measured_power;
  if (residual.transient_parameters() > 0 && explains) {
    // Variable projection with the modes at the estimate: the basis of the
    // initial parameters leaves an error that grows with their distance
    // (not for an estimate that explains little: its modes mean nothing).
    Dataset at_estimate = dataset;
    at_estimate.params = residual.ParametersAt(u.data());
    last.reset();
    refined =
        std::make_unique<RecordResidual>(at_estimate, out.free, setup.residual);
    last = fit_internal::RunLocalStages(
        *refined, out.free, options, &u, &evaluations, &out.local, &sigma);
    final_residual = refined.get();
    out.lead_in = refined->lead_in();
    out.skipped_samples = refined->skipped_samples();
    out.transient_parameters = refined->transient_parameters();
  }
  for (int m = 0; m < n; ++m) out.estimate.push_back(out.free[m].Value(u[m]));
  out.uncertainty =
      fit_internal::EstimateUncertainty(last.get(),
                                        *final_residual,
                                        out.free,
                                        u,
                                        sigma,
                                        options.identifiable_relative_error,
                                        out.estimate);
  out.evaluations = evaluations;
  AssessQuality(*final_residual, u, options, &out);
  if (residual.speed_index() < 0 || residual.offset_index() < 0) {
    out.quality.registration = fit_internal::CheckRegistration(
        *final_residual, u, out.uncertainty.sigma);
    out.quality.registration_checked = true;
    const std::string why =
        DescribeMisregistration(out.quality.registration, out.params.v);
    if (!why.empty()) out.notes.push_back("registration: " + why);
  }
  out.assessment =
      AssessFit(out, dataset, residual.transient(), options.verdict);
  if (out.assessment.verdict == FitVerdict::kExact) {
    // The tests compare the residual with its own level, which is then the
    // engine's round-off and the record's storage precision, not noise.
    out.notes.erase(std::remove_if(out.notes.begin(),
                                   out.notes.end(),
                                   [](const std::string& note) {
                                     return note.rfind("model check: ", 0) == 0;
                                   }),
                    out.notes.end());
    out.notes.push_back(
        "model check: not applicable: the model reproduces the record to its "
        "storage precision (a noise-free record)");
  }
  out.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return out;
}

std::string FitSummary::BriefReport() const {
  std::string out;
  char line[512];
  std::snprintf(line,
                sizeof line,
                "%s search, %d evaluations, %d iterations, %.2f s; noise "
                "sigma %.4g N; nrmse %.3g %.3g %.3g %.3g\n",
                method == FitMethod::kGlobal ? "global + local" : "local",
                evaluations,
                local.iterations,
                time_s,
                uncertainty.sigma,
                quality.nrmse_time[0],
                quality.nrmse_time[1],
                quality.nrmse_time[2],
                quality.nrmse_time[3]);
  out += line;
  for (std::size_t m = 0; m < free.size(); ++m) {
    std::snprintf(line,
                  sizeof line,
                  "  %-6s %.6e %s  ",
                  free[m].name.c_str(),
                  estimate[m],
                  free[m].unit);
    out += line;
    const std::array<double, 2>& ci = uncertainty.ci95[m];
    const bool interval = std::isfinite(ci[0]) && std::isfinite(ci[1]);
    if (uncertainty.identifiable[m]) {
      std::snprintf(line, sizeof line, "+- %.3e  ", uncertainty.std_error[m]);
      out += line;
    } else {
      // No standard error is quoted for these (it is NaN in the result);
      // the interval, when the covariance gives one, shows how wide.
      out += "NOT IDENTIFIABLE from this record (" +
             uncertainty.identifiability_notes[m] + ")" +
             (interval ? "; " : "");
    }
    if (interval) {
      std::snprintf(line, sizeof line, "95%% [%.6e, %.6e]", ci[0], ci[1]);
      out += line;
    }
    out += "\n";
  }
  if (assessment.verdict == FitVerdict::kExact) {
    out +=
        "model check: not applicable: the model reproduces the record to "
        "its storage precision (a noise-free record)\n";
  } else {
    out += std::string("model check: ") +
           ToString(quality.model_check.verdict) + "\n";
    for (const std::string& note : quality.model_check.notes)
      out += "  " + note + "\n";
  }
  out += std::string("verdict: ") + ToString(assessment.verdict) +
         (assessment.verdict == FitVerdict::kNotExplained
              ? ": the model does not explain this record; the estimates are "
                "not a result"
              : "") +
         "\n";
  for (const std::string& problem : assessment.problems)
    out += "  problem: " + problem + "\n";
  for (const std::string& cause : assessment.causes)
    out += "  likely cause: " + cause + "\n";
  return out;
}

}  // namespace railid
