// SPDX-License-Identifier: MIT
// `identify sweep` as a library call: every quantity of the study on a 1-D
// or 2-D grid of its variables (the others at their start values), in
// parallel with std::thread. Each point is evaluated independently and
// stored at its grid index, so the result is identical for any number of
// threads.
#ifndef RAILID_DESIGN_SWEEP_H_
#define RAILID_DESIGN_SWEEP_H_

#include <functional>
#include <string>
#include <vector>

#include "railid/design/candidate.h"
#include "railid/design/study.h"

namespace railid {

/// One grid axis: a variable of the study and its number of points.
struct SweepAxis {
  std::string variable;  ///< a key of the study's variables
  int points = 20;       ///< >= 2, from lower to upper bound inclusive
};

struct SweepOptions {
  /// One or two axes, each a variable of the study with 2..10000 points;
  /// checked against the study by Sweep() (where() "axes").
  std::vector<SweepAxis> axes;
  /// Worker threads, 1..256.
  int threads = 1;
  /// Called as points complete with (done, total); from the worker threads,
  /// serialised by a mutex; may be empty.
  std::function<void(int, int)> progress;

  /// Throws InputError whose where() names the bad field ("threads") for
  /// what can be judged without the study.
  void Validate() const;
};

struct SweepSummary {
  std::vector<SweepAxis> axes;
  std::vector<int> axis_variable;           ///< index into study.variables
  std::vector<std::vector<double>> values;  ///< the grid values per axis
  /// Row-major: the last axis varies fastest.
  std::vector<CandidateEvaluation> points;
  int failed_points = 0;  ///< points with a quantity not ok
  int best_index = -1;    ///< the best point (BetterCandidate), -1: none
  int threads = 1;        ///< the worker threads used
  double time_s = 0.0;

  /// What `identify sweep` prints: "<study file>: N points (M not usable)
  /// in T s on J threads" and the best grid point with its objective.
  std::string BriefReport(const Study& study) const;
};

/// The grid of one axis: linear or logarithmic between the bounds, as the
/// variable's scale.
std::vector<double> AxisValues(const DesignVariable& v, int points);

/// Throws InputError for bad options (SweepOptions::Validate), and with
/// where() "axes" for an unknown variable, a repeated axis, fewer than 2 or
/// more than 10000 points, or more than two axes. An exception in an
/// evaluation (an internal error) is rethrown after the workers have
/// stopped.
SweepSummary Sweep(const Study& study, const SweepOptions& options);

}  // namespace railid

#endif  // RAILID_DESIGN_SWEEP_H_
