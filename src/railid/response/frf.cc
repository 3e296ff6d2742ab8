// SPDX-License-Identifier: MIT
#include "railid/response/frf.h"

#include <Eigen/LU>
#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {
namespace {

using Vector14 = Eigen::Matrix<std::complex<double>, kCoupledSize, 1>;

// Solves the scaled block system for the irregularities r at the wheels:
// with A = diag(R) A_phys diag(C), x = C A^-1 R b.
bool SolveForced(const CoupledModel& model,
                 std::complex<double> w,
                 const Eigen::Matrix4cd& r,
                 Eigen::Matrix<std::complex<double>, kCoupledSize, 4>* x) {
  CoupledMatrix A, dA;
  if (!CoupledBlockMatrix(model, w, &A, &dA)) return false;
  const std::complex<double> h = ContactImpedance(model.params.contact, w);
  Eigen::Matrix<std::complex<double>, kCoupledSize, 4> b;
  b.setZero();
  b.bottomRows<4>() = h * r;
  b = model.row_scale.cast<std::complex<double>>().asDiagonal() * b;
  *x = model.column_scale.cast<std::complex<double>>().asDiagonal() *
       A.partialPivLu().solve(b);
  return true;
}

}  // namespace

FrequencyResponse ComputeFrequencyResponse(const CoupledModel& model,
                                           double frequency_hz) {
  const double v = model.params.v;
  RAILID_CHECK(v > 0.0 && frequency_hz > 0.0,
               "v = " << v << ", f = " << frequency_hz);
  const double omega = kTwoPi * frequency_hz;
  const double kappa = omega / v;
  Eigen::Matrix4cd r = Eigen::Matrix4cd::Zero();
  for (int i = 0; i < 4; ++i)
    r(i, 0) = std::exp(std::complex<double>(0.0, kappa * model.L[i]));
  FrequencyResponse out;
  out.frequency_hz = frequency_hz;
  Eigen::Matrix<std::complex<double>, kCoupledSize, 4> x;
  out.ok = SolveForced(model, {0.0, omega}, r, &x);
  if (!out.ok) return out;
  const std::complex<double> w(0.0, omega);
  const std::complex<double> h = ContactImpedance(model.params.contact, w);
  for (int d = 0; d < kVehicleDofs; ++d) out.coordinates(d) = x(d, 0);
  for (int i = 0; i < 4; ++i) {
    out.contact_force[i] = x(kVehicleDofs + i, 0);
    // F = h (Z - z - r)  =>  z = Z - r - F / h.
    out.rail_deflection[i] = x(i, 0) - r(i, 0) - out.contact_force[i] / h;
  }
  out.carbody_acceleration = w * w * out.coordinates(kCarbodyZ);
  return out;
}

Eigen::Matrix4cd ContactForceMatrix(const CoupledModel& model,
                                    double frequency_hz) {
  Eigen::Matrix<std::complex<double>, kCoupledSize, 4> x;
  const bool ok = SolveForced(
      model, {0.0, kTwoPi * frequency_hz}, Eigen::Matrix4cd::Identity(), &x);
  RAILID_CHECK(ok, "track roots not valid at f = " << frequency_hz << " Hz");
  return x.bottomRows<4>();
}

bool ContactForceMatrixWithDerivative(const CoupledModel& model,
                                      double frequency_hz,
                                      Eigen::Matrix4cd* H,
                                      Eigen::Matrix4cd* dH_df) {
  const std::complex<double> w(0.0, kTwoPi * frequency_hz);
  CoupledMatrix A, dA;
  if (!CoupledBlockMatrix(model, w, &A, &dA)) return false;
  const double kH = model.params.contact.kH;
  const std::complex<double> h = ContactImpedance(model.params.contact, w);
  // Scaled unknowns y = diag(C)^-1 x solve A y = diag(R) b, b = h [0; I];
  // differentiating, A y' = diag(R) b' - A' y with b' = kH [0; I].
  const auto R = model.row_scale.cast<std::complex<double>>().asDiagonal();
  const auto C = model.column_scale.cast<std::complex<double>>().asDiagonal();
  Eigen::Matrix<std::complex<double>, kCoupledSize, 4> b, db;
  b.setZero();
  db.setZero();
  b.bottomRows<4>().setIdentity();
  db.bottomRows<4>().setIdentity();
  b *= h;
  db *= kH;
  const Eigen::PartialPivLU<CoupledMatrix> lu(A);
  const Eigen::Matrix<std::complex<double>, kCoupledSize, 4> y =
      lu.solve(R * b);
  const Eigen::Matrix<std::complex<double>, kCoupledSize, 4> dy =
      lu.solve(R * db - dA * y);
  *H = (C * y).bottomRows<4>();
  // d/df = dw/df d/dw with dw/df = 2 pi i.
  *dH_df = std::complex<double>(0.0, kTwoPi) * (C * dy).bottomRows<4>();
  return true;
}

}  // namespace railid
