// SPDX-License-Identifier: MIT
// The complete spectrum of the hybrid system: every complex eigenfrequency
// w_k (zeros of D(w), the coupled characteristic function) in a region of
// the w plane, with the winding-number certificate, mode shapes and names.
// This is what the paper left open in sec. 4 (docs/spectrum.md).
#ifndef RAILID_SPECTRUM_SPECTRUM_H_
#define RAILID_SPECTRUM_SPECTRUM_H_

#include <array>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "railid/numerics/zero_finder.h"
#include "railid/params/parameters.h"
#include "railid/vehicle/direct_vehicle.h"

namespace railid {

struct SpectrumOptions {
  /// Upper end of the frequency band: Im w <= 2 pi fmax_hz [Hz].
  double fmax_hz = 250.0;
  /// Left edge of the region [1/s]; NaN: just right of the rightmost pinch
  /// point sigma_p (by max(1 % of |sigma_p|, 1e-4 2 pi fmax_hz)), but not
  /// left of -2 pi fmax_hz.
  double re_min = std::numeric_limits<double>::quiet_NaN();
  /// Right edge [1/s]; NaN: pi fmax_hz / 2 (growth rates that large are
  /// far beyond any physical instability of the model).
  double re_max = std::numeric_limits<double>::quiet_NaN();
  /// The zero finder's own options.
  ZeroFinderOptions finder;
};

/// One eigenfrequency (a conjugate pair counted once, Im w >= 0).
struct CoupledMode {
  std::complex<double> w;  ///< e^{wt} [1/s]
  double frequency_hz;     ///< Im w / 2 pi [Hz]
  double damping_ratio;    ///< -Re w / |w| [-]
  int multiplicity = 1;    ///< of the zero of D
  bool cluster = false;    ///< unresolved cluster of `multiplicity` zeros
  double error_estimate;   ///< Newton's remaining step |D/D'| [1/s]
  /// Mode shape in the vehicle coordinates q (VehicleDofName), scaled so
  /// that the coordinate with the largest kinetic-energy share is 1.
  std::array<std::complex<double>, kVehicleDofs> shape;
  /// Contact-force amplitudes per unit shape [N per m or rad].
  std::array<std::complex<double>, 4> contact_force;
  /// Rail deflection at the contact points per unit shape [m per m or rad].
  std::array<std::complex<double>, 4> rail_deflection;
  /// The vehicle body and motion with most kinetic energy.
  std::string name;
};

/// Unnormalised mode vector at a zero w of D: the j-th smallest right
/// singular vector of the block matrix A(w) (j < multiplicity), as the 10
/// vehicle coordinates, the 4 contact forces and the rail deflection at the
/// contact points (contact law F = h (Z - z_rail)).
struct ModeVector {
  std::array<std::complex<double>, kVehicleDofs> shape;
  std::array<std::complex<double>, 4> contact_force;
  std::array<std::complex<double>, 4> rail_deflection;
};
struct CoupledModel;
ModeVector NullVector(const CoupledModel& model, std::complex<double> w, int j);

struct Spectrum {
  std::vector<CoupledMode> modes;  ///< sorted by frequency
  Rectangle region;                ///< where the zeros were counted
  int certified_count = -1;  ///< winding of the region (with multiplicity)
  int found_count = 0;       ///< sum of multiplicities found
  bool certified = false;    ///< found == certified, every box accepted
  double pinch_abscissa;     ///< sigma_p, rightmost pinch point [1/s]
  double sign_abscissa;      ///< right of it sign labels are analytic [1/s]
  int evaluations = 0;       ///< evaluations of D
  std::string message;       ///< the zero finder's account
};

/// Finds every zero of D in the region (default: the band 0..fmax right of
/// sigma_p, where the continued D is analytic and its zeros unique). Zeros
/// left of sigma_p depend on where the branch cuts are put and are not
/// reported.
Spectrum ComputeSpectrum(const Parameters<double>& p,
                         const SpectrumOptions& options = SpectrumOptions());

/// Modes whose eigenvalues agree to a relative kNearMultipleRelative: one
/// near-multiple root, for display. The zero finder reports a multiple
/// root either as one zero of multiplicity m (when it cannot separate them)
/// or as m simple zeros a hair apart (four nearly independent wheelsets);
/// both print as one row with the multiplicity and the split.
struct ModeCluster {
  std::vector<int> members;  ///< indices into Spectrum::modes, ascending
  int multiplicity = 0;      ///< sum of the members' multiplicities
  /// Largest |w_a - w_b| between members [1/s]; 0 for a single zero (of
  /// multiplicity > 1: split below the finder's resolution).
  double split = 0.0;
};

/// |w_a - w_b| <= this times max(|w_a|, |w_b|): the same root [-].
inline constexpr double kNearMultipleRelative = 1e-5;

/// The modes of `s` grouped (single linkage) by kNearMultipleRelative, in
/// the order of their first member.
std::vector<ModeCluster> ClusterModes(const Spectrum& s,
                                      double relative = kNearMultipleRelative);

}  // namespace railid

#endif  // RAILID_SPECTRUM_SPECTRUM_H_
