// SPDX-License-Identifier: MIT
// Adaptive phase tracking of arg D along straight segments and the winding
// number of a rectangle (docs/spectrum.md sec. 2).
#include "railid/numerics/winding.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {
namespace internal {
namespace {

using Cx = std::complex<double>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A failed step across which the analytic prediction |D'/D dw| is below this
// at both ends (D should be nearly constant there, yet it is not) is
// "jump-like"; kJumpStrikes of them in a row at one place are a
// discontinuity, e.g. a branch cut crossing the contour. A zero near the
// step cannot look like this: it makes |D'/D dw| >= ~2 at the step's ends.
constexpr double kJumpPrediction = 0.02;
constexpr int kJumpStrikes = 3;
// When the step underflows, |D'/D| h above this means D still varies on the
// step's scale (a zero on or next to the contour), below it a jump.
constexpr double kZeroVariation = 1e-3;
// Absolute slack of the trapezoid test below: rounding of log D and of D'/D.
constexpr double kTrapezoidFloor = 1e-6;
// Halvings of one Simpson panel for the moment quadrature.
constexpr int kMaxSimpsonDepth = 8;

bool IsFinite(Cx z) {
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}

}  // namespace

Cx LogIncrement(const ContourNode& a, const ContourNode& b) {
  const Cx d = b.log_value - a.log_value;
  return {d.real(), std::remainder(d.imag(), kTwoPi)};
}

double EdgeTrace::Phase() const {
  double phase = 0.0;
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    phase += LogIncrement(nodes[k], nodes[k + 1]).imag();
  }
  return phase;
}

EdgeTrace EdgeTrace::Reversed() const {
  EdgeTrace reversed;
  reversed.nodes.assign(nodes.rbegin(), nodes.rend());
  return reversed;
}

struct Tracer::StepCheck {
  bool pass = false;
  bool jump_like = false;
  double phase = 0.0;
};

Tracer::Tracer(const AnalyticFunction& f, const WindingOptions& options)
    : f_(f), options_(options) {
  RAILID_CHECK(options_.min_steps_per_edge >= 1,
               "min_steps_per_edge = " << options_.min_steps_per_edge);
}

WindingStatus Tracer::Fail(WindingStatus status,
                           Cx where,
                           const std::string& why) {
  failure_point_ = where;
  std::ostringstream out;
  out << why << " at w = " << where;
  message_ = out.str();
  return status;
}

WindingStatus Tracer::Evaluate(Cx w, ContourNode* node) {
  if (evaluations_ >= options_.max_evaluations) {
    return Fail(
        WindingStatus::kBudgetExhausted, w, "evaluation budget exhausted");
  }
  ++evaluations_;
  const AnalyticSample s = f_(w);
  node->w = w;
  node->log_value = s.log_value;
  node->log_derivative = s.log_derivative;
  if (!s.ok) return Fail(WindingStatus::kNotAnalytic, w, "D not defined");
  if (s.log_value.real() == -kInfinity) {
    return Fail(WindingStatus::kZeroNearContour, w, "D = 0 on the contour");
  }
  if (!IsFinite(s.log_value) || !IsFinite(s.log_derivative)) {
    return Fail(WindingStatus::kNotAnalytic, w, "log D or D'/D not finite");
  }
  return WindingStatus::kOk;
}

