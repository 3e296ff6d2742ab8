// SPDX-License-Identifier: MIT
// The contact-force matrix H_ij(f; theta) of response/frf.h for a scalar type
// T = double or ceres::Jet<double, N>, so that identification gets exact
// derivatives with respect to any of the 43 parameters. The 14 x 14 block
// system (docs/forced-response.md sec. 1) is assembled in T (vehicle,
// track roots and Green's function are templated) and solved with the LU
// of its value part; the derivative lanes follow exactly
//   A x = b  =>  x_m = A0^-1 (b_m - A_m x0)        (forward mode),
// so no std::complex<Jet> ever enters an Eigen solver.
#ifndef RAILID_IDENTIFICATION_MODEL_TRANSFER_H_
#define RAILID_IDENTIFICATION_MODEL_TRANSFER_H_

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <complex>

#include "ceres/jet.h"
#include "railid/core/complex.h"
#include "railid/core/constants.h"
#include "railid/coupled/characteristic.h"
#include "railid/track/green_function.h"
#include "railid/vehicle/direct_vehicle.h"

namespace railid {

template <typename T>
using Transfer4 = std::array<std::array<Complex<T>, 4>, 4>;

/// Value and derivative lanes of a scalar: double has none.
template <typename T>
struct ScalarLanes {
  static constexpr int kLanes = 0;
  static double Value(const T& x) { return x; }
  static double Lane(const T&, int) { return 0.0; }
  static void SetLane(T*, int, double) {}
  static T Make(double value) { return value; }
};

template <int N>
struct ScalarLanes<ceres::Jet<double, N>> {
  static constexpr int kLanes = N;
  static double Value(const ceres::Jet<double, N>& x) { return x.a; }
  static double Lane(const ceres::Jet<double, N>& x, int m) { return x.v[m]; }
  static void SetLane(ceres::Jet<double, N>* x, int m, double d) {
    x->v[m] = d;
  }
  static ceres::Jet<double, N> Make(double value) {
    return ceres::Jet<double, N>(value);
  }
};

/// The track receptance G_ij = B(L_i - L_j, w) and the contact h = sH + kH w
/// at w = i 2 pi f, in T; false where the track roots are not valid.
template <typename T>
bool TrackAndContact(const Parameters<T>& p,
                     const CoupledModel& reference,
                     double frequency_hz,
                     std::array<std::array<Complex<T>, 4>, 4>* G,
                     Complex<T>* h) {
  const Complex<T> w(T(0.0), T(kTwoPi * frequency_hz));
  const TrackRoots<T> roots = SolveTrackRoots<T>(p.track, p.v, w);
  if (!roots.valid) return false;
  std::array<T, 4> L;
  for (int i = 0; i < 4; ++i) L[i] = T(reference.L[i]);
  *G = ReceptanceMatrix<T>(roots, L);
  *h = ContactImpedance(p.contact, w);
  return true;
}

/// H_ij(f) [N/m] for the parameters p with the vehicle matrices `vehicle`
/// (AssembleDirectVehicle(p)), contact offsets and block scaling of
/// `reference` (BuildCoupledModel of any nearby parameter set: the scaling is
/// only for conditioning). Returns false where the track roots are not valid.
template <typename T>
bool ContactForceMatrixT(const Parameters<T>& p,
                         const DirectVehicle<T>& vehicle,
                         const CoupledModel& reference,
                         double frequency_hz,
                         Transfer4<T>* H) {
  using Lanes = ScalarLanes<T>;
  constexpr int kN = Lanes::kLanes;
  constexpr int n = kVehicleDofs;
  constexpr int size = kCoupledSize;
  const Complex<T> w(T(0.0), T(kTwoPi * frequency_hz));
  std::array<std::array<Complex<T>, 4>, 4> G;
  Complex<T> h;
  if (!TrackAndContact(p, reference, frequency_hz, &G, &h)) return false;
  const Complex<T> w2 = w * w;

  // Scaled block A = diag(R) A_phys diag(C), right-hand side diag(R) h [0; I],
  // value part and kN derivative lanes.
  using Cx = std::complex<double>;
  using Block = Eigen::Matrix<Cx, size, size>;
  using Rhs = Eigen::Matrix<Cx, size, 4>;
  Block A0;
  std::array<Block, (kN > 0 ? kN : 1)> Am;
  Rhs b0 = Rhs::Zero();
  std::array<Rhs, (kN > 0 ? kN : 1)> bm;
  for (auto& b : bm) b.setZero();
  const auto put = [&](int r, int c, const Complex<T>& z) {
    const double s = reference.row_scale(r) * reference.column_scale(c);
    A0(r, c) = Cx(Lanes::Value(z.re), Lanes::Value(z.im)) * s;
    for (int m = 0; m < kN; ++m)
      Am[m](r, c) = Cx(Lanes::Lane(z.re, m), Lanes::Lane(z.im, m)) * s;
  };
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r) {
      put(r,
          c,
          w2 * vehicle.M(r, c) + w * vehicle.C(r, c) +
              Complex<T>(vehicle.K(r, c)));
    }
  }
  for (int i = 0; i < 4; ++i) {
    for (int r = 0; r < n; ++r) {
      put(r, n + i, Complex<T>(vehicle.E(i, r)));
      put(n + i, r, h * vehicle.E(i, r));
    }
    for (int j = 0; j < 4; ++j) {
      Complex<T> entry = -(h * G[i][j]);
      if (i == j) entry -= Complex<T>(T(1.0));
      put(n + i, n + j, entry);
    }
    const double s = reference.row_scale(n + i);
    b0(n + i, i) = Cx(Lanes::Value(h.re), Lanes::Value(h.im)) * s;
    for (int m = 0; m < kN; ++m)
      bm[m](n + i, i) = Cx(Lanes::Lane(h.re, m), Lanes::Lane(h.im, m)) * s;
  }
  const Eigen::PartialPivLU<Block> lu(A0);
  const Rhs y0 = lu.solve(b0);
  std::array<Rhs, (kN > 0 ? kN : 1)> ym;
  for (int m = 0; m < kN; ++m) ym[m] = lu.solve(bm[m] - Am[m] * y0);
  for (int i = 0; i < 4; ++i) {
    const double c = reference.column_scale(n + i);
    for (int j = 0; j < 4; ++j) {
      Complex<T>& out = (*H)[i][j];
      out = Complex<T>(Lanes::Make(c * y0(n + i, j).real()),
                       Lanes::Make(c * y0(n + i, j).imag()));
      for (int m = 0; m < kN; ++m) {
        Lanes::SetLane(&out.re, m, c * ym[m](n + i, j).real());
        Lanes::SetLane(&out.im, m, c * ym[m](n + i, j).imag());
      }
    }
  }
  return true;
}

