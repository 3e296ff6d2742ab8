// SPDX-License-Identifier: MIT
#include "railid/spectrum/spectrum.h"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/coupled/characteristic.h"
#include "railid/track/branch_points.h"
#include "railid/vehicle/vehicle_modes.h"

namespace railid {
namespace {

// Normalises a null vector to 1 on the coordinate with the largest
// kinetic-energy share and names it.
void FillShape(const CoupledModel& model,
               const ModeVector& v,
               CoupledMode* mode) {
  const auto& M = model.vehicle.M;
  int largest = 0;
  for (int d = 1; d < kVehicleDofs; ++d) {
    if (std::norm(v.shape[d]) * M(d, d) >
        std::norm(v.shape[largest]) * M(largest, largest)) {
      largest = d;
    }
  }
  const std::complex<double> scale = v.shape[largest];
  for (int d = 0; d < kVehicleDofs; ++d) mode->shape[d] = v.shape[d] / scale;
  for (int i = 0; i < 4; ++i) {
    mode->contact_force[i] = v.contact_force[i] / scale;
    mode->rail_deflection[i] = v.rail_deflection[i] / scale;
  }
  mode->name = VehicleModeName(M, mode->shape);
}

}  // namespace

ModeVector NullVector(const CoupledModel& model,
                      std::complex<double> w,
                      int j) {
  CoupledMatrix A, dA;
  RAILID_CHECK(CoupledBlockMatrix(model, w, &A, &dA), "w = " << w);
  RAILID_CHECK(j >= 0 && j < kCoupledSize, "j = " << j);
  const Eigen::JacobiSVD<CoupledMatrix> svd(A, Eigen::ComputeFullV);
  const Eigen::Matrix<std::complex<double>, kCoupledSize, 1> x =
      svd.matrixV()
          .col(kCoupledSize - 1 - j)
          .cwiseProduct(model.column_scale.cast<std::complex<double>>());
  const std::complex<double> h = ContactImpedance(model.params.contact, w);
  ModeVector out;
  for (int d = 0; d < kVehicleDofs; ++d) out.shape[d] = x(d);
  for (int i = 0; i < 4; ++i) {
    out.contact_force[i] = x(kVehicleDofs + i);
    out.rail_deflection[i] = x(i) - x(kVehicleDofs + i) / h;
  }
  return out;
}

Spectrum ComputeSpectrum(const Parameters<double>& p,
                         const SpectrumOptions& options) {
  const CoupledModel model = BuildCoupledModel(p);
  Spectrum out;
  out.pinch_abscissa = RightmostPinchAbscissa(p.track, p.v);
  out.sign_abscissa = model.sign_abscissa;
  const double omega_max = kTwoPi * options.fmax_hz;
  Rectangle region;
  region.re_min = options.re_min;
  if (std::isnan(region.re_min)) {
    region.re_min = -omega_max;
    if (std::isfinite(out.pinch_abscissa)) {
      region.re_min = std::max(
          region.re_min,
          out.pinch_abscissa +
              std::max(0.01 * std::abs(out.pinch_abscissa), 1e-4 * omega_max));
    }
  }
  region.re_max =
      std::isnan(options.re_max) ? 0.25 * omega_max : options.re_max;
  // Just below the real axis, so that real zeros lie inside; conjugate
  // zeros below are dropped from the list (D(conj w) = conj D(w)).
  region.im_min = -1e-6 * omega_max;
  region.im_max = omega_max;

  const AnalyticFunction D = [&model](std::complex<double> w) {
    return EvaluateCoupled(model, w);
  };
  // Edges moved to count zeros lying on them must not cross sigma_p, left of
  // which the continued D is not single-valued.
  ZeroFinderOptions finder = options.finder;
  if (std::isfinite(out.pinch_abscissa)) {
    finder.edge_limits.re_min =
        std::max(finder.edge_limits.re_min, out.pinch_abscissa);
  }
  const ZeroFinderResult found = FindZeros(D, region, finder);
  out.region = found.region;
  out.certified_count = found.certified_count;
  out.found_count = found.found_count;
  out.certified = found.certified;
  out.evaluations = found.evaluations;
  out.message = found.message;
  for (const FoundZero& zero : found.zeros) {
    // Below the axis only conjugates of listed zeros (and real zeros
    // rounded a hair below it).
    if (zero.w.imag() < -1e-8 * std::max(1.0, std::abs(zero.w))) continue;
    CoupledMode mode;
    mode.w = zero.w;
    mode.frequency_hz = zero.w.imag() / kTwoPi;
    mode.damping_ratio = -zero.w.real() / std::abs(zero.w);
    mode.multiplicity = zero.multiplicity;
    mode.cluster = zero.cluster;
    mode.error_estimate = zero.newton_step;
    FillShape(model, NullVector(model, zero.w, 0), &mode);
    out.modes.push_back(mode);
  }
  std::sort(
      out.modes.begin(), out.modes.end(), [](const auto& a, const auto& b) {
        return a.frequency_hz < b.frequency_hz;
      });
  return out;
}

std::vector<ModeCluster> ClusterModes(const Spectrum& s, double relative) {
  const int n = static_cast<int>(s.modes.size());
  std::vector<bool> taken(n, false);
  std::vector<ModeCluster> out;
  auto close = [&](int a, int b) {
    const std::complex<double> wa = s.modes[a].w, wb = s.modes[b].w;
    return std::abs(wa - wb) <= relative * std::max(std::abs(wa), std::abs(wb));
  };
  for (int i = 0; i < n; ++i) {
    if (taken[i]) continue;
    ModeCluster c;
    c.members.push_back(i);
    taken[i] = true;
    for (std::size_t k = 0; k < c.members.size(); ++k) {
      for (int j = i + 1; j < n; ++j) {
        if (!taken[j] && close(c.members[k], j)) {
          c.members.push_back(j);
          taken[j] = true;
        }
      }
    }
    std::sort(c.members.begin(), c.members.end());
    for (int a : c.members) {
      c.multiplicity += s.modes[a].multiplicity;
      for (int b : c.members)
        c.split = std::max(c.split, std::abs(s.modes[a].w - s.modes[b].w));
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace railid
