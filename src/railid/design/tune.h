// SPDX-License-Identifier: MIT
// `identify tune` as a library call: NLopt searches the study's variables
// (in [0, 1] per variable, linear or logarithmic between the bounds) for
// the best objective subject to the constraints. The objective adaptor
// keeps every evaluation (history, best point) and never lets an exception
// into NLopt: it records the reason and stops the search with
// nlopt::forced_stop.
#ifndef RAILID_DESIGN_TUNE_H_
#define RAILID_DESIGN_TUNE_H_

#include <functional>
#include <string>
#include <vector>

#include "railid/design/candidate.h"
#include "railid/design/study.h"

namespace railid {

struct TuneOptions {
  /// Called after every evaluation with (done, budget, best objective so
  /// far or NaN, best feasible); may be empty.
  std::function<void(int, int, double, bool)> progress;
};

/// One evaluation of the search.
struct TuneHistoryEntry {
  std::vector<double> x;  ///< variable values
  double objective;       ///< NaN when not ok
  double max_violation;   ///< largest relative violation (<= 0 feasible)
  bool ok;
  bool feasible;
};

struct TuneSummary {
  std::vector<double> start;    ///< the starting point
  std::vector<double> optimum;  ///< the best point found
  Parameters<double> params;    ///< the 43 parameters at the optimum
  /// The starting point and the optimum, with their spectra.
  CandidateEvaluation before;
  CandidateEvaluation after;
  std::vector<TuneHistoryEntry> history;
  int evaluations = 0;
  int failed_evaluations = 0;  ///< candidates with a quantity not ok
  /// NLopt's result ("MAXEVAL_REACHED", "XTOL_REACHED", ...) or
  /// "FORCED_STOP: <reason>" when an evaluation threw; per stage when a
  /// refinement ran ("GN_ISRES: ...; LN_COBYLA: ...").
  std::string termination;
  bool stopped_by_error = false;  ///< an evaluation threw (see termination)
  double time_s = 0.0;
};

/// Runs the search. Throws InputError only for studies the loader would
/// reject (an unknown algorithm); evaluation errors stop the search cleanly.
TuneSummary Tune(const Study& study, const TuneOptions& options = {});

/// Maps u in [0, 1] to the variable (linear or logarithmic) and back.
double FromUnit(const DesignVariable& v, double u);
double ToUnit(const DesignVariable& v, double x);

}  // namespace railid

#endif  // RAILID_DESIGN_TUNE_H_
