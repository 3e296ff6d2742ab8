// SPDX-License-Identifier: MIT
// Record synthesis by FFT (record.h; method in docs/forced-response.md).
#include "railid/response/record.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <sstream>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/core/error.h"
#include "railid/coupled/static_solution.h"
#include "railid/numerics/band_limited.h"
#include "railid/response/fast_frf.h"
#include "railid/spectrum/spectrum.h"

namespace railid {
namespace {

// The anti-aliasing taper runs from this fraction of the record's Nyquist
// frequency to the Nyquist frequency itself, so that nothing aliases into
// the record (the record is exact below it; kRecordExactFraction in
// record.h).

// The taper's kernel is non-causal (it is symmetric in time) and decays
// faster than any power beyond ~ a few / (f_stop - f_pass); the window runs
// on past the record by this many of those widths so that its wrap-around
// does not reach the last samples.
constexpr double kLeadOutWidths = 50.0;

// Taper band [f_pass, f_stop] for record rate fs (the same for every
// oversampling factor: oversampling only refines the input's sampling).
std::array<double, 2> TaperBand(double fs, int /*p*/) {
  return {kRecordExactFraction * fs / 2.0, fs / 2.0};
}

double LeadOutSeconds(double fs, int p) {
  const std::array<double, 2> band = TaperBand(fs, p);
  return kLeadOutWidths / (band[1] - band[0]);
}

}  // namespace

// C-infinity step: 1 below f_pass, 0 above f_stop, 1 - S(u) in between with
// S(u) = e^{-1/u} / (e^{-1/u} + e^{-1/(1-u)}). Its kernel has
// super-algebraically decaying tails (a raised cosine's decay only like
// t^-3, which the direct contact-spring feedthrough, ~sH r, makes visible).
double AntiAliasingTaper(double f, double f_pass, double f_stop) {
  return SmoothSpectralStep(f, f_pass, f_stop);
}

double SynthesisLeadOut(double sample_rate, int oversampling) {
  return LeadOutSeconds(sample_rate, oversampling);
}

std::size_t FastFftSize(std::size_t n) {
  std::size_t best = 0;
  for (std::size_t a = 4; a < 2 * std::max<std::size_t>(n, 4); a *= 2) {
    for (std::size_t b = a; b < 2 * std::max<std::size_t>(n, 4) * 3; b *= 3) {
      for (std::size_t c = b; c < 2 * std::max<std::size_t>(n, 4) * 5; c *= 5) {
        if (c >= n && (best == 0 || c < best)) best = c;
      }
    }
  }
  return best;
}

LeadIn RequiredLeadIn(const Parameters<double>& p,
                      double tolerance,
                      double fmax_hz) {
  RAILID_CHECK(tolerance > 0.0 && tolerance < 1.0, "tolerance " << tolerance);
  SpectrumOptions options;
  options.fmax_hz = fmax_hz;
  const Spectrum spectrum = ComputeSpectrum(p, options);
  LeadIn out;
  out.certified = spectrum.certified;
  double sigma = spectrum.pinch_abscissa;
  out.limited_by = "the track's rightmost pinch point";
  for (const CoupledMode& mode : spectrum.modes) {
    if (mode.w.real() > sigma) {
      sigma = mode.w.real();
      std::ostringstream s;
      s << mode.name << " at " << mode.frequency_hz << " Hz";
      out.limited_by = s.str();
    }
  }
  out.decay_rate = -sigma;
  out.stable = sigma < 0.0;
  out.seconds = out.stable ? std::log(1.0 / tolerance) / -sigma
                           : std::numeric_limits<double>::infinity();
  return out;
}

std::array<double, 2> IrregularitySpan(const CoupledModel& model,
                                       double x0,
                                       const SynthesisOptions& options) {
  const double v = model.params.v;
  const double duration =
      static_cast<double>(options.samples - 1) / options.sample_rate;
  return {x0 + model.L[3] - v * options.lead_in,
          x0 + v * duration + model.L[0]};
}

RecordWindow::RecordWindow(const CoupledModel& model,
                           const std::function<double(double)>& r,
                           double x0,
                           const SynthesisOptions& options)
    : RecordWindow(model, x0, options) {
  const double v = model.params.v;
  TransformInputs(
      [&](int j, double t) {
        return r(std::min(x0 + v * t + model.L[j], options.coverage_end));
      },
      &input_);
}

RecordWindow::RecordWindow(const CoupledModel& model,
                           const SampledProfile& profile,
                           double x0,
                           const SynthesisOptions& options)
    : RecordWindow(model, x0, options) {
  const double v = model.params.v;
  const double hold = std::min(options.coverage_end, profile.x_end());
  if (profile.interpolation == ProfileInterpolation::kLinear) {
    TransformInputs(
        [&](int j, double t) {
          return EvaluateProfile(profile,
                                 std::min(x0 + v * t + model.L[j], hold));
        },
        &input_);
    return;
  }
  SynthesisWorkspace workspace;
  std::array<std::vector<double>, 4> samples;
  SampleBandLimitedInputs(*this,
                          BandLimitedProfile(profile),
                          x0,
                          v,
                          model.L,
                          profile.x_start,
                          hold,
                          &samples,
                          nullptr,
                          &workspace.fft);
  TransformSamples(samples, &input_, &workspace);
}

RecordWindow::RecordWindow(const CoupledModel& model,
                           double x0,
                           const SynthesisOptions& options)
    : options_(options) {
  const double v = model.params.v;
  RAILID_CHECK(v > 0.0, "v = " << v);
  RAILID_CHECK(options.sample_rate > 0.0 && options.samples >= 2 &&
                   options.oversampling >= 1 && options.lead_in >= 0.0,
               "bad synthesis options");
  const int p = options.oversampling;
  const double fs = options.sample_rate;
  fs_internal_ = p * fs;
  const std::size_t record_internal = (options.samples - 1) * p + 1;
  const std::size_t lead =
      static_cast<std::size_t>(std::ceil(options.lead_in * fs_internal_));
  const std::size_t lead_out =
      static_cast<std::size_t>(std::ceil(LeadOutSeconds(fs, p) * fs_internal_));
  n_ = FastFftSize(lead + record_internal + lead_out);
  // Any extra length of the fast size goes to the lead-in.
  first_ = n_ - record_internal - lead_out;
  taper_band_ = TaperBand(fs, p);

  // The fast-size padding and the rounding of the lead-in and lead-out to
  // whole samples must not reach before IrregularitySpan or past the
  // lead-out: there each input is held at its value at -T_lead (or at the
  // end of the lead-out). Past coverage_end the input is held at
  // r(coverage_end): the record's forces are causal, so only the taper's
  // short non-causal kernel sees the extension, on the last samples
  // (docs/forced-response.md, "The end of the record").
  time_range_ = {
      -options.lead_in,
      static_cast<double>(options.samples - 1) / fs + LeadOutSeconds(fs, p)};
  const double x_need = IrregularitySpan(model, x0, options)[1];
  RAILID_CHECK(options.coverage_end >= x_need - 1e-9 * (1.0 + std::abs(x_need)),
               "coverage_end " << options.coverage_end
                               << " m before the leading wheel's last "
                                  "position "
                               << x_need << " m");
  const std::size_t bins = n_ / 2 + 1;
  active_bins_ = 0;
  while (active_bins_ < bins && taper(active_bins_) > 0.0) ++active_bins_;
}

double RecordWindow::InputTime(std::size_t k) const {
  return std::clamp(
      (static_cast<double>(k) - static_cast<double>(first_)) / fs_internal_,
      time_range_[0],
      time_range_[1]);
}

void RecordWindow::TransformInputs(
    const std::function<double(int, double)>& sample,
    WheelSpectra* out,
    SynthesisWorkspace* workspace) const {
  SynthesisWorkspace local;
  SynthesisWorkspace& ws = workspace != nullptr ? *workspace : local;
  ws.samples.resize(n_);
  for (int j = 0; j < 4; ++j) {
    for (std::size_t k = 0; k < n_; ++k)
      ws.samples[k] = sample(j, InputTime(k));
    ws.fft.Forward(ws.samples, &(*out)[j]);
  }
}

std::array<double, 4> RecordWindow::InputTimeGrid() const {
  return {-static_cast<double>(first_) / fs_internal_,
          1.0 / fs_internal_,
          time_range_[0],
          time_range_[1]};
}

void RecordWindow::TransformSamples(
    const std::array<std::vector<double>, 4>& samples,
    WheelSpectra* out,
    SynthesisWorkspace* workspace) const {
  SynthesisWorkspace local;
  SynthesisWorkspace& ws = workspace != nullptr ? *workspace : local;
  for (int j = 0; j < 4; ++j) {
    RAILID_CHECK(samples[j].size() == n_, "samples " << samples[j].size());
    ws.fft.Forward(samples[j], &(*out)[j]);
  }
}

void SampleBandLimitedInputs(const RecordWindow& window,
                             const BandLimitedProfile& profile,
                             double x0,
                             double v,
                             const std::array<double, 4>& L,
                             double x_lo,
                             double x_hi,
                             std::array<std::vector<double>, 4>* r,
                             std::array<std::vector<double>, 4>* slope,
                             FftWorkspace* workspace) {
  const std::array<double, 4> t = window.InputTimeGrid();
  for (int j = 0; j < 4; ++j) {
    // clamp(a + v clamp(t0 + k dt, t_lo, t_hi), x_lo, x_hi) = clamp(a + v
    // t0 + k v dt, lo, hi), v > 0: one uniform grid between two holds.
    const double a = x0 + L[j];
    const double hi = std::min(x_hi, a + v * t[3]);
    const double lo = std::min(std::max(x_lo, a + v * t[2]), hi);
    profile.Sample(a + v * t[0],
                   v * t[1],
                   window.size(),
                   lo,
                   hi,
                   &(*r)[j],
                   slope != nullptr ? &(*slope)[j] : nullptr,
                   workspace);
  }
}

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
                                SynthesisWorkspace* workspace) {
  SynthesisWorkspace local;
  SynthesisWorkspace& ws = workspace != nullptr ? *workspace : local;
  std::array<std::vector<double>, 4> r, slope;
  const bool derive = d_speed != nullptr || d_shift != nullptr;
  SampleBandLimitedInputs(window,
                          profile,
                          x0 - shift,
                          v,
                          L,
                          profile.x_start(),
                          profile.x_end(),
                          &r,
                          derive ? &slope : nullptr,
                          &ws.fft);
  window.TransformSamples(r, inputs, &ws);
  if (d_speed != nullptr) {
    for (int j = 0; j < 4; ++j)
      for (std::size_t k = 0; k < window.size(); ++k)
        r[j][k] = v_scale * window.InputTime(k) * slope[j][k];
    window.TransformSamples(r, d_speed, &ws);
  }
  if (d_shift != nullptr) {
    for (int j = 0; j < 4; ++j)
      for (std::size_t k = 0; k < window.size(); ++k)
        r[j][k] = -shift_scale * slope[j][k];
    window.TransformSamples(r, d_shift, &ws);
  }
}