// The three R6 tests of one step a -> b: |change of arg D| <= pi/4,
// |D_b/D_a - 1| < 0.9, and the change of log D agrees with the trapezoid
// rule on the analytic D'/D (which catches a step that silently skips a
// full turn or jumps). The trapezoid error of a smooth D'/D is O(h^3 g'')
// while |g_b - g_a| h is O(h^2 g'), so the bound below is loose for analytic
// D and tight for a jump.
Tracer::StepCheck Tracer::CheckStep(const ContourNode& a,
                                    const ContourNode& b) const {
  const Cx dw = b.w - a.w;
  const Cx dl = LogIncrement(a, b);
  const Cx ga = a.log_derivative * dw;
  const Cx gb = b.log_derivative * dw;
  const Cx trapezoid = 0.5 * (ga + gb);
  const double ratio =
      dl.real() > 1.0 ? kInfinity : std::abs(std::exp(dl) - 1.0);
  const double bound =
      kTrapezoidFloor + 0.1 * std::abs(trapezoid) + 0.5 * std::abs(gb - ga);
  StepCheck check;
  check.phase = dl.imag();
  // Written so that NaN fails.
  check.pass = std::abs(dl.imag()) <= options_.max_phase_step &&
               ratio < options_.max_ratio_change &&
               std::abs(dl - trapezoid) <= bound;
  check.jump_like = !check.pass && std::abs(ga) < kJumpPrediction &&
                    std::abs(gb) < kJumpPrediction;
  return check;
}

WindingStatus Tracer::TooShort(const ContourNode& a, const ContourNode& b) {
  const double variation =
      std::max(std::abs(a.log_derivative), std::abs(b.log_derivative)) *
      std::abs(b.w - a.w);
  if (variation >= kZeroVariation) {
    return Fail(WindingStatus::kZeroNearContour,
                a.w,
                "step below the minimum next to a zero");
  }
  return Fail(WindingStatus::kNotAnalytic,
              a.w,
              "step below the minimum where D'/D predicts no change: D is "
              "discontinuous");
}

// The verification ("double sampling") pass: a coarse step a -> b is kept
// only if both halves pass the step tests too, else it is split and each
// half verified in turn. `nodes` ends with a on entry.
WindingStatus Tracer::AppendVerifiedPanel(const ContourNode& a,
                                          const ContourNode& b,
                                          double min_length,
                                          int jumps,
                                          std::vector<ContourNode>* nodes) {
  RAILID_CHECK(!nodes->empty() && nodes->back().w == a.w,
               "panel does not continue the trace");
  ContourNode m;
  const WindingStatus status = Evaluate(0.5 * (a.w + b.w), &m);
  if (status != WindingStatus::kOk) return status;
  const StepCheck whole = CheckStep(a, b);
  const StepCheck left = CheckStep(a, m);
  const StepCheck right = CheckStep(m, b);
  if (whole.pass && left.pass && right.pass) {
    // All three within pi/4, so no 2 pi can hide between them.
    RAILID_CHECK(std::abs(left.phase + right.phase - whole.phase) < 1e-9,
                 "inconsistent phases " << left.phase << " + " << right.phase
                                        << " vs " << whole.phase);
    nodes->push_back(m);
    nodes->push_back(b);
    return WindingStatus::kOk;
  }
  if (std::abs(b.w - a.w) < 2.0 * min_length) {
    return TooShort(a, b);
  }
  const bool jump_like = (!whole.pass && whole.jump_like) ||
                         (!left.pass && left.jump_like) ||
                         (!right.pass && right.jump_like);
  jumps = jump_like ? jumps + 1 : 0;
  if (jumps >= kJumpStrikes) {
    return Fail(WindingStatus::kNotAnalytic,
                m.w,
                "D jumps across the contour (a branch cut?)");
  }
  const WindingStatus first =
      AppendVerifiedPanel(a, m, min_length, jumps, nodes);
  if (first != WindingStatus::kOk) return first;
  return AppendVerifiedPanel(m, b, min_length, jumps, nodes);
}

