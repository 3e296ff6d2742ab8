// SPDX-License-Identifier: MIT
// Record synthesis: wheel-rail force records F_i(t), t = n / f_s, for a rail
// irregularity r(x) (docs/forced-response.md). The moving-frame system is
// linear and time invariant, so
//
//   F_i(t) = F_i,static + sum_j (h_ij * r_j)(t),  r_j(t) = r(x0 + v t + L_j),
//
// with h_ij the impulse responses of the 4x4 contact-force matrix H_ij(f)
// (frf.h). The convolution is done by FFT at p f_s (p = oversampling) over a
// window that starts T_lead before the first sample: circular wrap-around
// and the start-up transient both decay like e^{sigma t}, sigma < 0 the
// rightmost singularity of H (the least-damped coupled mode or the track's
// pinch point), so T_lead = ln(1/tolerance) / |sigma| bounds them by
// `tolerance` relative to the response. H is tapered by a C-infinity step
// from 0.8 f_s/2 to f_s/2 (an anti-aliasing filter: the record is exact below
// 0.8 of its Nyquist frequency and nothing aliases into it), so the discrete
// impulse response is smooth and short; a lead-out after the record absorbs
// the taper kernel's non-causal part. The physical forces are causal, so the
// record needs r only up to the leading wheel at the last sample; past the
// end of what the caller covers (SynthesisOptions::coverage_end) each input
// is held at r(coverage_end). Oversampling (p > 1) only refines how the input
// r_j(t) is sampled.
#ifndef RAILID_RESPONSE_RECORD_H_
#define RAILID_RESPONSE_RECORD_H_

#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "railid/coupled/characteristic.h"
#include "railid/data/dataset.h"
#include "railid/irregularity/band_limited_profile.h"
#include "railid/irregularity/irregularity.h"
#include "railid/numerics/any_size_fft.h"
#include "railid/params/parameters.h"

