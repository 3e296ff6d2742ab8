// SPDX-License-Identifier: MIT
// Plausibility of a dataset before any work (coupled/plausibility.h).
#include "railid/coupled/plausibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "railid/core/constants.h"
#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/numerics/any_size_fft.h"
#include "railid/params/parameters.h"

namespace railid {
namespace {

// x within a factor 3 of `target` (same sign).
bool Near(double x, double target) {
  const double r = x / target;
  return r > 1.0 / 3.0 && r < 3.0;
}

std::optional<PlausibilityFinding> ForceFinding(
    const Dataset& dataset, const PlausibilityLimits& limits) {
  // Mean total contact force against the static one: the record holds the
  // total force, static load included, compression positive. By vertical
  // equilibrium the four static contact forces of eq. 18 sum to the weight
  // g (m1 + ... + M3) whatever the track, so a layered track, which the
  // static solution does not know yet (issue 17), is checked too.
  const double reference = Derive(dataset.params).total_weight;
  double measured = 0.0;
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

// ln(P_D / P_S) per frequency bin for one bogie's wheels a, b: D = F_a - F_b,
// S = F_a + F_b (means removed, Hann window), powers smoothed over 9 bins.
// Moving on one rail, wheel b sees wheel a's input dt = (L_a - L_b) / v
// later, so D vanishes at f = k v / (L_a - L_b) and S at (k - 1/2) v /
// (L_a - L_b) (the wheelbase filter, |1 -+ e^{-i w dt}|).
std::vector<double> NotchContrast(const ForceRecord& record, int a, int b) {
  const std::size_t n = record.size();
  std::vector<double> d(n), s(n);
  double mean_d = 0.0, mean_s = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    d[k] = record.contact_force[a][k] - record.contact_force[b][k];
    s[k] = record.contact_force[a][k] + record.contact_force[b][k];
    mean_d += d[k] / static_cast<double>(n);
    mean_s += s[k] / static_cast<double>(n);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 0.5 - 0.5 * std::cos(kTwoPi * static_cast<double>(k) /
                                          static_cast<double>(n));
    d[k] = (d[k] - mean_d) * w;
    s[k] = (s[k] - mean_s) * w;
  }
  const AnySizeFft fft(n);
  FftScratch scratch;
  std::vector<std::complex<double>> D(n / 2 + 1), S(n / 2 + 1);
  fft.Forward(d.data(), s.data(), D.data(), S.data(), &scratch);
  constexpr int kHalf = 4;
  const int bins = static_cast<int>(D.size());
  std::vector<double> contrast(D.size(), 0.0);
  for (int k = 0; k < bins; ++k) {
    double pd = 0.0, ps = 0.0;
    for (int j = std::max(0, k - kHalf); j <= std::min(bins - 1, k + kHalf);
         ++j) {
      pd += std::norm(D[j]);
      ps += std::norm(S[j]);
    }
    contrast[k] = std::log((pd + 1e-300) / (ps + 1e-300));
  }
  return contrast;
}

// The mean over the notches below f_max of ln(P_D / P_S) at D's notches
// minus at S's, for speed v: very negative where v puts the notches.
double NotchScore(const std::vector<std::vector<double>>& contrast,
                  const std::array<double, 2>& spacing,
                  double v,
                  double bin_hz,
                  double f_max) {
  const auto at = [&](const std::vector<double>& c, double f) {
    const double x = f / bin_hz;
    const std::size_t k = static_cast<std::size_t>(x);
    if (k + 1 >= c.size()) return c.back();
    return c[k] + (x - static_cast<double>(k)) * (c[k + 1] - c[k]);
  };
  double score = 0.0;
  int count = 0;
  for (int b = 0; b < 2; ++b) {
    const double f0 = v / spacing[b];
    for (int k = 1; k * f0 <= f_max; ++k) {
      score += at(contrast[b], k * f0) - at(contrast[b], (k - 0.5) * f0);
      ++count;
    }
  }
  return count >= 6 ? score / count : 0.0;
}

std::optional<PlausibilityFinding> SpeedFinding(
    const Dataset& dataset, const PlausibilityLimits& limits) {
  const ForceRecord& record = dataset.record;
  const double v = dataset.params.v;
  const double fs = record.sample_rate;
  if (!limits.check_speed || !(v > 0.0) ||
      record.size() < limits.speed_min_samples)
    return std::nullopt;
  for (const auto& channel : record.contact_force)
    for (double x : channel)
      if (std::isnan(x)) return std::nullopt;  // gaps: no spectrum
  const std::array<double, 4> L = Derive(dataset.params).L;
  const std::array<double, 2> spacing = {L[0] - L[1], L[2] - L[3]};
  if (!(spacing[0] > 0.0 && spacing[1] > 0.0)) return std::nullopt;
  const std::vector<std::vector<double>> contrast = {
      NotchContrast(record, 0, 1), NotchContrast(record, 2, 3)};
  const double bin_hz = fs / static_cast<double>(record.size());
  const double f_max = std::min(limits.speed_max_hz, 0.4 * fs);
  // Candidates from v / 4 to 4 v, 0.25 % apart.
  double best_v = v, best = NotchScore(contrast, spacing, v, bin_hz, f_max);
  const double declared = best;
  for (double c = v / 4.0; c <= 4.0 * v; c *= 1.0025) {
    const double score = NotchScore(contrast, spacing, c, bin_hz, f_max);
    if (score < best) {
      best = score;
      best_v = c;
    }
  }
  // Odd multiples of the speed put D's and S's notches on a subset of the
  // true ones (as deep): take the lowest speed whose notches are nearly as
  // deep as the best.
  for (bool lowered = true; lowered;) {
    lowered = false;
    for (const double odd : {3.0, 5.0}) {
      const double score =
          NotchScore(contrast, spacing, best_v / odd, bin_hz, f_max);
      if (score < 0.7 * best) {
        best_v /= odd;
        best = score;
        lowered = true;
        break;
      }
    }
  }
  if (!(std::abs(best_v / v - 1.0) > limits.speed_tolerance &&
        best < -limits.speed_min_contrast &&
        declared > best + limits.speed_min_contrast / 2.0))
    return std::nullopt;
  PlausibilityFinding f;
  f.problem = PlausibilityProblem::kSpeedMismatch;
  f.where = "/params/v";
  const double ratio = v / best_v;
  f.message =
      "the speed looks wrong: the record's wheelbase notches (F1 - F2 "
      "vanishing at multiples of v / (L1 - L2) = v / " +
      FormatNumber(spacing[0], 4) +
      " m, and so for wheels 3, 4) sit where v = " + FormatNumber(best_v, 4) +
      " m/s puts them, the parameter set says v = " + FormatNumber(v, 4) +
      " m/s (ratio " + FormatNumber(ratio, 3) + ")" +
      (std::abs(ratio / 3.6 - 1.0) < 0.05 ? "; km/h given as m/s?" : "") +
      (std::abs(ratio * 3.6 - 1.0) < 0.05 ? "; converted from km/h twice?"
                                          : "");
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
  if (auto f = IrregularityFinding(dataset, limits)) return f;
  return SpeedFinding(dataset, limits);
}

void CheckPlausibility(const Dataset& dataset,
                       const PlausibilityLimits& limits) {
  if (const auto f = FindImplausibility(dataset, limits))
    throw InputError(dataset.file, f->where, f->message);
}

}  // namespace railid