WindingStatus Tracer::Trace(const ContourNode& start,
                            const ContourNode& end,
                            EdgeTrace* trace) {
  const Cx delta = end.w - start.w;
  const double length = std::abs(delta);
  RAILID_CHECK(length > 0.0, "empty segment at " << start.w);
  const Cx unit = delta / length;
  const double h_max = length / options_.min_steps_per_edge;
  const double h_min = options_.min_step_fraction * length;
  // Steps are limited by h_max and by the prediction |D'/D| h <= pi/8.
  auto limit = [&](double h, const ContourNode& at) {
    return std::min(
        {h, h_max, options_.predicted_change / std::abs(at.log_derivative)});
  };
  trace->nodes.assign(1, start);
  ContourNode current = start;
  double t = 0.0;
  double h = limit(h_max, start);
  double variation = 0.0;  // max |D'/D| h of the last failed step
  int jumps = 0;
  while (true) {
    if (h < h_min) {
      const double v =
          std::max(variation, std::abs(current.log_derivative) * h);
      return v >= kZeroVariation
                 ? Fail(WindingStatus::kZeroNearContour,
                        current.w,
                        "step below the minimum next to a zero")
                 : Fail(WindingStatus::kNotAnalytic,
                        current.w,
                        "step below the minimum where D'/D predicts no "
                        "change: D is discontinuous");
    }
    const double remaining = length - t;
    bool last = false;
    if (h >= remaining) {
      h = remaining;
      last = true;
    } else if (h > 0.8 * remaining) {
      h = 0.5 * remaining;  // no sliver at the end
    }
    ContourNode next = end;
    if (!last) {
      const WindingStatus status = Evaluate(start.w + (t + h) * unit, &next);
      if (status != WindingStatus::kOk) return status;
    }
    const StepCheck check = CheckStep(current, next);
    if (check.pass) {
      const WindingStatus status =
          AppendVerifiedPanel(current, next, h_min, 0, &trace->nodes);
      if (status != WindingStatus::kOk) return status;
      if (last) return WindingStatus::kOk;
      t += h;
      current = next;
      jumps = 0;
      variation = 0.0;
      const bool grow = std::abs(check.phase) < options_.grow_phase;
      h = limit(grow ? h * options_.growth : h, current);
    } else {
      jumps = check.jump_like ? jumps + 1 : 0;
      if (jumps >= kJumpStrikes) {
        return Fail(WindingStatus::kNotAnalytic,
                    current.w,
                    "D jumps across the contour (a branch cut?)");
      }
      variation = std::max(std::abs(current.log_derivative),
                           std::abs(next.log_derivative)) *
                  h;
      h *= 0.5;
    }
  }
}

WindingStatus Tracer::Split(const EdgeTrace& trace,
                            Cx point,
                            EdgeTrace* first,
                            EdgeTrace* second) {
  const std::vector<ContourNode>& nodes = trace.nodes;
  RAILID_CHECK(nodes.size() >= 3 && nodes.size() % 2 == 1,
               "not a panel trace: " << nodes.size() << " nodes");
  const Cx origin = nodes.front().w;
  const Cx delta = nodes.back().w - origin;
  const double length = std::abs(delta);
  const Cx unit = delta / length;
  auto param = [&](Cx w) { return std::real((w - origin) * std::conj(unit)); };
  const double tc = param(point);
  RAILID_CHECK(tc > 0.0 && tc < length,
               "split point " << point << " not inside");
  size_t k = 0;  // the panel nodes[2k] .. nodes[2k + 2] containing point
  while (param(nodes[2 * k + 2].w) < tc) ++k;
  const ContourNode& a = nodes[2 * k];
  const ContourNode& m = nodes[2 * k + 1];
  const ContourNode& b = nodes[2 * k + 2];
  if (b.w == point) {  // an existing panel end: no evaluations
    first->nodes.assign(nodes.begin(), nodes.begin() + 2 * k + 3);
    second->nodes.assign(nodes.begin() + 2 * k + 2, nodes.end());
    return WindingStatus::kOk;
  }
  ContourNode c = m;
  if (m.w != point) {
    const WindingStatus status = Evaluate(point, &c);
    if (status != WindingStatus::kOk) return status;
  }
  const double h_min = options_.min_step_fraction * length;
  first->nodes.assign(nodes.begin(), nodes.begin() + 2 * k + 1);
  WindingStatus status = AppendVerifiedPanel(a, c, h_min, 0, &first->nodes);
  if (status != WindingStatus::kOk) return status;
  second->nodes.assign(1, c);
  status = AppendVerifiedPanel(c, b, h_min, 0, &second->nodes);
  if (status != WindingStatus::kOk) return status;
  second->nodes.insert(
      second->nodes.end(), nodes.begin() + 2 * k + 3, nodes.end());
  // Finer sampling must not change the phase; if it does, the coarse panel
  // skipped a turn next to a zero and the edge cannot be trusted.
  if (std::abs(first->Phase() + second->Phase() - trace.Phase()) > 1e-6) {
    return Fail(WindingStatus::kZeroNearContour,
                point,
                "refinement changed the phase of an edge");
  }
  return WindingStatus::kOk;
}

