// SPDX-License-Identifier: MIT
// The verdict of a fit (fit_verdict.h).
#include "railid/identification/fit_verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/coupled/static_solution.h"
#include "railid/identification/fit.h"

namespace railid {
namespace {

std::string Percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100.0 * fraction);
  return text;
}

// An estimate at or beyond its bounds (a linear parameter at its lower
// bound 0, a damping, is the physical limit the record allows).
void CheckBounds(const FitSummary& s, std::vector<std::string>* problems) {
  for (std::size_t m = 0; m < s.free.size(); ++m) {
    const FreeParameter& f = s.free[m];
    const double x = s.estimate[m];
    const double tol = 1e-9 * (f.upper - f.lower);
    const bool at_lower =
        (f.log_scale || f.lower < 0.0) && !(x > f.lower + tol);
    if (at_lower || !(x < f.upper - tol)) {
      problems->push_back(f.name + " = " + FormatNumber(x) + " " + f.unit +
                          " is at or beyond its bounds [" +
                          FormatNumber(f.lower) + ", " + FormatNumber(f.upper) +
                          "] " + f.unit);
    }
  }
}

// The record's mean against the model's static wheel loads: kN records,
// another vehicle, a record without its static part.
void CheckStaticLoad(const FitSummary& s,
                     const Dataset& dataset,
                     const FitVerdictOptions& options,
                     std::vector<std::string>* problems,
                     std::vector<std::string>* causes,
                     std::vector<std::string>* remarks) {
  const StaticSolution<double> statics = SolveStaticDirect(s.params);
  for (int i = 0; i < 4; ++i) {
    const std::vector<double>& f = dataset.record.contact_force[i];
    double mean = 0.0;
    for (double x : f) mean += x;
    mean /= static_cast<double>(f.size());
    const double load = statics.contact_force[i];
    if (!(load > 0.0)) continue;
    const double ratio = mean / load;
    const std::string wheel = "wheel " + std::to_string(i + 1);
    const bool kilo = ratio > 0.5e-3 && ratio < 2e-3;
    if (!kilo && std::abs(ratio) < 0.01) {
      remarks->push_back(
          "static load: the record of " + wheel + " has mean " +
          FormatNumber(mean) + " N against a static wheel load of " +
          FormatNumber(load) + " N: fine if its static part was removed");
      return;
    }
    if (ratio > 1.0 / options.static_ratio && ratio < options.static_ratio)
      continue;
    const std::string text =
        "units: the mean force of " + wheel + ", " + FormatNumber(mean) +
        " N, is " + FormatNumber(ratio, 3) + " x the static wheel load " +
        FormatNumber(load) + " N" +
        (kilo ? ": the record looks to be in kN; convert it to N"
              : ": check the record's units and the vehicle's mass");
    problems->push_back(
        "the record's mean force does not match the static "
        "wheel load (see the likely causes)");
    causes->push_back(text);
    return;
  }
}

}  // namespace

const char* ToString(FitVerdict verdict) {
  switch (verdict) {
    case FitVerdict::kExact:
      return "exact";
    case FitVerdict::kExplained:
      return "explained";
    case FitVerdict::kNotExplained:
      return "not explained";
  }
  return "?";
}

void FitVerdictOptions::Validate() const {
  if (!(max_unexplained > 0.0 && max_unexplained < 1.0))
    throw InputError("", "verdict.max_unexplained", "expected 0 < x < 1");
  if (!(exact_fraction > 0.0 && exact_fraction < max_unexplained))
    throw InputError(
        "", "verdict.exact_fraction", "expected 0 < x < max_unexplained");
  if (!(max_transient > 0.0 && max_transient < 1.0))
    throw InputError("", "verdict.max_transient", "expected 0 < x < 1");
  if (!(static_ratio > 1.0))
    throw InputError("", "verdict.static_ratio", "expected a ratio > 1");
}

FitAssessment AssessFit(const FitSummary& s,
                        const Dataset& dataset,
                        double transient,
                        const FitVerdictOptions& options) {
  FitAssessment out;
  std::vector<std::string>& problems = out.problems;
  std::vector<std::string>& causes = out.causes;
  if (s.local.termination.kind != TerminationKind::kConverged)
    problems.push_back("Ceres did not converge (" +
                       s.local.termination.ToString() + ")");
  CheckBounds(s, &problems);
  const std::array<double, 4>& unexplained =
      s.quality.model_check.unexplained_fraction;
  const double worst =
      *std::max_element(unexplained.begin(), unexplained.end());
  const bool exact = worst < options.exact_fraction;
  for (int i = 0; i < 4; ++i) {
    if (!(unexplained[i] <= options.max_unexplained)) {
      problems.push_back("the model leaves " + Percent(unexplained[i]) +
                         " of wheel " + std::to_string(i + 1) +
                         "'s power in the band unexplained (limit " +
                         Percent(options.max_unexplained) + ")");
    }
  }
  const bool mismatch = s.quality.model_check.mismatch && !exact;
  if (mismatch)
    problems.push_back("the model check rejects the residual as noise (" +
                       std::string(ToString(s.quality.model_check.verdict)) +
                       ")");
  if (transient > options.max_transient) {
    const std::string text =
        "lead-in: the profile starts too late for the record: the first "
        "samples carry a start-up transient of " +
        FormatNumber(transient, 3) +
        " of the response; extend the profile backwards or fit a later part";
    problems.push_back("a start-up transient of " + FormatNumber(transient, 3) +
                       " of the response (limit " +
                       FormatNumber(options.max_transient) + ")");
    causes.push_back(text);
  }
  const RegistrationSearch& reg = s.quality.registration;
  if (s.quality.registration_checked && reg.significant) {
    char shift[64];
    std::snprintf(shift, sizeof shift, "%+.3f m", reg.offset_m);
    problems.push_back(
        std::string("the misregistration test: the profile moved by ") + shift +
        " explains the record significantly better");
    causes.push_back("registration: " +
                     DescribeMisregistration(reg, s.params.v));
  }
  std::vector<std::string> remarks;
  CheckStaticLoad(s, dataset, options, &problems, &causes, &remarks);
  // Causes found so far that explain a failure.
  const std::size_t found = causes.size();

  if (problems.empty()) {
    out.verdict = exact ? FitVerdict::kExact : FitVerdict::kExplained;
    return out;
  }
  out.verdict = FitVerdict::kNotExplained;
  causes.insert(causes.end(), remarks.begin(), remarks.end());
  if (s.quality.registration_checked && !reg.significant) {
    causes.push_back("registration: tested, no profile offset within +-" +
                     FormatNumber(kProfileOffsetRange) +
                     " m nor speed within +-" + Percent(kSpeedRange) +
                     " explains the record better");
  } else if (s.registration.ran && !s.quality.registration_checked) {
    causes.push_back("registration: v and dx_irregularity were fitted");
  }
  const bool basin = !(worst <= options.max_unexplained);
  if (basin && found == 0) {
    causes.push_back(
        "a wrong basin: the estimate explains little of the record; try the "
        "global method with bounds on every free parameter, or other starts");
  }
  if (mismatch && !basin && found == 0) {
    causes.push_back(
        "model class: the residual is structured although it is small; the "
        "single-layer Winkler track may not describe this track (discrete "
        "supports, pads and ballast); see the model check");
  }
  return out;
}

}  // namespace railid