double RecordWindow::frequency(std::size_t k) const {
  return static_cast<double>(k) * fs_internal_ / static_cast<double>(n_);
}

double RecordWindow::taper(std::size_t k) const {
  return AntiAliasingTaper(frequency(k), taper_band_[0], taper_band_[1]);
}

void RecordWindow::Apply(
    const std::function<void(std::size_t, Eigen::Matrix4cd*)>& transfer,
    std::array<std::vector<double>, 4>* dynamic,
    SynthesisWorkspace* workspace) const {
  Eigen::Matrix4cd H;
  ApplySpectrum(
      [&](std::size_t k, Eigen::Vector4cd* F) {
        transfer(k, &H);
        for (int i = 0; i < 4; ++i) {
          std::complex<double> sum = 0.0;
          for (int j = 0; j < 4; ++j) sum += H(i, j) * input_[j][k];
          (*F)(i) = sum;
        }
      },
      dynamic,
      workspace);
}

void RecordWindow::ApplySpectrum(
    const std::function<void(std::size_t, Eigen::Vector4cd*)>& forces,
    std::array<std::vector<double>, 4>* dynamic,
    SynthesisWorkspace* workspace) const {
  SynthesisWorkspace local;
  SynthesisWorkspace& ws = workspace != nullptr ? *workspace : local;
  // F vanishes from f_s/2 (the taper), so the record samples, every p-th
  // internal sample, are the n/p-point inverse of bins 0..n/(2p) once the
  // offset of the first sample from the coarse grid is a phase ramp
  // (Oppenheim & Schafer, Discrete-Time Signal Processing, sec. 4.6).
  const int p = options_.oversampling;
  const std::size_t coarse = n_ % (2 * p) == 0 ? n_ / p : n_;
  const std::size_t stride = coarse == n_ ? p : 1;
  const std::size_t shift = coarse == n_ ? 0 : first_ % p;
  const std::size_t start = coarse == n_ ? first_ : first_ / p;
  const std::size_t bins = coarse / 2 + 1;
  RAILID_CHECK(active_bins_ <= bins - (coarse == n_ ? 0 : 1),
               "active bins " << active_bins_ << " of " << bins);
  const double scale = static_cast<double>(coarse) / static_cast<double>(n_);
  const double ramp =
      2.0 * kPi * static_cast<double>(shift) / static_cast<double>(n_);
  std::array<std::vector<std::complex<double>>, 4>& F = ws.spectrum;
  for (auto& channel : F) channel.assign(bins, 0.0);
  Eigen::Vector4cd Fk;
  for (std::size_t k = 0; k < active_bins_; ++k) {
    forces(k, &Fk);
    const std::complex<double> weight =
        scale * taper(k) *
        (shift == 0 ? std::complex<double>(1.0)
                    : std::polar(1.0, ramp * static_cast<double>(k)));
    for (int i = 0; i < 4; ++i) F[i][k] = weight * Fk(i);
  }
  for (int i = 0; i < 4; ++i) {
    ws.fft.Inverse(F[i].data(), coarse, &ws.samples);
    (*dynamic)[i].resize(options_.samples);
    for (std::size_t m = 0; m < options_.samples; ++m)
      (*dynamic)[i][m] = ws.samples[start + m * stride];
  }
}