/// H_ij(f) [N/m] as ContactForceMatrixT when only track and contact
/// parameters carry derivative lanes: the vehicle enters through its
/// wheelset dynamic stiffness S(w) [N/m] at w = i 2 pi f
/// (ContactForceEvaluator::WheelsetDynamicStiffness of the fixed vehicle),
/// and the contact spring, the vehicle and the track are compliances in
/// series (the Schur complement of the block system on the contact forces,
/// docs/forced-response.md sec. 1):
///   H = -(I + S X)^-1 S,  X = I / h + G,  h = sH + kH w,
/// a 4 x 4 solve instead of the 14 x 14 one; lanes by forward mode,
///   A0 y_m = -(S X_m) y0.
/// Returns false where the track roots are not valid.
template <typename T>
bool ContactForceMatrixFixedVehicleT(const Parameters<T>& p,
                                     const Eigen::Matrix4cd& S,
                                     const CoupledModel& reference,
                                     double frequency_hz,
                                     Transfer4<T>* H) {
  using Lanes = ScalarLanes<T>;
  constexpr int kN = Lanes::kLanes;
  using Cx = std::complex<double>;
  std::array<std::array<Complex<T>, 4>, 4> G;
  Complex<T> h;
  if (!TrackAndContact(p, reference, frequency_hz, &G, &h)) return false;
  const Complex<T> inverse_h = Complex<T>(T(1.0)) / h;
  Eigen::Matrix4cd X0;
  std::array<Eigen::Matrix4cd, (kN > 0 ? kN : 1)> Xm;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      Complex<T> x = G[i][j];
      if (i == j) x += inverse_h;
      X0(i, j) = Cx(Lanes::Value(x.re), Lanes::Value(x.im));
      for (int m = 0; m < kN; ++m)
        Xm[m](i, j) = Cx(Lanes::Lane(x.re, m), Lanes::Lane(x.im, m));
    }
  }
  const Eigen::PartialPivLU<Eigen::Matrix4cd> lu(Eigen::Matrix4cd::Identity() +
                                                 S * X0);
  const Eigen::Matrix4cd y0 = -lu.solve(S);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      (*H)[i][j] = Complex<T>(Lanes::Make(y0(i, j).real()),
                              Lanes::Make(y0(i, j).imag()));
  for (int m = 0; m < kN; ++m) {
    const Eigen::Matrix4cd ym = -lu.solve(S * (Xm[m] * y0));
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        Lanes::SetLane(&(*H)[i][j].re, m, ym(i, j).real());
        Lanes::SetLane(&(*H)[i][j].im, m, ym(i, j).imag());
      }
    }
  }
  return true;
}

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_MODEL_TRANSFER_H_
