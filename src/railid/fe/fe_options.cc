// SPDX-License-Identifier: MIT
// Discretisation rules of the finite-element engine (fe_options.h).
#include "railid/fe/fe_options.h"

#include <algorithm>
#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/fe/fe_track.h"

namespace railid {
namespace {

// The margin is at least this long [m] and this many 1/beta.
constexpr double kMinimumMargin = 10.0;
constexpr double kMarginDecayLengths = 12.0;

}  // namespace

const char* ToString(FeContactLaw law) {
  return law == FeContactLaw::kLinear ? "linear" : "hertz";
}

FeDiscretisation PlanFeDiscretisation(const Parameters<double>& p,
                                      const FeSupport& support,
                                      const FeOptions& o) {
  RAILID_CHECK(o.sample_rate > 0.0, "sample rate " << o.sample_rate);
  RAILID_CHECK(o.elements_per_wavelength > 0.0 && o.period_error > 0.0 &&
                   o.absorber_length >= 0.0 && o.absorber_attenuation >= 0.0 &&
                   o.substeps >= 0 && o.irregularity_oversampling >= 0,
               "bad FE options");
  FeDiscretisation d;
  d.contact = o.contact;
  d.max_frequency =
      std::isnan(o.max_frequency) ? o.sample_rate / 2.0 : o.max_frequency;
  RAILID_CHECK(d.max_frequency > 0.0, "f_max " << d.max_frequency);
  const double s_rail = support.RailStiffnessPerMetre();
  d.shortest_wavelength =
      ShortestBendingWavelength(p.track, s_rail, p.v, d.max_frequency);
  double h = std::isnan(o.element_size)
                 ? d.shortest_wavelength / o.elements_per_wavelength
                 : o.element_size;
  RAILID_CHECK(h > 0.0, "element size " << h);
  if (support.type == FeSupportType::kDiscrete) {
    d.elements_per_cell = std::max(
        1, static_cast<int>(std::ceil(support.spacing / h * (1.0 - 1e-12))));
    h = support.spacing / d.elements_per_cell;
  }
  d.element_size = h;

  const double dt_rule =
      std::sqrt(12.0 * o.period_error) / (2.0 * kPi * d.max_frequency);
  d.substeps = o.substeps > 0
                   ? o.substeps
                   : std::max(1,
                              static_cast<int>(std::ceil(
                                  1.0 / (dt_rule * o.sample_rate) - 1e-9)));
  if (o.irregularity_oversampling > 0) {
    const int pr = o.irregularity_oversampling;
    d.substeps = (d.substeps + pr - 1) / pr * pr;
  }
  d.time_step = 1.0 / (d.substeps * o.sample_rate);

  const double EI = p.track.E * p.track.I, rhoA = p.track.rho * p.track.A;
  const double beta =
      std::pow(support.StaticStiffnessPerMetre() / (4.0 * EI), 0.25);
  d.margin = std::isnan(o.margin)
                 ? std::max(kMinimumMargin, kMarginDecayLengths / beta)
                 : o.margin;
  RAILID_CHECK(d.margin >= 0.0, "margin " << d.margin);
  d.absorber_length = o.absorber_length;
  // Free-beam group velocity (no foundation: the fastest waves) plus the
  // window's own speed.
  const double c_g = MaxGroupVelocity(p.track, 0.0, d.max_frequency) + p.v;
  d.absorber_damping =
      d.absorber_length > 0.0
          ? 3.0 * o.absorber_attenuation * rhoA * c_g / d.absorber_length
          : 0.0;
  return d;
}

}  // namespace railid
