// SPDX-License-Identifier: MIT
// Design quantities of one candidate vehicle (docs/design.md): from the
// certified spectrum (spectrum/spectrum.h: least damping ratio, named modal
// frequencies; spectrum/stability.h: critical speed), from the exact forced
// response (response/fast_frf.h, response/frf.h: wheel-force and carbody
// acceleration rms as PSD integrals) and from the static solution
// (coupled/static_solution.h). Pure functions: safe to call from many
// threads at once.
#ifndef RAILID_DESIGN_QUANTITIES_H_
#define RAILID_DESIGN_QUANTITIES_H_

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "railid/design/study.h"
#include "railid/params/parameters.h"
#include "railid/spectrum/spectrum.h"

namespace railid {

/// A quantity's value at each evaluated speed and its aggregate.
struct QuantityValue {
  std::string name;            ///< QuantityName(spec)
  std::vector<double> speeds;  ///< [m/s]; empty when speed-independent
  std::vector<double> values;  ///< per speed (one value when independent)
  /// Aggregate over the speeds: min for min_damping_ratio, max for the
  /// forced quantities, the first speed's value for modal frequencies.
  /// critical_speed is +inf when no mode reaches Re w = 0 in the range.
  double value = std::numeric_limits<double>::quiet_NaN();
  bool ok = false;      ///< false: not evaluated reliably (see message)
  std::string message;  ///< why not ok ("spectrum not certified at ...")
};

/// The certified spectra of one candidate, one per speed, computed once and
/// shared by the quantities that need them.
struct SpectrumSet {
  std::vector<double> speeds;     ///< [m/s]
  std::vector<Spectrum> spectra;  ///< same order
  double fmax_hz = 0.0;           ///< band of every spectrum [Hz]
};

/// Spectra of `p` at `speeds` with SpectrumOptions::fmax_hz = fmax_hz.
SpectrumSet ComputeSpectra(const Parameters<double>& p,
                           const std::vector<double>& speeds,
                           double fmax_hz);

/// The speeds a quantity is evaluated at: spec.speed, or `study_speeds`.
std::vector<double> QuantitySpeeds(const QuantitySpec& spec,
                                   const std::vector<double>& study_speeds);

/// Whether the quantity is read from the certified spectrum.
bool UsesSpectrum(const QuantitySpec& spec);

/// Evaluates one quantity of `p` (p.v is replaced by each speed). Spectra
/// are taken from `spectra` when it holds the speed with a band reaching
/// spec.band_hz[1], else computed. Never throws for a bad candidate: the
/// value is then not ok, with the reason.
QuantityValue EvaluateQuantity(const QuantitySpec& spec,
                               const Parameters<double>& p,
                               const std::vector<double>& study_speeds,
                               const SpectrumSet* spectra);

/// |W_b(i 2 pi f)|, the EN 12299 / ISO 2631-4 vertical comfort weighting as
/// ISO 8041 specifies it: band limits 0.4 and 100 Hz (Q = 1/sqrt 2),
/// a-v transition f3 = f4 = 16 Hz, Q4 = 0.55, upward step f5 = 2.5 Hz,
/// Q5 = 0.9, f6 = 4 Hz, Q6 = 0.95, gain K = 1.024 [-].
double WbWeighting(double frequency_hz);

/// One-sided time-frequency PSD of the irregularity seen by a wheel at
/// speed v [m^2/Hz]: S_t(f) = (2 pi / v) S(Omega), Omega = 2 pi f / v
/// (S per rad/m, docs/irregularity.md), times spec.psd_scale.
double TimeFrequencyPsd(const QuantitySpec& spec, double v, double f_hz);

/// The wheel-force variances sigma_i^2 [N^2] of the four wheels at speed
/// p.v: the integral over the band of |H_i(f)|^2 S_t(f), H_i the
/// single-input transfer of the moving profile (fast_frf.h), which holds the
/// cross-spectral terms e^{i Omega (L_j - L_k)} of the delayed inputs.
/// Returns false with *why set when the band is empty or the FRF fails.
bool WheelForceVariances(const QuantitySpec& spec,
                         const Parameters<double>& p,
                         std::array<double, 4>* variance,
                         std::string* why);

/// Carbody acceleration variances [(m/s^2)^2] at the centre, over bogie 1
/// and over bogie 2 at speed p.v (W_b weighted when spec.wb_weighting).
bool CarbodyAccelerationVariances(const QuantitySpec& spec,
                                  const Parameters<double>& p,
                                  std::array<double, 3>* variance,
                                  std::string* why);

}  // namespace railid

#endif  // RAILID_DESIGN_QUANTITIES_H_
