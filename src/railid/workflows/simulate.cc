// SPDX-License-Identifier: MIT
// Record synthesis into a dataset (simulate.h).
#include "railid/workflows/simulate.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/data/band.h"
#include "railid/identification/free_parameters.h"

namespace railid {
namespace {

// Longest record accepted, in samples per channel (memory ~ 8 x this x 8 B).
constexpr double kMaxSamples = 5e7;

double RoundTo(double x, double resolution) {
  return resolution > 0.0 ? std::round(x / resolution) * resolution : x;
}

// BeforeProfile::kZero: r = 0 on the `before` metres of lead-in in front of
// the profile, on its grid, stored with the dataset so that it stays
// self-consistent. The record is then exact for that rail; against the
// steady state of a longer rail it carries the start-up transient of a run
// from rest at the profile's first point, which decays like
// exp(-decay_rate t) (docs/forced-response.md, "Why no start-up transient").
void ZeroFillBefore(const CoupledModel& model,
                    double x0,
                    double before,
                    const LeadIn& lead_in,
                    SampledProfile* profile,
                    SimulationResult* out) {
  const double available =
      std::max(0.0, (x0 + model.L[3] - profile->x_start) / model.params.v);
  const auto m =
      static_cast<std::size_t>(std::ceil(before / profile->dx * (1.0 - 1e-12)));
  profile->values.insert(profile->values.begin(), m, 0.0);
  profile->x_start -= static_cast<double>(m) * profile->dx;
  out->zero_filled_m = static_cast<double>(m) * profile->dx;
  std::ostringstream note;
  note.precision(3);
  note << "the profile starts " << before
       << " m after the lead-in does: r = 0 (smooth rail) there, "
       << out->zero_filled_m << " m zero-filled; the profile gives "
       << available << " s of the " << lead_in.seconds
       << " s lead-in, so the first samples carry a start-up transient of "
          "about exp(-"
       << lead_in.decay_rate << " x " << available
       << ") = " << std::exp(-lead_in.decay_rate * available)
       << " of the response";
  out->notes.push_back(note.str());
}

}  // namespace

void SimulateOptions::Validate() const {
  const auto fail = [](const std::string& field, const std::string& what) {
    throw InputError("", field, what);
  };
  if (!(sample_rate > 0.0 && sample_rate <= 1e7))
    fail("sample_rate",
         std::to_string(sample_rate) +
             " Hz: expected a sample rate in (0, 1e7] Hz");
  if (!(duration > 0.0) || !(duration * sample_rate <= kMaxSamples))
    fail("duration",
         std::to_string(duration) +
             " s: expected a duration > 0 s and at most 5e7 "
             "samples at the sample rate");
  if (std::llround(duration * sample_rate) < 2)
    fail("duration", "the record would have fewer than 2 samples");
  if (!(noise_sigma >= 0.0) || !std::isfinite(noise_sigma))
    fail("noise_sigma", "expected a noise level >= 0 N (or a percentage)");
  if (!(noise_relative >= 0.0 && noise_relative <= 10.0))
    fail("noise_relative", "expected a relative noise level of 0..1000 %");
  if (noise_sigma > 0.0 && noise_relative > 0.0)
    fail("noise_relative", "give the noise either in N or in %, not both");
  if (oversampling < 1 || oversampling > 16)
    fail("oversampling", "expected 1..16");
  if (x0 && !std::isfinite(*x0)) fail("x0", "expected a finite position in m");
  if (!std::isnan(profile_dx) && !(profile_dx > 0.0))
    fail("profile_dx", "expected a grid spacing > 0 m");
  for (const std::string& name : free) {
    if (ParameterIndex(name) < 0)
      fail("free",
           "\"" + name + "\" is not one of the 43 paper parameters" +
               ParameterNameHint(name));
  }
  for (const std::string& name : truth) {
    if (ParameterIndex(name) < 0)
      fail("truth",
           "\"" + name + "\" is not one of the 43 paper parameters" +
               ParameterNameHint(name));
  }
  if (band_hz) {
    switch (CheckBand(*band_hz, sample_rate)) {
      case BandFault::kNone:
        break;
      case BandFault::kNotOrdered:
        fail("band_hz", "expected 0 <= f_lo < f_hi Hz");
        break;
      case BandFault::kAboveNyquist:
        fail("band_hz",
             "expected f_hi <= " + FormatNumber(sample_rate / 2.0) +
                 " Hz, the Nyquist frequency of the sample rate");
        break;
    }
  }
  if (engine == SimulationEngine::kExact) {
    if (fe_support)
      fail("fe_support",
           "a track support belongs to the finite-element engine; expected "
           "engine = SimulationEngine::kFe (the exact engine's track is the "
           "parameter set's continuous foundation)");
    if (fe_contact != FeContactLaw::kLinear)
      fail("fe_contact",
           "the nonlinear Hertz contact belongs to the finite-element "
           "engine; expected engine = SimulationEngine::kFe (the exact "
           "engine is linear)");
  }
}

SimulationResult Simulate(const Parameters<double>& params,
                          const std::string& params_file,
                          const IrregularityInput& irregularity,
                          const std::string& irregularity_file,
                          const SimulateOptions& o) {
  o.Validate();
  if (!(params.v > 0.0)) {
    throw InputError(params_file,
                     "/v",
                     "0 m/s: a record of the response to a rail irregularity "
                     "needs the vehicle to move; expected v > 0 m/s");
  }
  SimulationResult out;
  out.lead_in = RequiredLeadIn(params, o.lead_in_tolerance);
  if (!out.lead_in.stable) {
    std::ostringstream s;
    s << params.v << " m/s: the vehicle-track system is unstable at this "
      << "speed (" << out.lead_in.limited_by << " grows at "
      << -out.lead_in.decay_rate
      << " 1/s), so no steady-state record exists; expected a speed below "
         "the critical speed (identify stability)";
    throw InputError(params_file, "/v", s.str());
  }
  if (!out.lead_in.certified) {
    out.notes.push_back(
        "the spectrum that sets the lead-in is not certified; the lead-in "
        "rests on the modes found");
  }
  const CoupledModel model = BuildCoupledModel(params);
  SynthesisOptions synthesis;
  synthesis.sample_rate = o.sample_rate;
  synthesis.samples =
      static_cast<std::size_t>(std::llround(o.duration * o.sample_rate));
  synthesis.lead_in = out.lead_in.seconds;
  synthesis.oversampling = o.oversampling;

  const double v = params.v;
  const bool fe = o.engine == SimulationEngine::kFe;
  FeOptions fe_options;
  fe_options.sample_rate = o.sample_rate;
  fe_options.samples = synthesis.samples;
  fe_options.contact = o.fe_contact;
  fe_options.irregularity_oversampling = o.oversampling;
  fe_options.progress = o.fe_progress;
  if (fe) fe_options.lead_in = FeLeadIn(fe_options, out.lead_in.decay_rate);
  // Spans relative to x0 (affine in x0). `need` is what a sampled profile
  // must cover: the trailing wheel at the start of the lead-in to the
  // leading wheel at the last sample (the forces are causal; past a
  // profile's end the engines see each input held at r(x_end)). `read`
  // adds the engine's lead-out; a generated profile reaches through it, so
  // that its record needs no extension.
  const std::array<double, 2> exact_need =
      IrregularitySpan(model, 0.0, synthesis);
  const double duration =
      static_cast<double>(synthesis.samples - 1) / o.sample_rate;
  const std::array<double, 2> read =
      fe ? FeIrregularitySpan(params, 0.0, fe_options, fe_options.lead_in)
         : std::array<double, 2>{
               exact_need[0],
               v * (duration +
                    SynthesisLeadOut(o.sample_rate, o.oversampling)) +
                   model.L[0]};
  const std::array<double, 2> need = {read[0], exact_need[1]};
  SampledProfile profile;
  double x0 = 0.0;
  if (const auto* sampled = std::get_if<SampledProfile>(&irregularity)) {
    profile = *sampled;
    x0 = o.x0 ? *o.x0 : profile.x_start - need[0];
    const double lo = x0 + need[0], hi = x0 + need[1];
    const double before = profile.x_start - lo, after = hi - profile.x_end();
    const bool refuse_before =
        before > 0.0 && o.before == BeforeProfile::kRefuse;
    if (refuse_before || after > 0.0) {
      std::string what = "the profile covers [" +
                         FormatMetres(profile.x_start) + ", " +
                         FormatMetres(profile.x_end()) +
                         "] but the record and its lead-in need [" +
                         FormatMetres(lo) + ", " + FormatMetres(hi) + "]:";
      if (refuse_before)
        what += " " + FormatMetres(before) + " missing at the start";
      if (after > 0.0)
        what += " " + FormatMetres(after) + " missing at the end";
      throw InputError(irregularity_file, "/values", what);
    }
    if (before > 0.0)
      ZeroFillBefore(model, x0, before, out.lead_in, &profile, &out);
  } else {
    const auto& spec = std::get<IrregularitySpec>(irregularity);
    x0 = o.x0 ? *o.x0 : -read[0];
    const double dx = std::isnan(o.profile_dx)
                          ? v / (o.oversampling * o.sample_rate)
                          : o.profile_dx;
    // The grid is anchored at x = 0 (multiples of dx) and brackets the span.
    const double lo = std::floor((x0 + read[0]) / dx) * dx;
    const std::size_t n =
        static_cast<std::size_t>(std::ceil((x0 + read[1] - lo) / dx)) + 1;
    if (n > 2e8) {
      throw InputError("",
                       "profile_dx",
                       "the profile would need " + std::to_string(n) +
                           " points; expected a coarser grid");
    }
    profile = SampleIrregularity(spec, lo, dx, n, &out.notes);
    for (double& r : profile.values) r = RoundTo(r, o.profile_resolution);
  }
  out.span = {x0 + read[0], std::min(x0 + read[1], profile.x_end())};

  // Both engines read the profile as it declares, held past its end (the
  // FE engine reads its lead-out too).
  synthesis.coverage_end = profile.x_end();
  std::array<std::vector<double>, 4> forces;
  if (fe) {
    const FeSupport support =
        o.fe_support ? *o.fe_support : ContinuousSupport(params);
    FeRecord rec = SimulateFe(params, support, profile, x0, fe_options);
    out.dynamic_rms = RecordRms(rec.dynamic_force);
    forces = std::move(rec.contact_force);
    for (int i = 0; i < 4; ++i) {
      rec.dynamic_force[i].clear();
      rec.rail_deflection[i].clear();
    }
    out.lead_in.seconds = rec.lead_in;
    if (rec.newton_failures > 0) {
      out.notes.push_back(std::to_string(rec.newton_failures) +
                          " time steps of the Hertz contact did not converge "
                          "to the tolerance (the last iterate was kept)");
    }
    out.fe = std::move(rec);
  } else {
    // The profile as it declares itself read (a generated one: linear).
    const SynthesizedRecord rec =
        SynthesizeRecord(model, profile, x0, synthesis);
    out.fft_size = rec.fft_size;
    out.frf_evaluations = rec.frf_evaluations;
    out.dynamic_rms = RecordRms(rec.dynamic_force);
    forces = rec.contact_force;
  }
  // Of the noise-free record: the physics, not the noise.
  out.min_contact = SmallestContactForce(forces, o.sample_rate);
  out.noise_sigma = o.noise_relative > 0.0 ? o.noise_relative * out.dynamic_rms
                                           : o.noise_sigma;
  if (out.noise_sigma > 0.0)
    AddGaussianNoise(out.noise_sigma, o.noise_seed, &forces);
  for (auto& channel : forces)
    for (double& x : channel) x = RoundTo(x, o.force_resolution);

  Dataset& d = out.dataset;
  d.description = o.description;
  d.params = params;
  d.record.sample_rate = o.sample_rate;
  d.record.x0 = x0;
  d.record.contact_force = std::move(forces);
  d.irregularity = std::move(profile);
  GeneratorInfo generator;
  generator.program = "identify simulate";
  generator.engine = fe ? "fe" : "exact";
  generator.noise_sigma = out.noise_sigma;
  generator.noise_seed = o.noise_seed;
  if (const auto* spec = std::get_if<IrregularitySpec>(&irregularity))
    generator.irregularity_seed = spec->seed;
  if (out.zero_filled_m > 0.0) generator.zero_filled_m = out.zero_filled_m;
  if (out.min_contact.force < 0.0) generator.tensile_contact = out.min_contact;
  d.generator = generator;
  const std::vector<std::string> truth =
      o.truth.empty() ? DefaultFreeParameters() : o.truth;
  Parameters<double> copy = params;
  for (const std::string& name : truth)
    d.truth.emplace_back(name, ParameterByIndex(copy, ParameterIndex(name)));
  if (!o.free.empty() || o.band_hz) {
    FitSettings fit;
    fit.free = o.free.empty() ? truth : o.free;
    fit.band_hz = o.band_hz;
    d.fit = fit;
  }
  return out;
}

}  // namespace railid
