// SPDX-License-Identifier: MIT
// Certified zero counting: the winding number of an analytic D along the
// boundary of a rectangle by adaptive phase tracking of arg D, with a
// double-sampling certificate (docs/spectrum.md sec. 2). Generic: nothing
// here knows about railways.
#ifndef RAILID_NUMERICS_WINDING_H_
#define RAILID_NUMERICS_WINDING_H_

#include <algorithm>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "railid/numerics/analytic_function.h"

namespace railid {

/// The closed rectangle [re_min, re_max] x [im_min, im_max] of the w plane.
struct Rectangle {
  double re_min = 0.0;
  double re_max = 0.0;
  double im_min = 0.0;
  double im_max = 0.0;
};

enum class WindingStatus {
  kOk,
  /// A zero on the boundary or within ~1e-12 of an edge length of it: shift
  /// that edge (`failed_edge`) and count again.
  kZeroNearContour,
  /// An evaluation was not ok or not finite, or D jumps along the boundary
  /// (a branch cut crosses it), or the winding is not an integer.
  kNotAnalytic,
  /// WindingOptions::max_evaluations was reached.
  kBudgetExhausted,
};

const char* ToString(WindingStatus status);

struct WindingOptions {
  /// The first pass takes at most edge / min_steps_per_edge per step; the
  /// verification pass halves every step.
  int min_steps_per_edge = 8;
  /// Largest |change of arg D| accepted in one step (R6).
  double max_phase_step = 0.78539816339744831;  // pi / 4
  /// Largest |D_{k+1} / D_k - 1| accepted in one step (R6).
  double max_ratio_change = 0.9;
  /// The step grows by `growth` after a step with |change of arg D| below
  /// this.
  double grow_phase = 0.19634954084936207;  // pi / 16
  double growth = 1.5;
  /// Steps are also limited to predicted_change / |D'/D|, the analytic
  /// prediction of |change of log D| per step.
  double predicted_change = 0.39269908169872414;  // pi / 8
  /// Give up (zero near contour, or a discontinuity) when a step falls below
  /// this fraction of the edge length.
  double min_step_fraction = 1e-12;
  /// The winding must be this close to an integer.
  double integer_tolerance = 1e-6;
  /// Evaluations of D allowed in one call.
  int max_evaluations = 1000000;
};

/// A boundary point with its composite-Simpson weight: for an analytic D,
/// sum_k weight_k w_k^p (D'/D)_k / (2 pi i) approximates the moment
/// s_p = sum_j m_j w_j^p over the zeros inside.
struct BoundarySample {
  std::complex<double> w;
  std::complex<double> log_derivative;
  std::complex<double> weight;
};

struct WindingResult {
  /// The number of zeros inside, with multiplicity (valid when kOk).
  int count = 0;
  /// Total change of arg D along the boundary / 2 pi.
  double raw_winding = 0.0;
  WindingStatus status = WindingStatus::kOk;
  int evaluations = 0;
  /// 0 bottom, 1 right, 2 top, 3 left (counterclockwise order); -1 if kOk.
  int failed_edge = -1;
  /// Where tracking stopped (kZeroNearContour, kNotAnalytic).
  std::complex<double> failure_point;
  /// The verified samples, counterclockwise from (re_min, im_min).
  std::vector<BoundarySample> samples;
  std::string message;
};

/// Counts the zeros of f inside `rectangle` (which must have positive width
/// and height). Never rounds a doubtful winding: every step of the phase
/// track is confirmed by its midpoint, and anything that cannot be
/// confirmed is reported through `status`.
WindingResult CountZeros(const AnalyticFunction& f,
                         const Rectangle& rectangle,
                         const WindingOptions& options = WindingOptions());

/// The moments s_p = (1 / 2 pi i) oint zeta^p D'/D dw, p = 0..p_max, with
/// zeta = (w - centre) / scale, from boundary samples; for an analytic D,
/// s_p = sum_j m_j zeta_j^p over the zeros inside (Delves-Lyness).
std::vector<std::complex<double>> ContourMoments(
    const std::vector<BoundarySample>& samples,
    std::complex<double> centre,
    double scale,
    int p_max);

/// The zeros (in the scaled variable zeta) of the polynomial whose n roots
/// have the power sums s[1..n] (Newton's identities and the companion
/// matrix): the zeros inside the contour when s are its moments with s_0 = n.
/// Ill-conditioned for clustered zeros and n >~ 5; a starting point for
/// Newton, not a result.
std::vector<std::complex<double>> ZerosFromMoments(
    const std::vector<std::complex<double>>& s, int n);

namespace internal {

/// One evaluation of D on a contour.
struct ContourNode {
  std::complex<double> w;
  std::complex<double> log_value;
  std::complex<double> log_derivative;
};

/// D along a straight segment as verified panels: nodes[2k], nodes[2k + 1]
/// (the exact midpoint) and nodes[2k + 2] are the start, middle and end of
/// panel k; every coarse step (2k -> 2k + 2) passed the step tests, and so did
/// both of its halves.
struct EdgeTrace {
  std::vector<ContourNode> nodes;

