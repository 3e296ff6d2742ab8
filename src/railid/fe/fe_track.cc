// SPDX-License-Identifier: MIT
// Hermite beam elements, mesh rules and the moving track window
// (fe_track.h, docs/fe-engine.md).
#include "railid/fe/fe_track.h"

#include <algorithm>
#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/track/green_function.h"

namespace railid {
namespace {

// The mesh rule needs roots off Re lambda = 0: an undamped foundation is
// given this fraction of critical damping for it (roots move continuously).
constexpr double kRuleMinimumDampingRatio = 1e-3;

// Frequencies at which the mesh rule looks for the shortest length scale,
// as fractions of f_max (|lambda| grows with frequency, but not strictly
// monotonically on the branch of the evanescent roots).
constexpr double kRuleFractions[] = {0.0, 0.25, 0.5, 0.75, 1.0};

double Abs(const Complex<double>& z) { return std::hypot(z.re, z.im); }

}  // namespace

Eigen::Vector4d HermiteShape(double xi, double h) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return {1.0 - 3.0 * x2 + 2.0 * x3,
          h * (xi - 2.0 * x2 + x3),
          3.0 * x2 - 2.0 * x3,
          h * (x3 - x2)};
}

Eigen::Vector4d HermiteSlope(double xi, double h) {
  const double x2 = xi * xi;
  return {(-6.0 * xi + 6.0 * x2) / h,
          1.0 - 4.0 * xi + 3.0 * x2,
          (6.0 * xi - 6.0 * x2) / h,
          3.0 * x2 - 2.0 * xi};
}

Eigen::Matrix4d HermiteStiffness(double EI, double h) {
  Eigen::Matrix4d k;
  k << 12.0, 6.0 * h, -12.0, 6.0 * h,               //
      6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h,  //
      -12.0, -6.0 * h, 12.0, -6.0 * h,              //
      6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h;
  return EI / (h * h * h) * k;
}

Eigen::Matrix4d HermiteMass(double mu, double h) {
  Eigen::Matrix4d m;
  m << 156.0, 22.0 * h, 54.0, -13.0 * h,              //
      22.0 * h, 4.0 * h * h, 13.0 * h, -3.0 * h * h,  //
      54.0, 13.0 * h, 156.0, -22.0 * h,               //
      -13.0 * h, -3.0 * h * h, -22.0 * h, 4.0 * h * h;
  return mu * h / 420.0 * m;
}

double ShortestBendingWavelength(const TrackParameters<double>& track,
                                 double s,
                                 double v,
                                 double f_max_hz) {
  TrackParameters<double> t = track;
  t.s = s;
  const double rhoA = t.rho * t.A;
  t.k = std::max(t.k, kRuleMinimumDampingRatio * 2.0 * std::sqrt(s * rhoA));
  double largest = 0.0;
  for (double fraction : kRuleFractions) {
    const double omega = 2.0 * kPi * f_max_hz * fraction;
    const TrackRoots<double> roots =
        SolveTrackRoots(t, v, Complex<double>(0.0, omega));
    RAILID_CHECK(roots.valid, "track roots at w = i " << omega);
    for (const auto& set : {roots.ahead, roots.behind}) {
      for (const Complex<double>& lambda : set)
        largest = std::max(largest, Abs(lambda));
    }
  }
  return 2.0 * kPi / largest;
}

double MaxGroupVelocity(const TrackParameters<double>& track,
                        double s,
                        double f_max_hz) {
  const double EI = track.E * track.I, rhoA = track.rho * track.A;
  const double omega = 2.0 * kPi * f_max_hz;
  // Free waves: rhoA omega^2 = EI kappa^4 + s, c_g = 2 EI kappa^3 / (rhoA w);
  // c_g grows with omega, so its largest value is at f_max (0 below cut-on).
  const double kappa4 = std::max(rhoA * omega * omega - s, 0.0) / EI;
  if (kappa4 <= 0.0) return 0.0;
  return 2.0 * EI * std::pow(kappa4, 0.75) / (rhoA * omega);
}

