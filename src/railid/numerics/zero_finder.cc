// SPDX-License-Identifier: MIT
// Subdivision, contour moments, box-restricted Newton with deflation, and
// multiplicities from small-circle windings (docs/spectrum.md sec. 3).
#include "railid/numerics/zero_finder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <utility>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {
namespace {

using Cx = std::complex<double>;
using internal::Centre;
using internal::Clamp;
using internal::Contains;
using internal::ContourNode;
using internal::EdgeTrace;
using internal::HalfSize;
using internal::Tracer;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Splits at 0.5 +- kSplitOffset of the box (sign alternating with depth), so
// that zeros placed symmetrically in the region do not land on cuts.
constexpr double kSplitOffset = 0.0137;
// The local multiplicity is the winding on a circle of kCirclePoints points
// around a converged zero; radii (times max(|z|, box)) are tried in turn
// until every sample of (D'/D)(w)(w - z) is within kCircleConsistency of
// the same integer: first smaller ones (another zero close by), then larger
// ones (a zero known only roughly, e.g. a multiple zero of a noisy D).
// Radii below 8 times Newton's error estimate are skipped. Zeros closer
// than ~1e-13 relative are reported as one multiple zero.
constexpr int kCirclePoints = 8;
constexpr std::array<double, 6> kCircleRadii = {
    1e-9, 1e-11, 1e-13, 1e-7, 1e-5, 1e-3};
constexpr double kCircleConsistency = 0.2;
// A box with more than max_zeros_per_box zeros is solved directly only if
// the variance of its zeros (box units) is below this: one tight cluster.
constexpr double kClusterSpread = 1e-2;
// Backtracking halvings of a Newton step; a simple step below kStagnation
// times the scale that does not decrease |D| within kFloorHalvings may be
// the rounding floor (then probed, at most kMaxProbes times per run).
constexpr int kMaxHalvings = 20;
constexpr int kFloorHalvings = 6;
constexpr double kStagnation = 1e-4;
constexpr int kMaxProbes = 3;
// Two strikes (an iteration that can neither decrease |D| nor stay in the
// box) end a Newton run.
constexpr int kMaxStrikes = 2;
// |s_0 - N| above which the moment quadrature is not trusted.
constexpr double kMomentSanity = 0.1;

struct Box {
  Rectangle r;
  std::array<EdgeTrace, 4> edges;  // bottom, right, top, left (ccw)
  int count = 0;
  int depth = 0;
  std::vector<FoundZero> seeds;  // zeros located in the parent box
};

// Deterministic "random" fraction in [0.01, 0.10) (splitmix64 of key).
double ShiftFraction(uint64_t key) {
  uint64_t z = key + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 0.01 + 0.09 * static_cast<double>(z >> 11) / 9007199254740992.0;
}

class ZeroFinder {
 public:
  ZeroFinder(const AnalyticFunction& f, const ZeroFinderOptions& options)
      : options_(options), tracer_(f, TracerOptions(options)) {
    RAILID_CHECK(options_.max_zeros_per_box >= 1,
                 "max_zeros_per_box = " << options_.max_zeros_per_box);
  }

  ZeroFinderResult Run(const Rectangle& region);

 private:
  static WindingOptions TracerOptions(const ZeroFinderOptions& options) {
    WindingOptions winding = options.winding;
    winding.max_evaluations = options.max_evaluations;
    return winding;
  }
  bool Budget() const {
    return tracer_.evaluations() < options_.max_evaluations;
  }
  bool TraceRoot(const Rectangle& region, Box* root);
  bool Split(const Box& box, Box* low, Box* high);
  bool Moments(const Box& box, int p_max, bool refine, std::vector<Cx>* s);
  bool Locate(const Box& box, std::vector<FoundZero>* zeros);
  bool Accept(const std::vector<Cx>& s) const;
  // These work on box_ with the zeros found_ so far divided out.
  bool Newton(Cx start, int multiplicity, int max_multiplicity, FoundZero* z);
  int Probe(Cx w, double radius, double log_abs, ContourNode* lowest);
  bool Finish(Cx w, double error, FoundZero* zero);
  int Multiplicity(Cx z, double error);
  Cx Deflated(const ContourNode& node) const;
  double DeflatedLogAbs(const ContourNode& node) const;

