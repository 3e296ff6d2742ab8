// SPDX-License-Identifier: MIT
// Records from the finite-element engine (fe_record.h).
#include "railid/fe/fe_record.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/irregularity/band_limited_profile.h"
#include "railid/numerics/any_size_fft.h"
#include "railid/response/record.h"

namespace railid {
namespace {

// As in SynthesizeRecord (response/record.cc): the run goes on this many
// taper widths past the record (and starts as many before it) so that the
// taper kernel's tails stay outside the record.
constexpr double kLeadOutWidths = 50.0;
// The start reads r just ahead of each wheel for r' (kH > 0) [m].
constexpr double kSlopeReach = 1e-4;

struct Timeline {
  int substeps = 1;
  double dt = 0.0;
  long lead = 0;      // steps before the first sample
  long pre = 0;       // steps of the filter's run-in before it
  long record = 0;    // steps from the first to the last sample
  long lead_out = 0;  // steps after the last sample
  double f_pass = 0.0, f_stop = 0.0;
};

Timeline MakeTimeline(const Parameters<double>& p,
                      const FeDiscretisation& plan,
                      const FeOptions& o,
                      double lead_in) {
  RAILID_CHECK(o.samples >= 2 && o.sample_rate > 0.0 && lead_in >= 0.0,
               "bad record options");
  (void)p;
  Timeline t;
  t.substeps = plan.substeps;
  t.dt = plan.time_step;
  t.record = static_cast<long>(o.samples - 1) * t.substeps;
  if (o.anti_aliasing) {
    t.f_stop = o.sample_rate / 2.0;
    t.f_pass = kRecordExactFraction * t.f_stop;
    const double seconds = kLeadOutWidths / (t.f_stop - t.f_pass);
    t.lead_out = static_cast<long>(std::ceil(seconds / t.dt));
    t.pre = t.lead_out;
  }
  t.lead_out = (t.lead_out + t.substeps - 1) / t.substeps * t.substeps;
  const long samples_lead =
      static_cast<long>(std::ceil(lead_in * o.sample_rate - 1e-9));
  t.lead = std::max(samples_lead * t.substeps, t.pre);
  t.lead = (t.lead + t.substeps - 1) / t.substeps * t.substeps;
  return t;
}

// Band-limited interpolation by q of x (FFT zero padding). The fast-size
// padding blends the last value back to the first by a raised cosine, so
// that the periodic extension has no jump to ring at the ends.
std::vector<double> Upsample(const std::vector<double>& x, int q) {
  const std::size_t n = x.size();
  if (q == 1 || n < 2) return x;
  const std::size_t np = FastFftSize(n + std::max<std::size_t>(64, n / 32));
  std::vector<double> padded(np);
  std::copy(x.begin(), x.end(), padded.begin());
  const std::size_t gap = np - n + 1;
  for (std::size_t k = n; k < np; ++k) {
    const double u = static_cast<double>(k - n + 1) / gap;
    const double w = 0.5 - 0.5 * std::cos(kPi * u);
    padded[k] = (1.0 - w) * x.back() + w * x.front();
  }
  // m = np q has q's prime factors, which can be large (AnySizeFft).
  FftWorkspace fft;
  std::vector<std::complex<double>> coarse;
  fft.Forward(padded, &coarse);
  const std::size_t m = np * q;
  std::vector<std::complex<double>> fine(m / 2 + 1, 0.0);
  for (std::size_t k = 0; k < coarse.size(); ++k) {
    fine[k] = static_cast<double>(q) * coarse[k];
  }
  if (np % 2 == 0) fine[np / 2] *= 0.5;  // the coarse Nyquist bin, shared
  std::vector<double> out;
  fft.Inverse(fine.data(), m, &out);
  out.resize((n - 1) * q + 1);
  return out;
}

}  // namespace

double FeLeadIn(const FeOptions& options, double decay_rate) {
  if (!std::isnan(options.lead_in)) return options.lead_in;
  RAILID_CHECK(decay_rate > 0.0 && options.lead_in_tolerance > 0.0 &&
                   options.lead_in_tolerance < 1.0,
               "decay rate " << decay_rate);
  return std::log(1.0 / options.lead_in_tolerance) / decay_rate;
}

std::array<double, 2> FeIrregularitySpan(const Parameters<double>& p,
                                         double x0,
                                         const FeOptions& options,
                                         double lead_in) {
  const FeDiscretisation plan =
      PlanFeDiscretisation(p, ContinuousSupport(p), options);
  const Timeline t = MakeTimeline(p, plan, options, lead_in);
  const std::array<double, 4> L = Derive(p).L;
  return {x0 + L[3] - p.v * (t.lead * t.dt),
          x0 + p.v * ((t.record + t.lead_out) * t.dt) + L[0] + kSlopeReach};
}

namespace {

// r at x_first + k h, k < count, for one wheel (the p f_s input grid).
using GridSampler = std::function<void(
    double x_first, double h, std::size_t count, std::vector<double>* out)>;

FeRecord SimulateFeWith(const Parameters<double>& p,
                        const FeSupport& support,
                        const FeIrregularity& r,
                        const GridSampler& grid,
                        double x0,
                        const FeOptions& o) {
  RAILID_CHECK(!std::isnan(o.lead_in), "set the lead-in (FeLeadIn)");
  const FeDiscretisation plan = PlanFeDiscretisation(p, support, o);
  const Timeline t = MakeTimeline(p, plan, o, o.lead_in);
  FeRecord out;
  out.sample_rate = o.sample_rate;
  out.x0 = x0;
  out.discretisation = plan;
  out.lead_in = t.lead * t.dt;

  FeEngine engine(p, support, plan);
  const double x_start = x0 - p.v * (t.lead * t.dt);
  const long first_kept = t.lead - t.pre;
  const long last = t.lead + t.record + t.lead_out;
  const std::array<double, 4> L = Derive(p).L;
  // The input under each wheel at every step.
  std::array<std::vector<double>, 4> input;
  FeWheelInput start;
  if (o.irregularity_oversampling > 0) {
    const int q = t.substeps / o.irregularity_oversampling;
    RAILID_CHECK(q * o.irregularity_oversampling == t.substeps && last % q == 0,
                 "substeps " << t.substeps);
    std::vector<double> coarse(static_cast<std::size_t>(last / q) + 1);
    for (int i = 0; i < 4; ++i) {
      if (grid) {
        grid(x_start + L[i], p.v * (q * t.dt), coarse.size(), &coarse);
      } else {
        for (std::size_t k = 0; k < coarse.size(); ++k)
          coarse[k] =
              r(x_start + p.v * ((static_cast<long>(k) * q) * t.dt) + L[i]);
      }
      input[i] = Upsample(coarse, q);
      start.r[i] = input[i][0];
      if (p.contact.kH != 0.0)
        start.rate[i] = (input[i][1] - input[i][0]) / t.dt;
    }
  } else {
    start = WheelInput(p, x_start, r);
  }
  const FeStaticState smooth = engine.SolveStatic(x_start, FeWheelInput());
  out.static_force = smooth.contact_force;
  engine.StartStatic(x_start, start);

  const std::size_t kept = static_cast<std::size_t>(last - first_kept + 1);
  std::array<std::vector<double>, 4> series;
  for (auto& s : series) s.reserve(kept);
  for (int i = 0; i < 4; ++i) {
    out.rail_deflection[i].reserve(o.samples);
  }
  double min_force = std::numeric_limits<double>::infinity();
  for (long k = 0; k <= last; ++k) {
    if (o.progress && (k % kFeProgressSteps == 0 || k == last)) {
      FeProgress at;
      at.simulated = static_cast<double>(k) * t.dt;
      at.total = static_cast<double>(last) * t.dt;
      at.lead_in = out.lead_in;
      at.steps = k;
      o.progress(at);
    }
    if (k > 0) {
      if (o.irregularity_oversampling > 0) {
        const std::size_t kk = static_cast<std::size_t>(k);
        engine.Step({input[0][kk], input[1][kk], input[2][kk], input[3][kk]});
      } else {
        engine.Step(r);
      }
    }
    const std::array<double, 4>& F = engine.contact_force();
    bool lost = false;
    for (int i = 0; i < 4; ++i) {
      min_force = std::min(min_force, F[i]);
      lost = lost || F[i] <= 0.0;
    }
    if (lost && plan.contact == FeContactLaw::kHertz) ++out.contact_loss_steps;
    if (k >= first_kept) {
      for (int i = 0; i < 4; ++i)
        series[i].push_back(F[i] - out.static_force[i]);
    }
    const long in_record = k - t.lead;
    if (in_record >= 0 && in_record <= t.record &&
        in_record % t.substeps == 0) {
      const std::array<double, 4> z = engine.rail_deflection();
      for (int i = 0; i < 4; ++i) out.rail_deflection[i].push_back(z[i]);
    }
  }
  out.min_contact_force = min_force;
  out.steps = engine.steps();
  out.dofs = engine.dofs();
  out.window_length = engine.window_length();
  out.factorisations = engine.factorisations();
  out.newton_failures = engine.newton_failures();

  if (o.anti_aliasing) {
    const std::size_t n = FastFftSize(kept);
    const double fs_int = t.substeps * o.sample_rate;
    FftWorkspace fft;
    std::vector<std::complex<double>> spectrum;
    std::vector<double> buffer(n);
    for (int i = 0; i < 4; ++i) {
      // Held at its last value over the fast-size padding.
      std::copy(series[i].begin(), series[i].end(), buffer.begin());
      std::fill(buffer.begin() + kept, buffer.end(), series[i].back());
      fft.Forward(buffer, &spectrum);
      for (std::size_t k = 0; k < spectrum.size(); ++k) {
        spectrum[k] *= AntiAliasingTaper(k * fs_int / n, t.f_pass, t.f_stop);
      }
      fft.Inverse(spectrum.data(), n, &buffer);
      series[i].assign(buffer.begin(), buffer.begin() + kept);
    }
  }
  for (int i = 0; i < 4; ++i) {
    out.dynamic_force[i].resize(o.samples);
    out.contact_force[i].resize(o.samples);
    for (std::size_t m = 0; m < o.samples; ++m) {
      const double d =
          series[i][static_cast<std::size_t>(t.pre) + m * t.substeps];
      out.dynamic_force[i][m] = d;
      out.contact_force[i][m] = out.static_force[i] + d;
    }
  }
  return out;
}

}  // namespace

FeRecord SimulateFe(const Parameters<double>& p,
                    const FeSupport& support,
                    const FeIrregularity& r,
                    double x0,
                    const FeOptions& o) {
  return SimulateFeWith(p, support, r, nullptr, x0, o);
}

FeRecord SimulateFe(const Parameters<double>& p,
                    const FeSupport& support,
                    const SampledProfile& profile,
                    double x0,
                    const FeOptions& o) {
  if (profile.interpolation == ProfileInterpolation::kLinear) {
    return SimulateFe(
        p,
        support,
        [&](double x) {
          return EvaluateProfile(profile, std::min(x, profile.x_end()));
        },
        x0,
        o);
  }
  const BandLimitedProfile band(profile);
  const auto value = [&](double x) {
    return band.Value(std::clamp(x, profile.x_start, profile.x_end()));
  };
  FftWorkspace fft;
  return SimulateFeWith(
      p,
      support,
      value,
      [&](double x_first,
          double h,
          std::size_t count,
          std::vector<double>* out) {
        band.Sample(x_first,
                    h,
                    count,
                    profile.x_start,
                    profile.x_end(),
                    out,
                    nullptr,
                    &fft);
      },
      x0,
      o);
}

}  // namespace railid