FeTrackWindow::FeTrackWindow(const Parameters<double>& p,
                             const FeSupport& support,
                             const FeWindowLayout& layout)
    : layout_(layout), support_(support) {
  RAILID_CHECK(layout.element_size > 0.0 && layout.nodes_per_cell >= 1 &&
                   layout.cells >= 2,
               "bad window layout");
  EI_ = p.track.E * p.track.I;
  rhoA_ = p.track.rho * p.track.A;
  const bool is_discrete = support.type == FeSupportType::kDiscrete;
  origin_ = is_discrete ? support.offset : 0.0;
  support_dofs_ = is_discrete ? 2 : 0;
  if (is_discrete) {
    RAILID_CHECK(std::abs(layout.nodes_per_cell * layout.element_size -
                          support.spacing) <= 1e-9 * support.spacing,
                 "elements must divide the sleeper spacing");
  } else {
    RAILID_CHECK(layout.nodes_per_cell == 1, "continuous: one node per cell");
  }
  dofs_per_cell_ = 2 * layout.nodes_per_cell + support_dofs_;
  nodes_ = layout.cells * layout.nodes_per_cell;
  dofs_ = layout.cells * dofs_per_cell_;
}

long FeTrackWindow::FirstNodeFor(double x, double local_x) const {
  const double cell = layout_.nodes_per_cell * layout_.element_size;
  const long c = static_cast<long>(std::floor((x - local_x - origin_) / cell));
  return c * layout_.nodes_per_cell;
}

int FeTrackWindow::RailDof(int node) const {
  const int m = layout_.nodes_per_cell;
  const int c = node / m, j = node % m;
  return c * dofs_per_cell_ + 2 * j + (j > 0 ? support_dofs_ : 0);
}

std::array<int, 4> FeTrackWindow::ClampedDofs() const {
  const int first = RailDof(0), last = RailDof(nodes_ - 1);
  return {first, first + 1, last, last + 1};
}

double FeTrackWindow::AbsorberDamping(double local_x) const {
  const double a = layout_.absorber_length;
  if (!(a > 0.0) || layout_.absorber_damping == 0.0) return 0.0;
  double depth = 0.0;
  if (local_x < a) depth = (a - local_x) / a;
  if (local_x > length() - a) depth = (local_x - (length() - a)) / a;
  depth = std::clamp(depth, 0.0, 1.0);
  return layout_.absorber_damping * depth * depth;
}

std::vector<int> FeTrackWindow::Signature(long first_node) const {
  const double h = layout_.element_size;
  std::vector<int> out(layout_.cells, -1);
  for (int c = 0; c < layout_.cells; ++c) {
    const long node =
        first_node + static_cast<long>(c) * layout_.nodes_per_cell;
    // Discrete: the sleeper at the cell's first node; continuous: the
    // element starting there (the last cell has none).
    if (discrete()) {
      out[c] = support_.SegmentAt(NodeX(node));
    } else if (c + 1 < layout_.cells) {
      out[c] = support_.SegmentAt(NodeX(node) + 0.5 * h);
    }
  }
  return out;
}