namespace {

SynthesizedRecord SynthesizeOnWindow(const CoupledModel& model,
                                     const RecordWindow& window,
                                     double x0,
                                     const SynthesisOptions& options) {
  SynthesizedRecord out;
  out.sample_rate = options.sample_rate;
  out.x0 = x0;
  out.fft_size = window.size();
  const StaticSolution<double> statics = SolveStaticDirect(model.params);
  for (int i = 0; i < 4; ++i) out.static_force[i] = statics.contact_force[i];

  // H exactly at every active bin, by one warm-started sweep (fast_frf.h).
  const ContactForceEvaluator evaluator(model);
  std::vector<double> frequencies(window.active_bins());
  for (std::size_t k = 0; k < frequencies.size(); ++k)
    frequencies[k] = window.frequency(k);
  std::vector<Eigen::Matrix4cd> H;
  out.frf_evaluations = static_cast<int>(frequencies.size());
  if (!evaluator.EvaluateSweep(frequencies, &H)) {
    throw InputError("",
                     "/track",
                     "the track has no decaying response on 0.." +
                         std::to_string(options.sample_rate / 2.0) +
                         " Hz (a root of P on Re lambda = 0: undamped "
                         "track?); expected k > 0");
  }
  window.Apply([&](std::size_t k, Eigen::Matrix4cd* Hk) { *Hk = H[k]; },
               &out.dynamic_force);
  for (int i = 0; i < 4; ++i) {
    out.contact_force[i].resize(options.samples);
    for (std::size_t m = 0; m < options.samples; ++m)
      out.contact_force[i][m] = out.static_force[i] + out.dynamic_force[i][m];
  }
  out.min_contact = SmallestContactForce(out.contact_force, out.sample_rate);
  return out;
}

}  // namespace

