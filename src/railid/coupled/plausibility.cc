// SPDX-License-Identifier: MIT
// Plausibility of a dataset before any work (coupled/plausibility.h).
#include "railid/coupled/plausibility.h"

#include <cmath>
#include <vector>

#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/coupled/static_solution.h"

namespace railid {
namespace {

// x within a factor 3 of `target` (same sign).
bool Near(double x, double target) {
  const double r = x / target;
  return r > 1.0 / 3.0 && r < 3.0;
}

std::optional<PlausibilityFinding> ForceFinding(
    const Dataset& dataset, const PlausibilityLimits& limits) {
  // Mean total contact force against the static one (eq. 18): the record
  // holds the total force, static load included, compression positive.
  const StaticSolution<double> statics = SolveStaticDirect(dataset.params);
  double measured = 0.0, reference = 0.0;
  for (int i = 0; i < 4; ++i) {
    double sum = 0.0;
    std::size_t count = 0;
    for (double x : dataset.record.contact_force[i]) {
      if (std::isnan(x)) continue;  // a missing sample
      sum += x;
      ++count;
    }
    if (count == 0) return std::nullopt;  // nothing to check
    measured += sum / static_cast<double>(count);
    reference += statics.contact_force[i];
  }
  if (!(reference > 0.0)) return std::nullopt;
  const double ratio = measured / reference;
  if (ratio >= limits.force_ratio_min && ratio <= limits.force_ratio_max)
    return std::nullopt;
  PlausibilityFinding f;
  f.where = "/record/contact_force";
  const std::string stated =
      "the mean total contact force of the four wheels is " +
      FormatNumber(measured, 4) + " N against a static load of " +
      FormatNumber(reference, 4) + " N from the parameter set (ratio " +
      FormatNumber(ratio, 3) + ")";
  if (Near(ratio, 1e-3)) {
    f.problem = PlausibilityProblem::kForcesInKiloNewtons;
    f.likely_unit = "kN";
    f.message = "forces look like kN: " + stated +
                "; records are in N (multiply by 1000)";
  } else if (Near(ratio, 1e3)) {
    f.problem = PlausibilityProblem::kForcesThousandTooLarge;
    f.likely_unit = "mN";
    f.message =
        "forces look 1000 times too large (N read as kN, or mN): " + stated +
        "; records are in N (divide by 1000)";
  } else if (Near(-ratio, 1.0)) {
    f.problem = PlausibilityProblem::kForcesTensile;
    f.message = "forces look sign-flipped: " + stated +
                "; records are compression positive (negate them)";
  } else {
    f.problem = PlausibilityProblem::kForcesOffStaticLoad;
    f.message = "forces do not match the parameter set: " + stated +
                ", outside the accepted " +
                FormatNumber(limits.force_ratio_min) + ".." +
                FormatNumber(limits.force_ratio_max) +
                " (a record without its static load, another vehicle, or "
                "another unit; records are total forces in N)";
  }
  return f;
}

std::optional<PlausibilityFinding> IrregularityFinding(
    const Dataset& dataset, const PlausibilityLimits& limits) {
  if (!dataset.irregularity) return std::nullopt;
  const std::vector<double>& r = dataset.irregularity->values;
  double mean = 0.0;
  std::size_t count = 0;
  for (double x : r) {
    if (std::isnan(x)) continue;
    mean += x;
    ++count;
  }
  if (count < 2) return std::nullopt;
  mean /= static_cast<double>(count);
  double power = 0.0;
  for (double x : r)
    if (!std::isnan(x)) power += (x - mean) * (x - mean);
  const double rms = std::sqrt(power / static_cast<double>(count));
  if (rms == 0.0) return std::nullopt;  // a flat profile
  if (rms >= limits.irregularity_rms_min && rms <= limits.irregularity_rms_max)
    return std::nullopt;
  PlausibilityFinding f;
  f.where = "/irregularity/values";
  const std::string stated =
      "the irregularity's standard deviation is " + FormatNumber(rms, 4) +
      " m, outside " + FormatNumber(limits.irregularity_rms_min) + ".." +
      FormatNumber(limits.irregularity_rms_max) + " m of measured track";
  const auto plausible = [&](double x) {
    return x >= limits.irregularity_rms_min && x <= limits.irregularity_rms_max;
  };
  if (rms > limits.irregularity_rms_max && plausible(rms * 1e-3)) {
    f.problem = PlausibilityProblem::kIrregularityInMillimetres;
    f.likely_unit = "mm";
    f.message = "the irregularity looks like mm: " + stated + " (" +
                FormatNumber(rms * 1e-3, 4) +
                " m if in mm); profiles are in m (divide by 1000)";
  } else if (rms > limits.irregularity_rms_max && plausible(rms * 1e-6)) {
    f.problem = PlausibilityProblem::kIrregularityInMicrometres;
    f.likely_unit = "um";
    f.message = "the irregularity looks like um: " + stated + " (" +
                FormatNumber(rms * 1e-6, 4) +
                " m if in um); profiles are in m (divide by 1e6)";
  } else if (rms < limits.irregularity_rms_min && plausible(rms * 1e3)) {
    f.problem = PlausibilityProblem::kIrregularityThousandTooSmall;
    f.message =
        "the irregularity looks 1000 times too small (m read as "
        "mm?): " +
        stated + "; profiles are in m";
  } else {
    f.problem = PlausibilityProblem::kIrregularityOutOfRange;
    f.message =
        "the irregularity is implausible: " + stated + "; profiles are in m";
  }
  return f;
}

}  // namespace

void PlausibilityLimits::Validate() const {
  const auto pair = [](double lo, double hi, const char* name) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && lo < hi)) {
      throw InputError("",
                       name,
                       FormatNumber(lo) + ".." + FormatNumber(hi) +
                           ": expected finite limits 0 < min < max");
    }
  };
  pair(force_ratio_min, force_ratio_max, "force_ratio_min");
  pair(irregularity_rms_min, irregularity_rms_max, "irregularity_rms_min");
}

std::optional<PlausibilityFinding> FindImplausibility(
    const Dataset& dataset, const PlausibilityLimits& limits) {
  limits.Validate();
  if (auto f = ForceFinding(dataset, limits)) return f;
  return IrregularityFinding(dataset, limits);
}

void CheckPlausibility(const Dataset& dataset,
                       const PlausibilityLimits& limits) {
  if (const auto f = FindImplausibility(dataset, limits))
    throw InputError(dataset.file, f->where, f->message);
}

}  // namespace railid