// Adaptive Simpson on one panel with an exact error indicator: the integral
// of D'/D over the panel is the (known) change of log D. Each half gets half
// the allowance, so the panel's total stays within it; refinement also stops
// when halving no longer cuts the error (the rounding or noise floor of D:
// a verified panel is short enough for the error to fall ~32x per halving).
WindingStatus Tracer::RefineSimpson(const ContourNode& a,
                                    const ContourNode& m,
                                    const ContourNode& b,
                                    double allowed,
                                    double parent_error,
                                    int depth,
                                    std::vector<BoundarySample>* samples) {
  const Cx dw = b.w - a.w;
  const Cx exact = LogIncrement(a, m) + LogIncrement(m, b);
  const Cx simpson =
      dw / 6.0 * (a.log_derivative + 4.0 * m.log_derivative + b.log_derivative);
  const double error = std::abs(simpson - exact);
  if (error <= allowed || depth >= kMaxSimpsonDepth ||
      error > 0.25 * parent_error) {
    samples->push_back({a.w, a.log_derivative, dw / 6.0});
    samples->push_back({m.w, m.log_derivative, dw * (4.0 / 6.0)});
    samples->push_back({b.w, b.log_derivative, dw / 6.0});
    return WindingStatus::kOk;
  }
  ContourNode q1, q2;
  WindingStatus status = Evaluate(0.5 * (a.w + m.w), &q1);
  if (status != WindingStatus::kOk) return status;
  status = Evaluate(0.5 * (m.w + b.w), &q2);
  if (status != WindingStatus::kOk) return status;
  const double hidden =
      std::abs((LogIncrement(a, q1) + LogIncrement(q1, m)).imag() -
               LogIncrement(a, m).imag()) +
      std::abs((LogIncrement(m, q2) + LogIncrement(q2, b)).imag() -
               LogIncrement(m, b).imag());
  if (hidden > 1e-6) {
    return Fail(WindingStatus::kZeroNearContour,
                m.w,
                "refinement changed the phase of an edge");
  }
  status = RefineSimpson(a, q1, m, 0.5 * allowed, error, depth + 1, samples);
  if (status != WindingStatus::kOk) return status;
  return RefineSimpson(m, q2, b, 0.5 * allowed, error, depth + 1, samples);
}

WindingStatus Tracer::AppendMomentSamples(
    const EdgeTrace& trace,
    double per_length,
    double per_panel,
    std::vector<BoundarySample>* samples) {
  const std::vector<ContourNode>& nodes = trace.nodes;
  for (size_t k = 0; k + 2 < nodes.size(); k += 2) {
    const double allowed =
        std::max(per_length * std::abs(nodes[k + 2].w - nodes[k].w), per_panel);
    const WindingStatus status = RefineSimpson(
        nodes[k], nodes[k + 1], nodes[k + 2], allowed, kInfinity, 0, samples);
    if (status != WindingStatus::kOk) return status;
  }
  return WindingStatus::kOk;
}