SynthesizedRecord SynthesizeRecord(const CoupledModel& model,
                                   const std::function<double(double)>& r,
                                   double x0,
                                   const SynthesisOptions& options) {
  return SynthesizeOnWindow(
      model, RecordWindow(model, r, x0, options), x0, options);
}

SynthesizedRecord SynthesizeRecord(const CoupledModel& model,
                                   const SampledProfile& profile,
                                   double x0,
                                   const SynthesisOptions& options) {
  return SynthesizeOnWindow(
      model, RecordWindow(model, profile, x0, options), x0, options);
}

double RecordRms(const std::array<std::vector<double>, 4>& channels) {
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& c : channels) {
    for (double x : c) sum += x * x;
    count += c.size();
  }
  return count == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(count));
}

void AddGaussianNoise(double sigma,
                      uint64_t seed,
                      std::array<std::vector<double>, 4>* channels) {
  RAILID_CHECK(sigma >= 0.0 && std::isfinite(sigma), "sigma " << sigma);
  std::mt19937_64 engine(seed);
  const auto uniform = [&engine] {
    return static_cast<double>(engine() >> 11) * 0x1.0p-53;
  };
  for (auto& c : *channels) {
    for (double& x : c) {
      // Box-Muller, one normal per pair of uniforms; 1 - u in (0, 1].
      const double u1 = 1.0 - uniform();
      const double u2 = uniform();
      x += sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    }
  }
}

}  // namespace railid
