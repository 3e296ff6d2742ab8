// SPDX-License-Identifier: MIT
// Characteristic functions of the coupled vehicle-track system whose zeros
// are the complex eigenfrequencies w_k (paper sec. 4, eq. 20), two ways:
//
// * Coupled block system (independent formulation): unknowns q (10 vehicle
//   coordinates) and F (4 contact forces, compression positive),
//     [ M w^2 + C w + K        E^T           ] [q]   [0]
//     [ h(w) E           -(I + h(w) G(w))    ] [F] = [0],
//   h = sH + kH w, G_ij = B(L_i - L_j, w); D(w) = det of the scaled block.
// * The paper's 6x6 C(w) (eq. 20, with errata 4-7 of docs/paper-errata.md).
// Both have the same zeros (tests/coupled/characteristic_test.cc); the
// block determinant has no poles (only the track's pinch points), C(w) has
// poles at w = -s_i/k_i and -sH/kH. Method: docs/model.md, "Characteristic
// functions".
//
// Track roots are labelled on railid's proper sheet: by the sign of Re lambda
// right of SignSelectionAbscissa, by continuation along Im w = const left of
// it (track/root_continuation.h). Derivatives in w are exact: the track roots
// and B are evaluated with ceres::Jet<double, 1> whose lane is d/d(Re w),
// which for a holomorphic function is the complex derivative.
// All functions are pure (no mutable state), hence thread-safe.
#ifndef RAILID_COUPLED_CHARACTERISTIC_H_
#define RAILID_COUPLED_CHARACTERISTIC_H_

#include <Eigen/Core>
#include <array>
#include <complex>

#include "railid/params/parameters.h"
#include "railid/numerics/analytic_function.h"
#include "railid/vehicle/direct_vehicle.h"

namespace railid {

inline constexpr int kCoupledSize = kVehicleDofs + 4;
using CoupledMatrix =
    Eigen::Matrix<std::complex<double>, kCoupledSize, kCoupledSize>;
using PaperMatrix = Eigen::Matrix<std::complex<double>, 6, 6>;
using ReceptanceMatrix4 = Eigen::Matrix<std::complex<double>, 4, 4>;

/// Immutable data of the coupled system: parameters, vehicle matrices,
/// contact offsets and the constant row/column scaling of the block matrix.
struct CoupledModel {
  Parameters<double> params;
  DirectVehicle<double> vehicle;
  /// m_ij of the paper's reduced vehicle (sec. 2.3), for eq. (20) [kg].
  Eigen::Matrix<double, 6, 6> paper_mass;
  std::array<double, 4> L;  ///< contact offsets L_1..L_4 [m]
  double sign_abscissa;     ///< SignSelectionAbscissa(track) [1/s]
  /// Positive powers of two, w-independent: A = diag(row_scale) A_phys
  /// diag(column_scale) (rows and columns ordered q_0..q_9, F_1..F_4),
  /// equilibrated (Ruiz, max-norm) at w_ref = omega_ref e^{i pi/3} so that
  /// the entries are O(1) for typical |w|. A null vector x of A gives the
  /// mode [q; F] = diag(column_scale) x.
  Eigen::Matrix<double, kCoupledSize, 1> row_scale;
  Eigen::Matrix<double, kCoupledSize, 1> column_scale;
  /// Geometric mean of |lambda| over the 20 rigid-track eigenvalues [1/s].
  double omega_ref;
};

/// Assembles the model. RAILID_CHECKs s, EI, rhoA > 0, a nonsingular mass
/// matrix and L_1 >= L_2 >= L_3 >= L_4 (validated parameter files have
/// L_1 > L_2 > L_3 > L_4; coincident contacts serve symmetry tests).
CoupledModel BuildCoupledModel(const Parameters<double>& p);

/// G(w) = [B(L_i - L_j, w)] and G'(w) on the proper sheet [m/N, m s/N].
/// Returns false where the track roots are not valid (a pinch point on the
/// continuation path, a root on Re lambda = 0).
bool TrackReceptance(const CoupledModel& model,
                     std::complex<double> w,
                     ReceptanceMatrix4* G,
                     ReceptanceMatrix4* dG);

/// The scaled block matrix A(w) and its derivative A'(w) (roots labelled on
/// the proper sheet: sign labels right of the abscissa, continuation left).
/// Returns false where the track roots are not valid (pinch point).
bool CoupledBlockMatrix(const CoupledModel& model,
                        std::complex<double> w,
                        CoupledMatrix* A,
                        CoupledMatrix* dA);

/// log D(w) = log det A(w) (the scaled block; log|D| + i arg D, arg in
/// (-pi, pi]) from LU pivots, and D'/D = tr(A^-1 A') by forward-mode
/// differentiation of the LU. The first four pivots are the entries of E^T,
/// the rest a partially pivoted LU of the 10 x 10 Schur complement (exact;
/// equal to the LU of A, see the test CoupledSchurPathEqualsLuOfFullBlock).
/// At a zero to working precision an exactly zero pivot is replaced by
/// eps max|S| (|D| tiny, finite). ok = false where A is not defined.
AnalyticSample EvaluateCoupled(const CoupledModel& model,
                               std::complex<double> w);

/// The paper's C(w) of eq. (20), corrected (errata 4-7), and C'(w):
///   i = 1..4: c_ij = delta_ij - w^2 m_ij / (s_i + k_i w)
///       - w^2 sum_{l=1}^4 (delta_il / (sH + kH w) + B(L_i - L_l, w))
///             (m_lj - m_l delta_lj + w^2 m_l m_lj / (s_l + k_l w)),
///   i = 5, 6: c_ij = delta_ij - w^2 m_ij / (s_i + k_i w)
///       - (delta_{2i-9,j} + delta_{2i-8,j}) / 2,
/// acting on xi_1..xi_6 (body points; zeta_i eliminated, j = 1..6).
/// Returns false where the track roots are not valid.
bool PaperCharacteristicMatrix(const CoupledModel& model,
                               std::complex<double> w,
                               PaperMatrix* C,
                               PaperMatrix* dC);

/// log det C(w) (unscaled: C is dimensionless) and D'/D = tr(C^-1 C'), by
/// the same LU as EvaluateCoupled. Poles at w = -s_i/k_i and -sH/kH;
/// ok = false exactly there and where the roots are not valid.
AnalyticSample EvaluatePaper6x6(const CoupledModel& model,
                                std::complex<double> w);

/// A single mass M [kg] in permanent contact with the track at speed v
/// (root-finding notes sec. 6.3): D(w) = 1 + M w^2 B(0+, w), with
/// D'/D = (2 M w B + M w^2 B') / D. ok = false where the roots are not valid.
AnalyticSample EvaluateMovingMass(const TrackParameters<double>& track,
                                  double v,
                                  double M,
                                  std::complex<double> w);

}  // namespace railid

#endif  // RAILID_COUPLED_CHARACTERISTIC_H_