namespace railid {

/// Records are exact below this fraction of their Nyquist frequency f_s/2;
/// the anti-aliasing taper takes them to zero at f_s/2.
inline constexpr double kRecordExactFraction = 0.8;

/// The anti-aliasing weight: 1 below f_pass, 0 above f_stop and a C-infinity
/// step in between (also used by the finite-element engine's decimation).
double AntiAliasingTaper(double f, double f_pass, double f_stop);

/// How long before the record the irregularity must be known.
struct LeadIn {
  double seconds = 0.0;     ///< T_lead [s]
  double decay_rate = 0.0;  ///< -sigma, > 0 when the system is stable [1/s]
  /// What sets sigma: the mode's name and frequency, or "track pinch point".
  std::string limited_by;
  bool certified = false;  ///< the spectrum behind sigma was certified
  bool stable = false;     ///< every mode decays (sigma < 0)
};

/// T_lead = ln(1 / tolerance) / |sigma| with sigma = max(Re w_k, sigma_p)
/// over the certified spectrum 0..fmax_hz (spectrum/spectrum.h) and the
/// rightmost pinch point. Modes above fmax_hz are track-dominated and decay
/// faster than k / 2 rhoA; documented in docs/forced-response.md.
LeadIn RequiredLeadIn(const Parameters<double>& p,
                      double tolerance = 1e-8,
                      double fmax_hz = 250.0);

struct SynthesisOptions {
  double sample_rate = 2048.0;  ///< record sample rate f_s [Hz]
  std::size_t samples = 20480;  ///< record length (>= 2)
  double lead_in = 20.0;        ///< T_lead [s] (RequiredLeadIn gives it)
  int oversampling = 2;         ///< p >= 1: internal rate p f_s
  /// r is read at no position beyond this [m]: where a wheel would pass it
  /// (in the lead-out after the record) its input is held at
  /// r(coverage_end). Must be >= IrregularitySpan's end (RAILID_CHECK).
  /// Infinity: r is read over the whole lead-out.
  double coverage_end = std::numeric_limits<double>::infinity();
};

/// Positions the irregularity must cover: [x0 + L_4 - v T_lead,
/// x0 + v (n - 1) / f_s + L_1] [m], the trailing wheel at the start of the
/// lead-in to the leading wheel at the last sample. The window also runs a
/// lead-out T_out past the record (so that the anti-aliasing taper's
/// non-causal kernel does not wrap onto the last samples); there r is read
/// up to SynthesisOptions::coverage_end and held beyond it.
std::array<double, 2> IrregularitySpan(const CoupledModel& model,
                                       double x0,
                                       const SynthesisOptions& options);

/// T_out: how far past the last sample the window runs, ~50 / (taper
/// width) [s]. A profile that reaches v T_out past IrregularitySpan's end
/// gives the record without the held extension.
double SynthesisLeadOut(double sample_rate, int oversampling);

struct SynthesizedRecord {
  double sample_rate = 0.0;  ///< [Hz]
  double x0 = 0.0;           ///< carbody centre at the first sample [m]
  std::array<double, 4> static_force;  ///< F_i,static (SolveStaticDirect) [N]
  /// Dynamic part sum_j h_ij * r_j [N].
  std::array<std::vector<double>, 4> dynamic_force;
  /// static + dynamic [N].
  std::array<std::vector<double>, 4> contact_force;
  std::size_t fft_size = 0;  ///< internal window length
  int frf_evaluations = 0;   ///< exact evaluations of H
  /// Smallest contact_force sample; < 0 where the linear contact is invalid.
  ContactMinimum min_contact;
};

/// FFT plans and buffers reused across RecordWindow::Apply calls (a new
/// plan recomputes its twiddles or its chirp). One per thread.
struct SynthesisWorkspace {
  FftWorkspace fft;                                           ///< plans by size
  std::array<std::vector<std::complex<double>>, 4> spectrum;  ///< F_i[k]
  std::vector<double> samples;  ///< inverse output
};

/// Half spectra of the four wheel inputs over a window, R_j[k], k <= n / 2.
using WheelSpectra = std::array<std::vector<std::complex<double>>, 4>;

/// The FFT window of a synthesis: the wheel inputs r_j(t) over lead-in,
/// record and lead-out, transformed once, so that records for many transfer
/// matrices H (identification) cost one inverse FFT per wheel each.
/// Immutable after construction; Apply is thread-safe.
class RecordWindow {
 public:
  /// Samples and transforms r(x0 + v t + L_j) (model.L, model.params.v > 0).
  RecordWindow(const CoupledModel& model,
               const std::function<double(double)>& r,
               double x0,
               const SynthesisOptions& options);
  /// The same for a sampled profile read as it declares: linear as
  /// EvaluateProfile, band-limited on the window's uniform grid by
  /// SampleBandLimitedInputs; positions held inside [x_start,
  /// min(coverage_end, x_end)].
  RecordWindow(const CoupledModel& model,
               const SampledProfile& profile,
               double x0,
               const SynthesisOptions& options);

  std::size_t size() const { return n_; }  ///< window length (samples)
  /// Bins 0..active_bins()-1 have a non-zero taper (f < f_s / 2).
  std::size_t active_bins() const { return active_bins_; }
  double frequency(std::size_t k) const;  ///< of bin k [Hz]
  double taper(std::size_t k) const;      ///< anti-aliasing weight of bin k
  /// The time at which window sample k samples the inputs [s]: (k - first)
  /// / (p f_s), held inside [-T_lead, record end + lead-out].
  double InputTime(std::size_t k) const;
  /// The transforms of inputs u_j given by `sample(j, InputTime(k))` (the
  /// window's own inputs are sample(j, t) = r(x0 + v t + L_j); other
  /// speeds, offsets and derivatives with respect to them are others).
  void TransformInputs(const std::function<double(int, double)>& sample,
                       WheelSpectra* out,
                       SynthesisWorkspace* workspace = nullptr) const;
  /// The time grid behind InputTime: InputTime(k) = clamp(t0 + k / (p f_s),
  /// t_lo, t_hi); returns {t0, 1 / (p f_s), t_lo, t_hi} [s].
  std::array<double, 4> InputTimeGrid() const;
  /// The transforms of given samples u_j[k], k < size().
  void TransformSamples(const std::array<std::vector<double>, 4>& samples,
                        WheelSpectra* out,
                        SynthesisWorkspace* workspace = nullptr) const;
  /// The window's own input spectra.
  const WheelSpectra& inputs() const { return input_; }
  /// Record samples of sum_j h_ij * r_j for the transfer `transfer(k, &H)`
  /// at every active bin k (4 x 4, any linear response: H or dH/dtheta).
  /// The response is band-limited below f_s/2, so the inverse transform runs
  /// at the record rate (n/p points) whatever the input oversampling p.
  void Apply(
      const std::function<void(std::size_t, Eigen::Matrix4cd*)>& transfer,
      std::array<std::vector<double>, 4>* dynamic,
      SynthesisWorkspace* workspace = nullptr) const;
  /// As Apply, for the force spectra F_i[k] = `forces(k, &F)` at every
  /// active bin (e.g. H R + H' R' for a derivative that moves the inputs).
  void ApplySpectrum(
      const std::function<void(std::size_t, Eigen::Vector4cd*)>& forces,
      std::array<std::vector<double>, 4>* dynamic,
      SynthesisWorkspace* workspace = nullptr) const;