WindingStatus TraceRectangle(Tracer* tracer,
                             const Rectangle& r,
                             std::array<EdgeTrace, 4>* edges,
                             int* failed_edge) {
  RAILID_CHECK(r.re_max > r.re_min && r.im_max > r.im_min,
               "degenerate rectangle [" << r.re_min << ", " << r.re_max
                                        << "] x [" << r.im_min << ", "
                                        << r.im_max << "]");
  const std::array<Cx, 4> corners = {Cx(r.re_min, r.im_min),
                                     Cx(r.re_max, r.im_min),
                                     Cx(r.re_max, r.im_max),
                                     Cx(r.re_min, r.im_max)};
  std::array<ContourNode, 4> nodes;
  for (int i = 0; i < 4; ++i) {
    *failed_edge = i;
    const WindingStatus status = tracer->Evaluate(corners[i], &nodes[i]);
    if (status != WindingStatus::kOk) return status;
  }
  for (int i = 0; i < 4; ++i) {
    *failed_edge = i;
    const WindingStatus status =
        tracer->Trace(nodes[i], nodes[(i + 1) % 4], &(*edges)[i]);
    if (status != WindingStatus::kOk) return status;
  }
  *failed_edge = -1;
  return WindingStatus::kOk;
}

WindingStatus RectangleMoments(Tracer* tracer,
                               const Rectangle& r,
                               const std::array<EdgeTrace, 4>& edges,
                               double tolerance,
                               int p_max,
                               std::vector<Cx>* s) {
  // The error budget of the contour integral is shared between the panels
  // half by length and half equally, so that the tiny panels next to a zero
  // hugging an edge are not held to a length share they can never meet.
  const double budget = kTwoPi * tolerance;
  size_t panels = 0;
  for (const EdgeTrace& edge : edges) panels += edge.nodes.size() / 2;
  const double per_length =
      0.25 * budget / (r.re_max - r.re_min + r.im_max - r.im_min);
  const double per_panel = 0.5 * budget / static_cast<double>(panels);
  std::vector<BoundarySample> samples;
  for (const EdgeTrace& edge : edges) {
    const WindingStatus status =
        tracer->AppendMomentSamples(edge, per_length, per_panel, &samples);
    if (status != WindingStatus::kOk) return status;
  }
  *s = ContourMoments(samples, Centre(r), HalfSize(r), p_max);
  return WindingStatus::kOk;
}

WindingStatus SplitRectangle(Tracer* tracer,
                             const Rectangle& r,
                             const std::array<EdgeTrace, 4>& edges,
                             bool vertical,
                             double at,
                             std::array<EdgeTrace, 4>* low,
                             std::array<EdgeTrace, 4>* high) {
  // Vertical: bottom (left -> right) and top (right -> left) are split, the
  // cut runs upward; horizontal: right (up) and left (down), cut leftward.
  const int first = vertical ? 0 : 1;
  const int second = vertical ? 2 : 3;
  const Cx p = vertical ? Cx(at, r.im_min) : Cx(r.re_max, at);
  const Cx q = vertical ? Cx(at, r.im_max) : Cx(r.re_min, at);
  EdgeTrace a0, a1, b0, b1, cut;
  WindingStatus status = tracer->Split(edges[first], p, &a0, &a1);
  if (status == WindingStatus::kOk) {
    status = tracer->Split(edges[second], q, &b0, &b1);
  }
  if (status == WindingStatus::kOk) {
    status = tracer->Trace(a0.nodes.back(), b0.nodes.back(), &cut);
  }
  if (status != WindingStatus::kOk) return status;
  if (vertical) {
    *low = {a0, cut, b1, edges[3]};
    *high = {a1, edges[1], b0, cut.Reversed()};
  } else {
    *low = {edges[0], a0, cut, b1};
    *high = {cut.Reversed(), a1, edges[2], b0};
  }
  return WindingStatus::kOk;
}

