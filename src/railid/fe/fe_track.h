// SPDX-License-Identifier: MIT
// The finite-element track of the time-domain engine (docs/fe-engine.md):
// Euler-Bernoulli beam (both rails, EI = E I and rhoA of the parameters) of
// Hermite cubic elements with consistent mass (Przemieniecki, Theory of
// Matrix Structural Analysis, 1968, ch. 5 and 11), on a continuous damped
// Winkler foundation (consistent foundation stiffness and damping matrices)
// or on discrete rail seats (pad - sleeper - ballast - subgrade) at nodes.
//
// The beam is a window of the infinite track's global mesh (node n at
// x = origin + n h) that moves with the vehicle in whole cells (one element,
// or one sleeper bay of m elements), with absorbing end zones of quadratically
// rising viscous damping. DOFs are ordered cell by cell,
//   [w_0, theta_0, (sleeper, ballast), w_1, theta_1, ..., w_{m-1}, theta_{m-1}]
// (theta = dw/dx; the support DOFs only for discrete supports), so the
// matrices are banded and their LDL^T needs no reordering. The two end
// nodes are clamped (ClampedDofs).
#ifndef RAILID_FE_FE_TRACK_H_
#define RAILID_FE_FE_TRACK_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "railid/fe/fe_support.h"
#include "railid/params/parameters.h"

namespace railid {

/// Hermite cubic shape functions of an element of length h at xi in [0, 1]
/// (DOFs w1, theta1, w2, theta2).
Eigen::Vector4d HermiteShape(double xi, double h);

/// Their slopes dN/dx [1/m].
Eigen::Vector4d HermiteSlope(double xi, double h);

/// Bending stiffness matrix EI/h^3 [[12, 6h, -12, 6h], ...].
Eigen::Matrix4d HermiteStiffness(double EI, double h);

/// Consistent matrix of a load per metre mu: integral of mu N N^T,
/// mu h/420 [[156, 22h, 54, -13h], ...] (mass for mu = rhoA, foundation
/// stiffness for mu = s, damping for mu = k).
Eigen::Matrix4d HermiteMass(double mu, double h);

/// Shortest length scale 2 pi / max |lambda_j| of the moving-load field up to
/// f_max [Hz] (lambda_j the roots of the paper's P(lambda) at w = i 2 pi f_max
/// with foundation stiffness s and damping k per metre, speed v) [m]:
/// waves ahead of and behind the moving contact points, Doppler-shifted.
double ShortestBendingWavelength(const TrackParameters<double>& track,
                                 double s,
                                 double v,
                                 double f_max_hz);

/// Largest group velocity d omega / d kappa of free bending waves up to
/// f_max on a foundation of stiffness s per metre [m/s].
double MaxGroupVelocity(const TrackParameters<double>& track,
                        double s,
                        double f_max_hz);

/// Geometry of the moving window.
struct FeWindowLayout {
  double element_size = 0.1;    ///< h [m]
  int nodes_per_cell = 1;       ///< m (discrete: elements per sleeper bay)
  int cells = 100;              ///< B; the window has B m nodes
  double absorber_length = 30;  ///< length of each absorbing zone [m]
  double absorber_damping = 0;  ///< peak added damping [N s/m^2]
};

/// A moving contact point: the element's four DOFs and the shape functions.
struct FePoint {
  std::array<int, 4> dofs;  ///< window DOF indices (w1, theta1, w2, theta2)
  Eigen::Vector4d shape;    ///< N at the point
  Eigen::Vector4d slope;    ///< dN/dx at the point [1/m]
  /// Deflection under a unit load at the point beyond the Hermite
  /// interpolant of the nodal values: the clamped-clamped element's own
  /// static deflection a^3 b^3 / (3 EI h^3), a = xi h, b = h - a [m/N].
  /// Without it the rail top under a wheel would carry a spurious bump of
  /// up to F h^3 / (192 EI) in every element (1e-7 m for 0.14 m elements),
  /// passed at v / h.
  double flexibility = 0.0;
};

class FeTrackWindow {
 public:
  FeTrackWindow(const Parameters<double>& p,
                const FeSupport& support,
                const FeWindowLayout& layout);

  const FeWindowLayout& layout() const { return layout_; }
  bool discrete() const { return support_dofs_ > 0; }
  int nodes() const { return nodes_; }
  int dofs() const { return dofs_; }
  int dofs_per_cell() const { return dofs_per_cell_; }
  /// Distance between the first and last node [m].
  double length() const { return (nodes_ - 1) * layout_.element_size; }
  /// Position of global node n [m].
  double NodeX(long n) const { return origin_ + n * layout_.element_size; }
  /// The first node (a multiple of nodes_per_cell) of the window whose
  /// local coordinate of x lies in [local_x, local_x + cell length).
  long FirstNodeFor(double x, double local_x) const;

  /// DOF of w at local node j (theta is the next one).
  int RailDof(int node) const;
  /// Sleeper and ballast DOFs of cell c (discrete supports only).
  int SleeperDof(int cell) const { return cell * dofs_per_cell_ + 2; }
  int BallastDof(int cell) const { return cell * dofs_per_cell_ + 3; }

  /// DOFs of the clamped end nodes (w, theta of the first and last node):
  /// decoupled, their state is kept at zero. With clamped ends a shift of
  /// the window never adds energy (the node that joins at the front is at
  /// rest, the one that becomes the rear end is stopped); free ends would
  /// inject the end node's energy at every shift and go unstable at speed.
  std::array<int, 4> ClampedDofs() const;

  /// Added damping of the absorbing zones at local coordinate x [N s/m^2].
  double AbsorberDamping(double local_x) const;

  /// Which support values each cell of the window at first_node uses (the
  /// segment index, -1 for the defaults): equal signatures, equal matrices.
  std::vector<int> Signature(long first_node) const;

  /// Mass, damping and stiffness of the window at first_node (full
  /// symmetric storage, the same sparsity pattern for every window).
  void Assemble(long first_node,
                Eigen::SparseMatrix<double>* M,
                Eigen::SparseMatrix<double>* C,
                Eigen::SparseMatrix<double>* K) const;

  /// The point at global position x of the window at first_node;
  /// RAILID_CHECKs that x is inside the window.
  FePoint Locate(long first_node, double x) const;

 private:
  FeWindowLayout layout_;
  FeSupport support_;
  double EI_;
  double rhoA_;
  double origin_;
  int support_dofs_;
  int dofs_per_cell_;
  int nodes_;
  int dofs_;
};

}  // namespace railid

#endif  // RAILID_FE_FE_TRACK_H_
