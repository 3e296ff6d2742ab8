// SPDX-License-Identifier: MIT
#include "railid/design/candidate.h"

#include <algorithm>
#include <cmath>

namespace railid {
namespace {

double RelativeExcess(double excess, double bound) {
  return bound != 0.0 ? excess / std::abs(bound) : excess;
}

double Violation(const DesignConstraint& c, const QuantityValue& q) {
  if (!q.ok) return std::numeric_limits<double>::quiet_NaN();
  double worst = -std::numeric_limits<double>::infinity();
  for (double value : q.values) {
    if (c.min) worst = std::max(worst, RelativeExcess(*c.min - value, *c.min));
    if (c.max) worst = std::max(worst, RelativeExcess(value - *c.max, *c.max));
  }
  return worst;
}

double LargestViolation(const CandidateEvaluation& e) {
  double worst = -std::numeric_limits<double>::infinity();
  for (double v : e.violation) worst = std::max(worst, v);
  return worst;
}

}  // namespace

double StudySpectrumBand(const Study& study) {
  double band = 0.0;
  for (const ObjectiveTerm& t : study.objective.terms) {
    if (UsesSpectrum(t.quantity)) band = std::max(band, t.quantity.band_hz[1]);
  }
  for (const DesignConstraint& c : study.constraints) {
    if (UsesSpectrum(c.quantity)) band = std::max(band, c.quantity.band_hz[1]);
  }
  return band;
}

CandidateEvaluation EvaluateCandidate(const Study& study,
                                      const std::vector<double>& x,
                                      bool keep_spectra) {
  CandidateEvaluation e;
  e.x = x;
  const Parameters<double> p = ApplyVariables(study, x);
  const double band = StudySpectrumBand(study);
  SpectrumSet spectra;
  if (band > 0.0) spectra = ComputeSpectra(p, study.speeds, band);
  e.ok = true;
  const auto note = [&e](const QuantityValue& q) {
    if (!q.ok && e.ok) {
      e.ok = false;
      e.message = q.name + ": " + q.message;
    }
  };
  e.objective = 0.0;
  for (const ObjectiveTerm& t : study.objective.terms) {
    e.terms.push_back(EvaluateQuantity(t.quantity, p, study.speeds, &spectra));
    note(e.terms.back());
    double value = e.terms.back().value;
    // No instability in the searched range: the range's end is the bound
    // that the objective can use.
    if (std::isinf(value) && t.quantity.kind == QuantityKind::kCriticalSpeed)
      value = t.quantity.v_max;
    e.objective += t.weight * value;
  }
  for (const DesignConstraint& c : study.constraints) {
    e.constraints.push_back(
        EvaluateQuantity(c.quantity, p, study.speeds, &spectra));
    note(e.constraints.back());
    e.violation.push_back(Violation(c, e.constraints.back()));
  }
  if (!e.ok) e.objective = std::numeric_limits<double>::quiet_NaN();
  e.feasible = e.ok && !(LargestViolation(e) > 0.0);
  if (keep_spectra) e.spectra = std::move(spectra);
  return e;
}

double MinimisedObjective(const Study& study, const CandidateEvaluation& e) {
  return study.objective.maximize ? -e.objective : e.objective;
}

bool BetterCandidate(const Study& study,
                     const CandidateEvaluation& a,
                     const CandidateEvaluation& b) {
  if (a.ok != b.ok) return a.ok;
  if (!a.ok) return false;
  if (a.feasible != b.feasible) return a.feasible;
  if (!a.feasible) return LargestViolation(a) < LargestViolation(b);
  return MinimisedObjective(study, a) < MinimisedObjective(study, b);
}

}  // namespace railid