WindingStatus WindingNumber(const std::array<EdgeTrace, 4>& edges,
                            double integer_tolerance,
                            int* count,
                            double* raw_winding) {
  double phase = 0.0;
  for (const EdgeTrace& edge : edges) phase += edge.Phase();
  *raw_winding = phase / kTwoPi;
  *count = static_cast<int>(std::lround(*raw_winding));
  return std::abs(*raw_winding - *count) <= integer_tolerance
             ? WindingStatus::kOk
             : WindingStatus::kNotAnalytic;
}

}  // namespace internal

const char* ToString(WindingStatus status) {
  switch (status) {
    case WindingStatus::kOk:
      return "ok";
    case WindingStatus::kZeroNearContour:
      return "zero near contour";
    case WindingStatus::kNotAnalytic:
      return "not analytic";
    case WindingStatus::kBudgetExhausted:
      return "evaluation budget exhausted";
  }
  return "unknown";
}

std::vector<std::complex<double>> ContourMoments(
    const std::vector<BoundarySample>& samples,
    std::complex<double> centre,
    double scale,
    int p_max) {
  std::vector<std::complex<double>> s(p_max + 1, 0.0);
  for (const BoundarySample& sample : samples) {
    const std::complex<double> zeta = (sample.w - centre) / scale;
    std::complex<double> term = sample.weight * sample.log_derivative /
                                std::complex<double>(0.0, kTwoPi);
    for (int p = 0; p <= p_max; ++p, term *= zeta) s[p] += term;
  }
  return s;
}

std::vector<std::complex<double>> ZerosFromMoments(
    const std::vector<std::complex<double>>& s, int n) {
  RAILID_CHECK(n >= 1 && static_cast<int>(s.size()) > n,
               n << " zeros from " << s.size() << " moments");
  using Cx = std::complex<double>;
  std::vector<Cx> e(n + 1);  // elementary symmetric polynomials
  e[0] = 1.0;
  for (int k = 1; k <= n; ++k) {
    Cx sum = 0.0;
    for (int i = 1; i <= k; ++i) {
      sum += (i % 2 == 1 ? 1.0 : -1.0) * e[k - i] * s[i];
    }
    e[k] = sum / static_cast<double>(k);
  }
  // zeta^n + c_{n-1} zeta^{n-1} + ... + c_0 with c_{n-k} = (-1)^k e_k.
  Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(n, n);
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  for (int k = 1; k <= n; ++k) {
    companion(n - k, n - 1) = (k % 2 == 1 ? 1.0 : -1.0) * e[k];
  }
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(companion, false);
  std::vector<Cx> zeros(n);
  for (int i = 0; i < n; ++i) zeros[i] = solver.eigenvalues()(i);
  return zeros;
}

WindingResult CountZeros(const AnalyticFunction& f,
                         const Rectangle& rectangle,
                         const WindingOptions& options) {
  internal::Tracer tracer(f, options);
  std::array<internal::EdgeTrace, 4> edges;
  WindingResult result;
  result.status =
      internal::TraceRectangle(&tracer, rectangle, &edges, &result.failed_edge);
  result.evaluations = tracer.evaluations();
  if (result.status != WindingStatus::kOk) {
    result.failure_point = tracer.failure_point();
    result.message = tracer.message();
    return result;
  }
  result.status = internal::WindingNumber(
      edges, options.integer_tolerance, &result.count, &result.raw_winding);
  if (result.status != WindingStatus::kOk) {
    std::ostringstream out;
    out << "winding " << result.raw_winding << " is not an integer";
    result.message = out.str();
    return result;
  }
  // Plain Simpson weights on the verified panels (no extra evaluations).
  for (const internal::EdgeTrace& edge : edges) {
    tracer.AppendMomentSamples(edge,
                               std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::infinity(),
                               &result.samples);
  }
  return result;
}

}  // namespace railid