  ZeroFinderOptions options_;
  Tracer tracer_;
  double region_scale_ = 0.0;
  std::ostringstream notes_;
  const Box* box_ = nullptr;
  const std::vector<FoundZero>* found_ = nullptr;
};

// D'/D and log|D| with the zeros found so far divided out.
Cx ZeroFinder::Deflated(const ContourNode& node) const {
  Cx g = node.log_derivative;
  for (const FoundZero& z : *found_)
    g -= double(z.multiplicity) / (node.w - z.w);
  return g;
}
double ZeroFinder::DeflatedLogAbs(const ContourNode& node) const {
  double value = node.log_value.real();
  for (const FoundZero& z : *found_) {
    value -= z.multiplicity * std::log(std::abs(node.w - z.w));
  }
  return value;
}

bool ZeroFinder::TraceRoot(const Rectangle& region, Box* root) {
  Rectangle r = region;
  for (int attempt = 0;; ++attempt) {
    int failed = -1;
    const WindingStatus status =
        internal::TraceRectangle(&tracer_, r, &root->edges, &failed);
    if (status == WindingStatus::kOk) break;
    if (status != WindingStatus::kZeroNearContour ||
        attempt >= options_.max_edge_shifts) {
      notes_ << "region boundary: " << ToString(status) << ": "
             << tracer_.message() << "\n";
      return false;
    }
    // Move the edge outward so that zeros on the requested boundary count
    const double shift = ShiftFraction(4 * attempt + failed);
    const double width = r.re_max - r.re_min, height = r.im_max - r.im_min;
    // (inward instead when outward would cross options_.edge_limits).
    const Rectangle& limit = options_.edge_limits;
    auto move = [](double* edge, double step, double bound, bool lower) {
      const double out = *edge + (lower ? -step : step);
      *edge = (lower ? out >= bound : out <= bound)
                  ? out
                  : *edge + (lower ? step : -step);
    };
    if (failed == 0) move(&r.im_min, shift * height, limit.im_min, true);
    if (failed == 1) move(&r.re_max, shift * width, limit.re_max, false);
    if (failed == 2) move(&r.im_max, shift * height, limit.im_max, false);
    if (failed == 3) move(&r.re_min, shift * width, limit.re_min, true);
  }
  double raw = 0.0;
  const double tolerance = options_.winding.integer_tolerance;
  if (internal::WindingNumber(root->edges, tolerance, &root->count, &raw) !=
          WindingStatus::kOk ||
      root->count < 0) {
    notes_ << "region winding " << raw
           << " is not a non-negative integer: D is not analytic inside\n";
    return false;
  }
  root->r = r;
  return true;
}

bool ZeroFinder::Split(const Box& box, Box* low, Box* high) {
  const double width = box.r.re_max - box.r.re_min;
  const double height = box.r.im_max - box.r.im_min;
  const bool vertical = width > 1.5 * height   ? true
                        : height > 1.5 * width ? false
                                               : box.depth % 2 == 0;
  const double nominal =
      0.5 + (box.depth % 2 == 0 ? kSplitOffset : -kSplitOffset);
  WindingStatus status = WindingStatus::kOk;
  std::string message;
  for (int attempt = 0; attempt <= options_.max_edge_shifts; ++attempt) {
    // Retries move the cut by 1-10 % (growing, alternating sides).
    const double shift =
        attempt == 0 ? 0.0 : ShiftFraction(1000003ull * box.depth + attempt);
    const double fraction = std::clamp(
        nominal + (attempt % 2 == 1 ? 1 : -1) * shift * (1 + attempt / 2),
        0.2,
        0.8);
    low->r = high->r = box.r;
    if (vertical) {
      low->r.re_max = high->r.re_min =
          box.r.re_min + fraction * (box.r.re_max - box.r.re_min);
    } else {
      low->r.im_max = high->r.im_min =
          box.r.im_min + fraction * (box.r.im_max - box.r.im_min);
    }
    status = internal::SplitRectangle(&tracer_,
                                      box.r,
                                      box.edges,
                                      vertical,
                                      vertical ? low->r.re_max : low->r.im_max,
                                      &low->edges,
                                      &high->edges);
    if (status == WindingStatus::kZeroNearContour) {
      message = tracer_.message();
      continue;
    }
    // A jump is final: D is not analytic in this box, and a cut that
    // avoids the discontinuity would only hide it.
    if (status != WindingStatus::kOk) {
      message = tracer_.message();
      break;
    }
    double raw_low = 0.0, raw_high = 0.0;
    const double tolerance = options_.winding.integer_tolerance;
    if (internal::WindingNumber(low->edges, tolerance, &low->count, &raw_low) !=
            WindingStatus::kOk ||
        internal::WindingNumber(
            high->edges, tolerance, &high->count, &raw_high) !=
            WindingStatus::kOk ||
        low->count < 0 || high->count < 0 ||
        low->count + high->count != box.count) {
      notes_ << "children of a box with " << box.count << " zeros wind "
             << raw_low << " and " << raw_high << ": D is not analytic\n";
      return false;
    }
    low->depth = high->depth = box.depth + 1;
    return true;
  }
  notes_ << "cut of box [" << box.r.re_min << ", " << box.r.re_max << "] x ["
         << box.r.im_min << ", " << box.r.im_max << "]: " << ToString(status)
         << ": " << message << "\n";
  return false;
}

// s_p, p <= p_max, in box units; `refine`: to options_.moment_tolerance.
bool ZeroFinder::Moments(const Box& box,
                         int p_max,
                         bool refine,
                         std::vector<Cx>* s) {
  return internal::RectangleMoments(
             &tracer_,
             box.r,
             box.edges,
             refine ? options_.moment_tolerance : kInfinity,
             p_max,
             s) == WindingStatus::kOk;
}

bool ZeroFinder::Accept(const std::vector<Cx>& s) const {
  int total = 0;
  for (const FoundZero& z : *found_) total += z.multiplicity;
  if (total != box_->count) return false;
  // The zeros must also reproduce the moments (p <= 2N for a small box):
  // this rejects a Newton run that stalled away from a zero, a wrong
  // multiplicity, and most boxes whose interior is not analytic.
  const Cx centre = Centre(box_->r);
  const double scale = HalfSize(box_->r);
  for (size_t p = 1; p < s.size(); ++p) {
    Cx sum = 0.0;
    for (const FoundZero& z : *found_) {
      sum += double(z.multiplicity) *
             std::pow((z.w - centre) / scale, static_cast<int>(p));
    }
    if (std::abs(sum - s[p]) > options_.moment_check_tolerance * total) {
      return false;
    }
  }
  return true;
}

int ZeroFinder::Multiplicity(Cx z, double error) {
  const double base = std::max(std::abs(z), HalfSize(box_->r));
  for (const double factor : kCircleRadii) {
    const double radius = factor * base;
    if (radius < 8.0 * error) continue;
    std::array<Cx, kCirclePoints> terms;
    Cx sum = 0.0;
    bool evaluated = true;
    for (int k = 0; k < kCirclePoints && evaluated; ++k) {
      const Cx offset = std::polar(radius, kTwoPi * (k + 0.25) / kCirclePoints);
      ContourNode node;
      evaluated = tracer_.Evaluate(z + offset, &node) == WindingStatus::kOk;
      terms[k] = Deflated(node) * offset;
      sum += terms[k];
    }
    if (!evaluated) {
      if (!Budget()) return -1;
      continue;
    }
    const long m = std::lround(sum.real() / kCirclePoints);
    bool consistent = m >= 0;
    for (const Cx& t : terms) {
      consistent = consistent && std::abs(t - double(m)) < kCircleConsistency;
    }
    if (consistent) return static_cast<int>(m);
  }
  return -1;
}

// `error` is Newton's last correction, an upper bound for |w - zero|.
bool ZeroFinder::Finish(Cx w, double error, FoundZero* zero) {
  ContourNode node;
  const WindingStatus status = tracer_.Evaluate(w, &node);
  const bool exact = status == WindingStatus::kZeroNearContour;
  if (status != WindingStatus::kOk && !exact) return false;
  const int m = Multiplicity(w, error);
  if (m <= 0) return false;  // unknown, or a zero found before
  zero->w = w;
  zero->multiplicity = m;
  zero->newton_step = exact ? 0.0 : m / std::abs(node.log_derivative);
  zero->log_abs_value = node.log_value.real();
  zero->box = box_->r;
  zero->cluster = false;
  return true;
}

// Newton w <- w - m / (D'/D) on D with the found zeros divided out,
// restricted to the box, backtracking until |D| decreases. Simple Newton
// converging linearly with ratio (k - 1) / k reveals a k-fold zero and
// switches to the k-fold step once.
bool ZeroFinder::Newton(Cx start,
                        int multiplicity,
                        int max_multiplicity,
                        FoundZero* zero) {
  const Rectangle& box = box_->r;
  Cx w = Clamp(box, start);
  ContourNode node;
  WindingStatus status = tracer_.Evaluate(w, &node);
  if (status == WindingStatus::kZeroNearContour) return Finish(w, 0.0, zero);
  if (status != WindingStatus::kOk) return false;
  double log_abs = DeflatedLogAbs(node);
  int m = std::min(multiplicity, max_multiplicity);
  bool may_accelerate = m == 1;
  int strikes = 0, probes = 0, linear = 0;
  Cx previous = 0.0;
  for (int iteration = 0; iteration < options_.max_newton_iterations;
       ++iteration) {
    const Cx g = Deflated(node);
    if (!std::isfinite(std::abs(g)) || g == 0.0) return false;
    const Cx step = -double(m) / g;
    const double scale = std::max(std::abs(w), 1e-3 * HalfSize(box));
    if (std::abs(step) <= options_.newton_tolerance * scale) {
      return Finish(
          Contains(box, w + step) ? w + step : w, std::abs(step), zero);
    }
    // Backtracking line search along the Newton direction, which for an
    // analytic D always decreases |D| except at the rounding floor or next
    // to a saddle (D' ~ 0).
    const bool may_be_floor =
        m == 1 && iteration > 0 && std::abs(step) <= kStagnation * scale;
    bool moved = false;
    Cx trial = step;
    for (int halving = 0;
         halving <= (may_be_floor ? kFloorHalvings : kMaxHalvings) && !moved;
         ++halving, trial *= 0.5) {
      if (!Contains(box, w + trial)) continue;
      ContourNode candidate;
      status = tracer_.Evaluate(w + trial, &candidate);
      if (status == WindingStatus::kZeroNearContour) {
        return Finish(w + trial, 0.0, zero);
      }
      if (status != WindingStatus::kOk) return false;
      const double candidate_log_abs = DeflatedLogAbs(candidate);
      if (candidate_log_abs < log_abs) {
        w += trial;
        node = candidate;
        log_abs = candidate_log_abs;
        moved = true;
      }
    }
    if (!moved && may_be_floor) {
      // |D| has no local minimum but at zeros: unless a probe finds a
      // lower point, zeros are within ~|step| (the rounding floor).
      ContourNode lowest;
      const int found = probes++ < kMaxProbes
                            ? Probe(w, std::abs(step), log_abs, &lowest)
                            : 0;
      if (found < 0) return found == -2 ? Finish(lowest.w, 0.0, zero) : false;
      if (found == 0) return Finish(w, std::abs(step), zero);
      w = lowest.w;
      node = lowest;
      log_abs = DeflatedLogAbs(lowest);
      moved = true;
    }
    if (!moved) {
      if (++strikes >= kMaxStrikes) return false;
      m = 1;  // a wrong multiplicity guess is the usual cause
      may_accelerate = false;
      continue;
    }
    if (may_accelerate && previous != 0.0) {
      const Cx ratio = step / previous;
      const bool linear_rate = ratio.real() > 0.4 && ratio.real() < 0.95;
      const int k =
          linear_rate
              ? static_cast<int>(std::lround(1.0 / (1.0 - ratio.real())))
              : 0;
      const bool match = k >= 2 && k <= max_multiplicity &&
                         std::abs(ratio - (k - 1.0) / k) < 0.02;
      linear = match ? linear + 1 : 0;
      if (linear >= 2) {
        m = k;
        may_accelerate = false;
      }
    }
    previous = step;
  }
  return false;
}

// Looks for a point below log_abs on circles of radius, radius / 8, ...
// around w, down to the rounding scale (a saddle between clustered zeros is
// a minimum at the larger radii). Returns 1 with the lowest point, 0 if
// there is none (a zero within ~radius), -1 on a failed evaluation, -2 if a
// probe hit D = 0 exactly (then at `lowest`).
int ZeroFinder::Probe(Cx w,
                      double radius,
                      double log_abs,
                      ContourNode* lowest) {
  const double floor =
      std::max(1e-6 * radius, 1e-14 * std::max(std::abs(w), HalfSize(box_->r)));
  double lowest_log_abs = log_abs;
  for (double r = radius; r > floor && lowest_log_abs >= log_abs; r /= 8.0) {
    for (int k = 0; k < kCirclePoints; ++k) {
      const Cx probe = w + std::polar(r, kTwoPi * (k + 0.5) / kCirclePoints);
      if (!Contains(box_->r, probe)) continue;
      ContourNode candidate;
      const WindingStatus status = tracer_.Evaluate(probe, &candidate);
      if (status == WindingStatus::kZeroNearContour) {
        *lowest = candidate;
        return -2;
      }
      if (status != WindingStatus::kOk) return -1;
      if (DeflatedLogAbs(candidate) < lowest_log_abs) {
        *lowest = candidate;
        lowest_log_abs = DeflatedLogAbs(candidate);
      }
    }
  }
  return lowest_log_abs < log_abs ? 1 : 0;
}

// Variance of the zeros (box units) from s_0, s_1, s_2.
double Spread(const std::vector<Cx>& s) {
  const Cx mean = s[1] / s[0];
  return std::abs(s[2] / s[0] - mean * mean);
}

// The zeros of a box: moment approximations (for more than
// max_zeros_per_box zeros only their mean, and only if they form one tight
// cluster) refined by deflated Newton, each with its local multiplicity.
bool ZeroFinder::Locate(const Box& box, std::vector<FoundZero>* zeros) {
  box_ = &box;
  found_ = zeros;
  const int n = box.count;
  const bool small = n <= options_.max_zeros_per_box;
  std::vector<Cx> s;
  // For a large count, a free test on the unrefined moments first.
  if (!small && (!Moments(box, 2, false, &s) || Spread(s) > kClusterSpread)) {
    return false;
  }
  if (!Moments(box, small ? 2 * n : 2, true, &s) ||
      std::abs(s[0] - double(n)) > kMomentSanity ||
      (!small && Spread(s) > kClusterSpread)) {
    return false;
  }
  const Cx centre = Centre(box.r);
  const double scale = HalfSize(box.r);
  const std::vector<Cx> zeta =
      small ? ZerosFromMoments(s, n) : std::vector<Cx>(n, s[1] / s[0]);
  // Starting points: the parent's zeros (usually right already), then
  // clusters of moment approximations as one multiple zero, then each
  // approximation alone (deflation steers repeated starts to new zeros),
  // then the centre.
  std::vector<std::pair<Cx, int>> starts;
  for (const FoundZero& seed : box.seeds) {
    starts.emplace_back(seed.w, seed.multiplicity);
  }
  std::vector<bool> used(n, false);
  for (int i = 0; i < n; ++i) {
    if (used[i]) continue;
    std::vector<int> group;
    for (int j = i; j < n; ++j) {
      if (!used[j] && std::abs(zeta[j] - zeta[i]) < options_.cluster_radius) {
        group.push_back(j);
        used[j] = true;
      }
    }
    Cx mean = 0.0;
    for (const int j : group) mean += zeta[j];
    mean /= double(group.size());
    starts.emplace_back(centre + scale * mean, static_cast<int>(group.size()));
    if (group.size() > 1) {
      for (const int j : group) {
        starts.emplace_back(centre + scale * zeta[j], 1);
      }
    }
  }
  starts.emplace_back(centre, 1);
  int total = 0;
  std::vector<std::pair<Cx, int>> failed;  // with the current deflation
  for (const auto& start : starts) {
    if (total >= n || !Budget()) break;
    if (std::find(failed.begin(), failed.end(), start) != failed.end()) {
      continue;
    }
    FoundZero zero;
    if (Newton(start.first, start.second, n - total, &zero)) {
      total += zero.multiplicity;
      zeros->push_back(zero);
      failed.clear();
    } else {
      failed.push_back(start);
    }
  }
  return Accept(s);
}

ZeroFinderResult ZeroFinder::Run(const Rectangle& region) {
  ZeroFinderResult result;
  result.region = region;
  std::vector<Box> stack(1);
  if (!TraceRoot(region, &stack[0])) {
    result.evaluations = tracer_.evaluations();
    result.message = notes_.str();
    return result;
  }
  result.region = stack[0].r;
  result.certified_count = stack[0].count;
  region_scale_ = 2.0 * HalfSize(result.region);
  bool all_accepted = true;
  int unlocated = 0;
  while (!stack.empty()) {
    if (result.boxes >= options_.max_boxes || !Budget()) {
      notes_ << (Budget() ? "box" : "evaluation") << " budget exhausted\n";
      break;
    }
    Box box = std::move(stack.back());
    stack.pop_back();
    ++result.boxes;
    if (box.count == 0) continue;
    std::vector<FoundZero> local;
    if (Locate(box, &local)) {
      result.zeros.insert(result.zeros.end(), local.begin(), local.end());
      continue;
    }
    const Cx centre = Centre(box.r);
    const double floor = options_.min_box_relative *
                         std::max(std::abs(centre), 1e-3 * region_scale_);
    if (2.0 * HalfSize(box.r) <= floor) {
      // Unresolvable at double precision: report the cluster as a whole.
      ContourNode node;
      tracer_.Evaluate(centre, &node);
      result.zeros.push_back({centre,
                              box.count,
                              2.0 * HalfSize(box.r),
                              node.log_value.real(),
                              box.r,
                              true});
      continue;
    }
    Box low, high;
    if (!Split(box, &low, &high)) {
      all_accepted = false;
      unlocated += box.count;
      continue;
    }
    for (const FoundZero& z : local) {
      (Contains(low.r, z.w) ? low : high).seeds.push_back(z);
    }
    stack.push_back(std::move(high));
    stack.push_back(std::move(low));
  }
  for (const Box& box : stack) {
    all_accepted = false;
    unlocated += box.count;
  }
  std::sort(result.zeros.begin(),
            result.zeros.end(),
            [](const FoundZero& a, const FoundZero& b) {
              return a.w.real() != b.w.real() ? a.w.real() < b.w.real()
                                              : a.w.imag() < b.w.imag();
            });
  for (const FoundZero& z : result.zeros) result.found_count += z.multiplicity;
  result.certified =
      all_accepted && result.found_count == result.certified_count;
  if (unlocated > 0) notes_ << unlocated << " zeros not located\n";
  result.evaluations = tracer_.evaluations();
  result.message = notes_.str();
  return result;
}

}  // namespace

ZeroFinderResult FindZeros(const AnalyticFunction& f,
                           const Rectangle& region,
                           const ZeroFinderOptions& options) {
  return ZeroFinder(f, options).Run(region);
}

}  // namespace railid
