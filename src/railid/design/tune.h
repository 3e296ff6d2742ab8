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
  /// far or NaN, best feasible); may be empty. The search itself is set by
  /// the study (Study::algorithm), which the loader validated.
  std::function<void(int, int, double, bool)> progress;

  /// Nothing here can be wrong today (every field may be empty); kept so
  /// that the options are checked in one place, as SweepOptions::Validate.
  void Validate() const {}
};

/// How one NLopt stage ended: NLopt's positive results (nlopt.h) and the
/// ways a stage stops early.
enum class TuneTermination {
  kSuccess,
  kStopvalReached,
  kFtolReached,
  kXtolReached,
  kMaxevalReached,
  kMaxtimeReached,
  kOtherResult,      ///< another NLopt result (TuneStage::nlopt_result)
  kRoundoffLimited,  ///< nlopt::roundoff_limited
  kForcedStop,       ///< an evaluation threw (TuneStage::message says why)
  kFailure,          ///< NLopt failed (bad arguments, memory; message)
};

/// NLopt's spelling: "MAXEVAL_REACHED", "FORCED_STOP", ...; kOtherResult is
/// "NLOPT_RESULT" (ToString(TuneStage) adds the code).
std::string ToString(TuneTermination termination);

/// One run of an algorithm: the global search or the local refinement.
struct TuneStage {
  std::string algorithm;  ///< as NLopt spells it ("GN_ISRES")
  TuneTermination termination = TuneTermination::kFailure;
  int nlopt_result = 0;  ///< kOtherResult: NLopt's result code
  std::string message;   ///< kForcedStop, kFailure: the reason
};

/// "GN_ISRES: MAXEVAL_REACHED", "LN_COBYLA: FORCED_STOP: <reason>",
/// "GN_ISRES: NLOPT_RESULT_7".
std::string ToString(const TuneStage& stage);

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
  /// The global stage, then the refinement when one ran.
  std::vector<TuneStage> stages;
  bool stopped_by_error = false;  ///< an evaluation threw (see stages)
  double time_s = 0.0;

  /// The stages' ToString joined by "; " ("GN_ISRES: XTOL_REACHED;
  /// LN_COBYLA: MAXEVAL_REACHED"), as railid-tune/1 writes it.
  std::string Termination() const;

  /// What `identify tune` prints: "<study file>: N evaluations (M not
  /// usable) in T s; <termination>", each variable start -> optimum, and
  /// the objective and constraints before and after; variables at a bound
  /// are flagged (AtBound).
  std::string BriefReport(const Study& study) const;
};

/// Runs the search. Throws InputError only for studies the loader would
/// reject (an unknown algorithm); evaluation errors stop the search cleanly.
TuneSummary Tune(const Study& study, const TuneOptions& options = {});

/// Maps u in [0, 1] to the variable (linear or logarithmic) and back.
double FromUnit(const DesignVariable& v, double u);
double ToUnit(const DesignVariable& v, double x);

/// Where a value sits in its variable's bounds.
enum class BoundSide { kInside, kLower, kUpper };
/// Within this fraction of the search interval [0, 1] (linear or
/// logarithmic, as searched) of a bound, a value is at it [-].
inline constexpr double kAtBoundFraction = 1e-3;
/// kLower / kUpper when x is within kAtBoundFraction of that bound.
BoundSide AtBound(const DesignVariable& v, double x);

}  // namespace railid

#endif  // RAILID_DESIGN_TUNE_H_
