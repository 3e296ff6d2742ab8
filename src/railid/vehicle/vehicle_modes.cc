// SPDX-License-Identifier: MIT
#include "railid/vehicle/vehicle_modes.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {
namespace {

Eigen::MatrixXd FirstOrderMatrix(const Eigen::MatrixXd& M,
                                 const Eigen::MatrixXd& C,
                                 const Eigen::MatrixXd& K) {
  const Eigen::Index n = M.rows();
  RAILID_CHECK(M.cols() == n && C.rows() == n && K.rows() == n,
               "matrix sizes differ");
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -lu.solve(K);
  A.bottomRightCorner(n, n) = -lu.solve(C);
  return A;
}

bool ByImagThenReal(const std::complex<double>& a,
                    const std::complex<double>& b) {
  if (a.imag() != b.imag()) return a.imag() < b.imag();
  return a.real() < b.real();
}

}  // namespace

std::string VehicleModeName(
    const VehicleMatrix<double>& M,
    const std::array<std::complex<double>, kVehicleDofs>& x) {
  auto energy = [&](int dof) { return std::norm(x[dof]) * M(dof, dof); };
  const double wheelsets = energy(0) + energy(1) + energy(2) + energy(3);
  const double bogie_z = energy(kBogie1Z) + energy(kBogie2Z);
  const double bogie_psi = energy(kBogie1Psi) + energy(kBogie2Psi);
  const double carbody_z = energy(kCarbodyZ);
  const double carbody_psi = energy(kCarbodyPsi);
  const double all[5] = {carbody_z, carbody_psi, bogie_z, bogie_psi, wheelsets};
  static const char* const kNames[5] = {"carbody_bounce",
                                        "carbody_pitch",
                                        "bogie_bounce",
                                        "bogie_pitch",
                                        "wheelset_bounce"};
  return kNames[std::max_element(all, all + 5) - all];
}

std::vector<std::complex<double>> StateSpaceEigenvalues(
    const Eigen::MatrixXd& M,
    const Eigen::MatrixXd& C,
    const Eigen::MatrixXd& K) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(
      FirstOrderMatrix(M, C, K),
      /*computeEigenvectors=*/false);
  RAILID_CHECK(solver.info() == Eigen::Success, "eigen-solver failed");
  std::vector<std::complex<double>> out(
      solver.eigenvalues().data(),
      solver.eigenvalues().data() + solver.eigenvalues().size());
  std::sort(out.begin(), out.end(), ByImagThenReal);
  return out;
}

std::vector<VehicleMode> RigidTrackModes(const Parameters<double>& p) {
  const DirectVehicle<double> vehicle = AssembleDirectVehicle(p);
  const VehicleMatrix<double> K =
      vehicle.K + p.contact.sH * vehicle.E.transpose() * vehicle.E;
  const VehicleMatrix<double> C =
      vehicle.C + p.contact.kH * vehicle.E.transpose() * vehicle.E;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(
      FirstOrderMatrix(vehicle.M, C, K));
  RAILID_CHECK(solver.info() == Eigen::Success, "eigen-solver failed");
  std::vector<VehicleMode> modes;
  for (Eigen::Index r = 0; r < solver.eigenvalues().size(); ++r) {
    const std::complex<double> lambda = solver.eigenvalues()(r);
    if (lambda.imag() < 0.0) continue;  // one per conjugate pair
    VehicleMode mode;
    mode.lambda = lambda;
    mode.natural_frequency_hz = std::abs(lambda) / kTwoPi;
    mode.damped_frequency_hz = lambda.imag() / kTwoPi;
    mode.damping_ratio = -lambda.real() / std::abs(lambda);
    int largest = 0;
    double largest_energy = -1.0;
    for (int d = 0; d < kVehicleDofs; ++d) {
      mode.shape[d] = solver.eigenvectors()(d, r);
      const double e = std::norm(mode.shape[d]) * vehicle.M(d, d);
      if (e > largest_energy) {
        largest_energy = e;
        largest = d;
      }
    }
    const std::complex<double> scale = mode.shape[largest];
    for (auto& x : mode.shape) x /= scale;
    mode.name = VehicleModeName(vehicle.M, mode.shape);
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) {
    return a.natural_frequency_hz < b.natural_frequency_hz;
  });
  return modes;
}

}  // namespace railid
