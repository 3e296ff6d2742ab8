// SPDX-License-Identifier: MIT
// One candidate of a study: the variables applied to the base parameters,
// the objective and every constraint evaluated (sharing one certified
// spectrum per speed), and the constraint violations.
#ifndef RAILID_DESIGN_CANDIDATE_H_
#define RAILID_DESIGN_CANDIDATE_H_

#include <limits>
#include <string>
#include <vector>

#include "railid/design/quantities.h"
#include "railid/design/study.h"

namespace railid {

struct CandidateEvaluation {
  std::vector<double> x;                   ///< variable values
  std::vector<QuantityValue> terms;        ///< objective terms
  std::vector<QuantityValue> constraints;  ///< in the study's order
  /// Relative violation per constraint (<= 0: satisfied): the largest over
  /// the speeds of (min - q) / |min| and (q - max) / |max| (absolute where
  /// the bound is 0); NaN when the quantity is not ok.
  std::vector<double> violation;
  /// Sum of weight * aggregate over the terms (NaN when a term is not ok).
  double objective = std::numeric_limits<double>::quiet_NaN();
  bool ok = false;        ///< every quantity evaluated
  bool feasible = false;  ///< ok and every violation <= 0
  std::string message;    ///< first reason a quantity is not ok
  SpectrumSet spectra;    ///< kept when asked for (modes before/after)
};

/// The largest spectrum band any spectrum-based quantity of the study needs
/// (0 when none does) [Hz].
double StudySpectrumBand(const Study& study);

/// Evaluates the candidate x; the spectra are kept in the result when
/// `keep_spectra` (else only used). Throws only for internal errors.
CandidateEvaluation EvaluateCandidate(const Study& study,
                                      const std::vector<double>& x,
                                      bool keep_spectra = false);

/// The value NLopt minimises: -objective when maximising.
double MinimisedObjective(const Study& study, const CandidateEvaluation& e);

/// True when `a` is better than `b`: feasible beats infeasible, then the
/// objective (study's sense); among infeasible the smaller largest
/// violation. Not-ok candidates are worst.
bool BetterCandidate(const Study& study,
                     const CandidateEvaluation& a,
                     const CandidateEvaluation& b);

}  // namespace railid

#endif  // RAILID_DESIGN_CANDIDATE_H_
