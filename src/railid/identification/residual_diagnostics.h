// SPDX-License-Identifier: MIT
// Model-mismatch diagnostics of a fit (docs/identification.md, "Records from
// the finite-element engine: model mismatch"). At the estimate, the record
// residual (record_residual.h) of a correctly specified model is the
// measurement noise: white, independent between wheels, its band components
// e_i[k] complex Gaussian with E|e|^2 = 2 sigma^2, so |e_i[k]|^2 / (2 sigma^2)
// is exponential(1). Three tests of that hypothesis, each at a family-wise
// false-alarm probability `false_alarm`, decide the verdict:
//  (a) flatness: the mean power in ~5 % bands against the wheel's noise level
//      (median power / ln 2), Chernoff bound for a mean of n exponentials,
//      P(T >= t) <= exp(-n (t - 1 - ln t));
//  (b) lines at the sleeper-passing frequency v/a and its harmonics: power in
//      the two bins around the line against the local noise level, tail of a
//      sum of two exponentials, P(X >= x) = (1 + x) exp(-x);
//  (c) wheel-to-wheel correlation: the largest normalised circular
//      cross-correlation of two wheels' band-limited residuals over all lags,
//      standard deviation 1/sqrt(2 N) for N independent complex bins, bound
//      P(|rho| >= r) <= exp(-N r^2) per lag (lags every quarter sample).
// Any failed test is "model mismatch"; otherwise "consistent with noise"
// ("not tested" when the band holds fewer than 2 band_min_bins bins).
#ifndef RAILID_IDENTIFICATION_RESIDUAL_DIAGNOSTICS_H_
#define RAILID_IDENTIFICATION_RESIDUAL_DIAGNOSTICS_H_

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "railid/identification/record_residual.h"

namespace railid {

struct ResidualDiagnosticsOptions {
  /// Family-wise false-alarm probability of each of the three tests [-].
  double false_alarm = 1e-3;
  /// Flatness bands: upper / lower edge at least this ratio ...
  double band_ratio = 1.05;
  /// ... and at least this many bins (noise level of a band mean: 18 %).
  int band_min_bins = 32;
  /// Sleeper spacing a for the lines n v / a [m]; 0: no line test.
  double sleeper_spacing = 0.6;
  /// Highest harmonic n of v / a tested.
  int max_harmonics = 12;
  /// Local noise window of a line: +- this fraction of its frequency ...
  double line_window = 0.1;
  /// ... but at least this many bins on each side (excluding the 2 next to
  /// the line's two bins).
  int line_window_min_bins = 64;
};

/// The record residual at an estimate, as complex band bins per wheel.
struct ResidualSpectrum {
  double sample_rate = 0.0;  ///< [Hz]
  int samples = 0;           ///< record length n
  int first_bin = 0;         ///< DFT bin of e[i][0]; bins are contiguous
  double speed = 0.0;        ///< v [m/s]
  /// e_i[k] = sqrt(2/n)(D_meas,i[k] - D_model,i[k]) [N], per wheel.
  std::array<std::vector<std::complex<double>>, 4> e;
  /// The same scaling of the measured record (for the unexplained fraction;
  /// may be empty).
  std::array<std::vector<std::complex<double>>, 4> measured;

  int bins() const { return static_cast<int>(e[0].size()); }
  double frequency(int b) const {
    return (first_bin + b) * sample_rate / samples;
  }
};

/// Evaluates `residual` at the normalised unknowns u (size
/// residual.num_parameters(); from a FitSummary: u_m =
/// free[m].Normalised(estimate[m])). RAILID_CHECK when the model is not
/// defined at u.
ResidualSpectrum ResidualSpectrumAt(const RecordResidual& residual,
                                    const std::vector<double>& u);

/// Sum over the wheels of |d D_i[k] / d p_m|^2 per band bin (same scaling as
/// e), p_m the paper value of free parameter m [N^2 / unit^2]: where in
/// frequency the record informs p_m.
std::vector<double> SensitivitySpectrum(const RecordResidual& residual,
                                        const std::vector<double>& u,
                                        int parameter);

struct BandCheck {
  int wheel = 0;      ///< 0..3
  double f_lo = 0.0;  ///< [Hz]
  double f_hi = 0.0;  ///< [Hz]
  int bins = 0;
  double ratio = 0.0;      ///< band mean power / noise level [-]
  double threshold = 0.0;  ///< ratio at the false-alarm limit [-]
};

struct LineCheck {
  int harmonic = 0;  ///< n of n v / a
  double frequency_hz = 0.0;
  int wheel = 0;
  double ratio = 0.0;      ///< power of the 2 bins / local noise level [-]
  double threshold = 0.0;  ///< ratio at the false-alarm limit [-]
};

struct PairCheck {
  int wheel_a = 0;
  int wheel_b = 0;
  double correlation = 0.0;  ///< largest |rho| over all lags [-]
  double lag_s = 0.0;        ///< where (b behind a for lag > 0) [s]
};

/// What the tests say of the model.
enum class ModelVerdict {
  kNotTested,            ///< too few frequency bins for the tests
  kConsistentWithNoise,  ///< every test passed
  kModelMismatch,        ///< a test failed
};
/// "not tested", "consistent with noise", "model mismatch".
const char* ToString(ModelVerdict verdict);

struct ResidualDiagnostics {
  bool mismatch = false;
  double false_alarm = 0.0;      ///< of each test (the options') [-]
  double sleeper_spacing = 0.0;  ///< a of the line test, 0: none [m]
  ModelVerdict verdict = ModelVerdict::kNotTested;
  std::vector<std::string> notes;       ///< one line per failed test, readable
  std::array<double, 4> noise_sigma{};  ///< median-based sigma [N]
  std::array<double, 4> residual_sigma{};  ///< rms of the components [N]
  /// residual power / measured power in the band (NaN without `measured`).
  std::array<double, 4> unexplained_fraction{};
  BandCheck worst_band;          ///< largest ratio / threshold
  bool flat = true;              ///< (a) passed
  std::vector<LineCheck> lines;  ///< every harmonic in band, every wheel
  bool no_lines = true;          ///< (b) passed
  std::vector<PairCheck> pairs;  ///< the 6 wheel pairs
  double correlation_threshold = 0.0;
  bool independent = true;  ///< (c) passed
};

/// The three tests on a residual spectrum.
ResidualDiagnostics DiagnoseResidual(const ResidualSpectrum& spectrum,
                                     const ResidualDiagnosticsOptions& options);

/// ResidualSpectrumAt + DiagnoseResidual.
ResidualDiagnostics DiagnoseFit(const RecordResidual& residual,
                                const std::vector<double>& u,
                                const ResidualDiagnosticsOptions& options);

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_RESIDUAL_DIAGNOSTICS_H_