void FeTrackWindow::Assemble(long first_node,
                             Eigen::SparseMatrix<double>* M,
                             Eigen::SparseMatrix<double>* C,
                             Eigen::SparseMatrix<double>* K) const {
  const double h = layout_.element_size;
  std::vector<Eigen::Triplet<double>> tm, tc, tk;
  const std::size_t estimate = static_cast<std::size_t>(nodes_) * 16 + 64;
  tm.reserve(estimate);
  tc.reserve(estimate);
  tk.reserve(estimate);
  const Eigen::Matrix4d mass = HermiteMass(rhoA_, h);
  const Eigen::Matrix4d bending = HermiteStiffness(EI_, h);
  const Eigen::Matrix4d unit = HermiteMass(1.0, h);
  for (int e = 0; e + 1 < nodes_; ++e) {
    const int d[4] = {
        RailDof(e), RailDof(e) + 1, RailDof(e + 1), RailDof(e + 1) + 1};
    const double local_mid = (e + 0.5) * h;
    const double x_mid = NodeX(first_node + e) + 0.5 * h;
    double s = 0.0, k = AbsorberDamping(local_mid);
    if (!discrete()) {
      const WinklerValues& w = support_.WinklerAt(x_mid);
      s = w.s;
      k += w.k;
    }
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        tm.emplace_back(d[a], d[b], mass(a, b));
        tk.emplace_back(d[a], d[b], bending(a, b) + s * unit(a, b));
        tc.emplace_back(d[a], d[b], k * unit(a, b));
      }
    }
  }
  if (discrete()) {
    const auto pair =
        [](std::vector<Eigen::Triplet<double>>* t, int i, int j, double value) {
          t->emplace_back(i, i, value);
          t->emplace_back(j, j, value);
          t->emplace_back(i, j, -value);
          t->emplace_back(j, i, -value);
        };
    for (int c = 0; c < layout_.cells; ++c) {
      const int node = c * layout_.nodes_per_cell;
      const RailSeatValues& v = support_.SeatAt(NodeX(first_node + node));
      const int r = RailDof(node), sl = SleeperDof(c), b = BallastDof(c);
      pair(&tk, r, sl, v.pad_stiffness);
      pair(&tc, r, sl, v.pad_damping);
      pair(&tk, sl, b, v.ballast_stiffness);
      pair(&tc, sl, b, v.ballast_damping);
      tk.emplace_back(b, b, v.subgrade_stiffness);
      tc.emplace_back(b, b, v.subgrade_damping);
      tm.emplace_back(sl, sl, v.sleeper_mass);
      tm.emplace_back(b, b, v.ballast_mass);
      // Keep the three patterns equal (the ballast-sleeper coupling).
      tm.emplace_back(sl, b, 0.0);
      tm.emplace_back(b, sl, 0.0);
      tm.emplace_back(r, sl, 0.0);
      tm.emplace_back(sl, r, 0.0);
    }
  }
  // Clamped ends: the end nodes' rows and columns are decoupled and their
  // state stays zero (a diagonal entry keeps M and K invertible).
  const std::array<int, 4> ends = ClampedDofs();
  const auto clamped = [&ends](int d) {
    return std::find(ends.begin(), ends.end(), d) != ends.end();
  };
  for (auto* t : {&tm, &tc, &tk}) {
    t->erase(std::remove_if(t->begin(),
                            t->end(),
                            [&](const Eigen::Triplet<double>& e) {
                              return clamped(e.row()) || clamped(e.col());
                            }),
             t->end());
  }
  for (int d : ends) {
    tm.emplace_back(d, d, rhoA_ * h);
    tc.emplace_back(d, d, 0.0);
    tk.emplace_back(d, d, EI_ / (h * h * h));
  }
  M->resize(dofs_, dofs_);
  M->setFromTriplets(tm.begin(), tm.end());
  C->resize(dofs_, dofs_);
  C->setFromTriplets(tc.begin(), tc.end());
  K->resize(dofs_, dofs_);
  K->setFromTriplets(tk.begin(), tk.end());
}

FePoint FeTrackWindow::Locate(long first_node, double x) const {
  const double h = layout_.element_size;
  const double local = x - NodeX(first_node);
  int e = static_cast<int>(std::floor(local / h));
  if (e == nodes_ - 1 && local <= length() * (1.0 + 1e-12)) e = nodes_ - 2;
  RAILID_CHECK(e >= 0 && e + 1 < nodes_,
               "point x = " << x << " m outside the track window");
  const double xi = std::clamp(local / h - e, 0.0, 1.0);
  FePoint p;
  p.dofs = {RailDof(e), RailDof(e) + 1, RailDof(e + 1), RailDof(e + 1) + 1};
  p.shape = HermiteShape(xi, h);
  p.slope = HermiteSlope(xi, h);
  const double a = xi * h, b = h - a;
  p.flexibility = a * a * a * b * b * b / (3.0 * EI_ * h * h * h);
  return p;
}

}  // namespace railid