 private:
  // Everything but the inputs.
  RecordWindow(const CoupledModel& model,
               double x0,
               const SynthesisOptions& options);

  SynthesisOptions options_;
  double fs_internal_ = 0.0;
  std::size_t n_ = 0;
  std::size_t first_ = 0;  // internal index of the first record sample
  std::size_t active_bins_ = 0;
  std::array<double, 2> taper_band_;
  std::array<double, 2> time_range_;  // [t_first, t_last] of the inputs [s]
  WheelSpectra input_;                // R_j[k]
};

/// Synthesises the record for r(x) [m] (called at x0 + v t + L_j for the
/// internal times t in [-T_lead, (n-1)/f_s + T_out], positions clamped to
/// options.coverage_end). Needs v > 0 (RAILID_CHECK).
/// Throws InputError("", "/track", ...) where H is not defined (undamped
/// track).
SynthesizedRecord SynthesizeRecord(const CoupledModel& model,
                                   const std::function<double(double)>& r,
                                   double x0,
                                   const SynthesisOptions& options);

/// As above, for a sampled profile read as it declares (RecordWindow).
SynthesizedRecord SynthesizeRecord(const CoupledModel& model,
                                   const SampledProfile& profile,
                                   double x0,
                                   const SynthesisOptions& options);

/// The inputs r(x_jk) of a band-limited profile on the window's grid, x_jk
/// = clamp(x0 + v InputTime(k) + L_j, x_lo, x_hi), and (slope not null)
/// dr/dx there (0 where held at the profile's ends): four chirp-z
/// evaluations on the uniform grid x0 + L_j + v (t0 + k / (p f_s)), the
/// held times and positions taking r at the hold (BandLimitedProfile).
void SampleBandLimitedInputs(const RecordWindow& window,
                             const BandLimitedProfile& profile,
                             double x0,
                             double v,
                             const std::array<double, 4>& L,
                             double x_lo,
                             double x_hi,
                             std::array<std::vector<double>, 4>* r,
                             std::array<std::vector<double>, 4>* slope,
                             FftWorkspace* workspace);

/// The input spectra of a band-limited profile read at speed v and shifted
/// by `shift`, r_j(t) = r(x0 + v t + L_j - shift) held inside [x_start,
/// x_end], and, where not null, those of dr_j/dv = t r'(x) times v_scale and
/// of dr_j/dshift = -r'(x) times shift_scale (the fit's unknowns v and
/// dx_irregularity, scaled by their dp/du).
void TransformBandLimitedInputs(const RecordWindow& window,
                                const BandLimitedProfile& profile,
                                double x0,
                                double v,
                                double shift,
                                const std::array<double, 4>& L,
                                double v_scale,
                                double shift_scale,
                                WheelSpectra* inputs,
                                WheelSpectra* d_speed,
                                WheelSpectra* d_shift,
                                SynthesisWorkspace* workspace);

/// Root mean square of the four channels together [N].
double RecordRms(const std::array<std::vector<double>, 4>& channels);

/// Adds independent Gaussian noise of standard deviation sigma [N] to every
/// sample: Box-Muller on u = (r >> 11) 2^-53 from std::mt19937_64(seed), so
/// the result depends only on the arguments.
void AddGaussianNoise(double sigma,
                      uint64_t seed,
                      std::array<std::vector<double>, 4>* channels);

/// The smallest 2^a 3^b 5^c >= n with a >= 2 (fast real FFT sizes).
std::size_t FastFftSize(std::size_t n);

}  // namespace railid

#endif  // RAILID_RESPONSE_RECORD_H_