  /// The change of arg D along the segment (sum of wrapped increments).
  double Phase() const;
  EdgeTrace Reversed() const;
};

/// Evaluates and traces with one evaluation counter; not thread-safe (each
/// count or search owns one). `f` must outlive the tracer.
class Tracer {
 public:
  Tracer(const AnalyticFunction& f, const WindingOptions& options);

  /// kOk, kZeroNearContour (D = 0 exactly at w), kNotAnalytic (not ok or not
  /// finite) or kBudgetExhausted.
  WindingStatus Evaluate(std::complex<double> w, ContourNode* node);
  /// Traces the segment start.w -> end.w (both evaluated).
  WindingStatus Trace(const ContourNode& start,
                      const ContourNode& end,
                      EdgeTrace* trace);
  /// Splits `trace` at `point` (on the segment, strictly inside): `first`
  /// ends and `second` starts with the node at exactly `point`.
  WindingStatus Split(const EdgeTrace& trace,
                      std::complex<double> point,
                      EdgeTrace* first,
                      EdgeTrace* second);
  /// Appends composite-Simpson samples of `trace`, each panel refined until
  /// the quadrature of D'/D matches the exact change of log D over it to
  /// max(per_length * its length, per_panel).
  WindingStatus AppendMomentSamples(const EdgeTrace& trace,
                                    double per_length,
                                    double per_panel,
                                    std::vector<BoundarySample>* samples);

  int evaluations() const { return evaluations_; }
  std::complex<double> failure_point() const { return failure_point_; }
  const std::string& message() const { return message_; }

 private:
  struct StepCheck;
  StepCheck CheckStep(const ContourNode& a, const ContourNode& b) const;
  WindingStatus AppendVerifiedPanel(const ContourNode& a,
                                    const ContourNode& b,
                                    double min_length,
                                    int jumps,
                                    std::vector<ContourNode>* nodes);
  WindingStatus RefineSimpson(const ContourNode& a,
                              const ContourNode& m,
                              const ContourNode& b,
                              double allowed,
                              double parent_error,
                              int depth,
                              std::vector<BoundarySample>* samples);
  WindingStatus Fail(WindingStatus status,
                     std::complex<double> where,
                     const std::string& why);
  WindingStatus TooShort(const ContourNode& a, const ContourNode& b);

  const AnalyticFunction& f_;
  WindingOptions options_;
  int evaluations_ = 0;
  std::complex<double> failure_point_;
  std::string message_;
};

/// The change of log D from a to b with the phase wrapped to [-pi, pi].
std::complex<double> LogIncrement(const ContourNode& a, const ContourNode& b);

inline std::complex<double> Centre(const Rectangle& r) {
  return {0.5 * (r.re_min + r.re_max), 0.5 * (r.im_min + r.im_max)};
}
/// Half the longer side.
inline double HalfSize(const Rectangle& r) {
  return 0.5 * std::max(r.re_max - r.re_min, r.im_max - r.im_min);
}
inline bool Contains(const Rectangle& r, std::complex<double> w) {
  return w.real() >= r.re_min && w.real() <= r.re_max && w.imag() >= r.im_min &&
         w.imag() <= r.im_max;
}
inline std::complex<double> Clamp(const Rectangle& r, std::complex<double> w) {
  return {std::clamp(w.real(), r.re_min, r.re_max),
          std::clamp(w.imag(), r.im_min, r.im_max)};
}

/// Traces the four edges of `rectangle` counterclockwise from
/// (re_min, im_min): bottom, right, top, left. On failure `failed_edge` is
/// the edge being traced.
WindingStatus TraceRectangle(Tracer* tracer,
                             const Rectangle& rectangle,
                             std::array<EdgeTrace, 4>* edges,
                             int* failed_edge);

/// The winding number of the closed contour made of `edges`; kNotAnalytic
/// if the total phase / 2 pi is not within `integer_tolerance` of an integer.
WindingStatus WindingNumber(const std::array<EdgeTrace, 4>& edges,
                            double integer_tolerance,
                            int* count,
                            double* raw_winding);

/// Splits a rectangle whose edges are traced into two by the vertical
/// (re = at) or horizontal (im = at) line `at`: the children's outer edges
/// are pieces of `edges` (only the cut is traced), so their windings add up
/// to the parent's. `low` is the left (bottom) child.
WindingStatus SplitRectangle(Tracer* tracer,
                             const Rectangle& rectangle,
                             const std::array<EdgeTrace, 4>& edges,
                             bool vertical,
                             double at,
                             std::array<EdgeTrace, 4>* low,
                             std::array<EdgeTrace, 4>* high);

/// The moments s_p (p <= p_max) of a traced rectangle in box units
/// (centre Centre(r), scale HalfSize(r)), the Simpson panels refined until
/// s_0 is within `tolerance` (zeros) of the exact count; infinity: no
/// refinement (no evaluations).
WindingStatus RectangleMoments(Tracer* tracer,
                               const Rectangle& rectangle,
                               const std::array<EdgeTrace, 4>& edges,
                               double tolerance,
                               int p_max,
                               std::vector<std::complex<double>>* s);

}  // namespace internal
}  // namespace railid

#endif  // RAILID_NUMERICS_WINDING_H_
