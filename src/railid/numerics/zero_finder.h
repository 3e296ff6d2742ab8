// SPDX-License-Identifier: MIT
// All zeros of an analytic function in a rectangle, with a count
// certificate: subdivision with phase-tracked windings (winding.h), contour
// moments and box-restricted Newton in the small boxes, and acceptance of a
// box only when the multiplicities found add up to its winding
// (docs/spectrum.md sec. 3). Generic: nothing here knows about railways.
#ifndef RAILID_NUMERICS_ZERO_FINDER_H_
#define RAILID_NUMERICS_ZERO_FINDER_H_

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "railid/numerics/analytic_function.h"
#include "railid/numerics/winding.h"

namespace railid {

struct FoundZero {
  std::complex<double> w;
  int multiplicity = 1;
  /// |m D / D'| at w: the distance to the zero that Newton still predicts
  /// (an error estimate; 0 when D = 0 exactly). For a cluster, the box size.
  double newton_step = 0.0;
  /// log |D(w)| (-inf when D = 0 exactly).
  double log_abs_value = 0.0;
  /// A box whose winding is exactly the multiplicities of the zeros it holds.
  Rectangle box;
  /// True when the box shrank to ZeroFinderOptions::min_box_relative without
  /// separating its zeros: w is its centre, `multiplicity` their number.
  bool cluster = false;
};

struct ZeroFinderOptions {
  /// Boxes with more zeros are subdivided (the size of the moment problem);
  /// a single multiple zero of any order is still recognised.
  int max_zeros_per_box = 3;
  /// Boxes examined at most; the rest are reported as not located.
  int max_boxes = 20000;
  /// Evaluations of D at most (counting and locating together).
  int max_evaluations = 2000000;
  /// Newton stops when its step is below this times max(|w|, 1e-3 box).
  double newton_tolerance = 1e-13;
  /// Newton iterations per starting point.
  int max_newton_iterations = 60;
  /// Error allowed in the moment s_0 (in zeros); the Simpson panels are
  /// refined until the exact change of log D confirms it. The moments only
  /// seed Newton, so this is loose (1e-6 costs ~3x the evaluations).
  double moment_tolerance = 1e-3;
  /// |s_p - sum_j m_j zeta_j^p| (zeta in box units) allowed for p = 1..N,
  /// per zero, when a box is accepted.
  double moment_check_tolerance = 1e-2;
  /// Moment approximations closer than this (box units) are refined as one
  /// multiple zero first.
  double cluster_radius = 0.02;
  /// Boxes are not split below this times max(|centre|, 1e-3 region size);
  /// such a box is reported as a cluster.
  double min_box_relative = 1e-10;
  /// Retries with a shifted edge (by 1-10 % of the box size) when a zero
  /// lies on or next to an edge.
  int max_edge_shifts = 8;
  /// The region's edges are moved outward when a zero lies on them, but never
  /// past these limits (e.g. a branch cut left of the region): an edge that
  /// would cross its limit moves inward instead.
  Rectangle edge_limits{-HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL};
  /// Phase tracking (the evaluation budget above overrides its own).
  WindingOptions winding;
};

struct ZeroFinderResult {
  /// Sorted by real, then imaginary part.
  std::vector<FoundZero> zeros;
  /// The winding of the whole region: the number of zeros with multiplicity
  /// (-1 when it could not be computed).
  int certified_count = -1;
  /// Sum of the multiplicities in `zeros`.
  int found_count = 0;
  /// found_count == certified_count and every box was accepted.
  bool certified = false;
  int evaluations = 0;
  int boxes = 0;
  /// The region actually counted: the requested one, with edges moved
  /// outward by 1-10 % where a zero lay on them.
  Rectangle region;
  std::string message;
};

/// Finds all zeros of f in `region` (positive width and height). Pure in f,
/// deterministic, and thread-safe if f is.
ZeroFinderResult FindZeros(
    const AnalyticFunction& f,
    const Rectangle& region,
    const ZeroFinderOptions& options = ZeroFinderOptions());

}  // namespace railid

#endif  // RAILID_NUMERICS_ZERO_FINDER_H_
