// SPDX-License-Identifier: MIT
// Validation of the finite-element engine against the exact engine's
// references it shares no code with (issue 5, items 1, 2, 5 and 7, and the
// absorbing ends): the static solution, the steady moving state, the
// closed-form free response, the sleeper-passing frequency and loss of
// contact with the nonlinear Hertz law.
#include "railid/fe/fe_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "railid/coupled/static_solution.h"
#include "railid/fe/fe_record.h"
#include "railid/io/params_json.h"
#include "railid/spectrum/free_response.h"
#include "railid/spectrum/spectrum.h"
#include "railid/track/green_function.h"

namespace railid {
namespace fe_engine_test {

Parameters<double> Manchester() {
  return LoadParametersFile(RAILID_SOURCE_DIR
                            "/datasets/params/manchester_ballasted.json");
}

double Zero(double) { return 0.0; }

// Item 1: v = 0, continuous support, against SolveStaticDirect (0.5 %).
TEST(FeEngine, StaticSolutionAtRestMatchesTheClosedForm) {
  Parameters<double> p = Manchester();
  p.v = 0.0;
  FeOptions o;
  FeEngine engine(p,
                  ContinuousSupport(p),
                  PlanFeDiscretisation(p, ContinuousSupport(p), o));
  const StaticSolution<double> exact = SolveStaticDirect(p);
  double worst = 0.0;
  for (double x :
       {0.0, 0.037, 0.071}) {  // wheels at various points of elements
    const FeStaticState s = engine.SolveStatic(x, Zero);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(s.contact_force[i],
                  exact.contact_force[i],
                  1e-9 * exact.contact_force[i]);
      worst = std::max(
          worst, std::abs(s.rail_deflection[i] / exact.rail_deflection[i] - 1));
    }
  }
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(worst, 1e-4) << "measured";
  // It stays at rest when stepped.
  engine.StartStatic(0.0, Zero);
  for (int k = 0; k < 2000; ++k) engine.Step(Zero);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(engine.contact_force()[i],
                exact.contact_force[i],
                1e-6 * exact.contact_force[i]);
}

// Item 2: smooth track, v = 50 m/s, steady forces and rail deflections from
// the first sample on (no start-up transient), 0.5 %; and at 200 m/s, where
// the static start differs from the moving steady state by 3.6 %
// (Kenney's amplification), a 0.2 s lead-in removes it.
TEST(FeEngine, SmoothTrackRecordEqualsTheMovingSteadyStateFromItsFirstSample) {
  for (double v : {50.0, 200.0}) {
    Parameters<double> p = Manchester();
    p.v = v;
    const StaticSolution<double> exact = SolveStaticDirect(p);
    FeOptions o;
    o.sample_rate = 1024.0;
    o.samples = 205;
    o.lead_in = 0.2;
    o.max_frequency = 400.0;
    const FeRecord rec = SimulateFe(p, ContinuousSupport(p), Zero, 30.0, o);
    double force = 0.0, deflection = 0.0;
    for (int i = 0; i < 4; ++i) {
      for (std::size_t n = 0; n < o.samples; ++n) {
        force = std::max(
            force,
            std::abs(rec.contact_force[i][n] / exact.contact_force[i] - 1));
        deflection = std::max(
            deflection,
            std::abs(rec.rail_deflection[i][n] / exact.rail_deflection[i] - 1));
      }
    }
    EXPECT_LT(force, 5e-3) << v;
    EXPECT_LT(deflection, 5e-3) << v;
    RecordProperty("v" + std::to_string(int(v)) + "_force",
                   std::to_string(force));
    RecordProperty("v" + std::to_string(int(v)) + "_deflection",
                   std::to_string(deflection));
  }
}

// Item 5: started in the closed-form free response's state at t = 0
// (vehicle displacements and velocities, the rail field of the static and
// modal terms), the FE model follows it within 1 % over 2 s.
TEST(FeEngine, FollowsTheClosedFormFreeResponse) {
  const Parameters<double> p = Manchester();
  const Spectrum spectrum = ComputeSpectrum(p);
  InitialConditions ic;
  ic.displacement(kCarbodyZ) = 5e-3;
  ic.displacement(kCarbodyPsi) = -4e-4;
  ic.displacement(kBogie1Z) = 2e-3;
  ic.velocity(kBogie2Psi) = 0.02;
  ic.velocity(kWheelset3) = 0.01;
  const double duration = 2.0, rate = 500.0;
  const FreeResponse exact =
      ComputeFreeResponse(p, spectrum, ic, duration, rate);
  ASSERT_LT(exact.initial_condition_residual, 1e-9);
  const StaticSolution<double> statics = SolveStaticPaper(p);
  const std::array<double, 4> L = Derive(p).L;
  const double x0 = 0.0;
  // Rail field at t = 0: sum over loads l of F_l B(x - x_l, w), static and
  // modal; d/dt of e^{wt} B(x - vt) is w B - v B'.
  const TrackRoots<double> r0 =
      SolveTrackRoots(p.track, p.v, Complex<double>(0, 0));
  std::vector<TrackRoots<double>> roots;
  for (const ModalTerm& t : exact.terms)
    roots.push_back(
        SolveTrackRoots(p.track, p.v, Complex<double>(t.w.real(), t.w.imag())));
  const auto c = [](const Complex<double>& z) {
    return std::complex<double>(z.re, z.im);
  };
  const FeRailField field = [&](double x) {
    std::array<double, 4> out{};
    for (int l = 0; l < 4; ++l) {
      const double xi = x - x0 - L[l];
      const double F0 = statics.contact_force[l];
      const double B1 = c(GreenDerivative(r0, xi, 1)).real();
      out[0] += F0 * c(GreenDerivative(r0, xi, 0)).real();
      out[1] += F0 * B1;
      out[2] += -p.v * F0 * B1;
      out[3] += -p.v * F0 * c(GreenDerivative(r0, xi, 2)).real();
      for (std::size_t k = 0; k < exact.terms.size(); ++k) {
        const ModalTerm& t = exact.terms[k];
        const std::complex<double> a = t.amplitude * t.contact_force[l];
        const std::complex<double> b0 = c(GreenDerivative(roots[k], xi, 0));
        const std::complex<double> b1 = c(GreenDerivative(roots[k], xi, 1));
        const std::complex<double> b2 = c(GreenDerivative(roots[k], xi, 2));
        out[0] += (a * b0).real();
        out[1] += (a * b1).real();
        out[2] += (a * (t.w * b0 - p.v * b1)).real();
        out[3] += (a * (t.w * b1 - p.v * b2)).real();
      }
    }
    return out;
  };
  FeOptions o;
  o.max_frequency = 300.0;
  o.sample_rate = rate;
  o.period_error = 1e-4;
  // The initial field is interpolated by the mesh; 20 elements per
  // wavelength keep that below 0.2 % of the response at t = 0.
  o.elements_per_wavelength = 20.0;
  FeEngine engine(p,
                  ContinuousSupport(p),
                  PlanFeDiscretisation(p, ContinuousSupport(p), o));
  const VehicleVector<double> q0 = exact.coordinates[0];
  const FreeState s0 = EvaluateFreeState(statics, exact.terms, 0.0);
  engine.Start(x0, q0, s0.dq, field, Zero);
  const int substeps = engine.plan().substeps;
  double worst_force = 0.0, scale_force = 0.0, worst_q = 0.0, scale_q = 0.0;
  for (std::size_t n = 0; n < exact.time.size(); ++n) {
    if (n > 0)
      for (int k = 0; k < substeps; ++k) engine.Step(Zero);
    for (int i = 0; i < 4; ++i) {
      const double d = exact.contact_force[n][i] - statics.contact_force[i];
      scale_force = std::max(scale_force, std::abs(d));
      worst_force = std::max(
          worst_force,
          std::abs(engine.contact_force()[i] - exact.contact_force[n][i]));
    }
    const double dz = exact.coordinates[n](kCarbodyZ) - statics.carbody_z0;
    scale_q = std::max(scale_q, std::abs(dz));
    worst_q = std::max(worst_q,
                       std::abs(engine.coordinates()(kCarbodyZ) -
                                exact.coordinates[n](kCarbodyZ)));
  }
  EXPECT_LT(worst_force, 0.01 * scale_force);
  EXPECT_LT(worst_q, 0.01 * scale_q);
  RecordProperty("force_error", std::to_string(worst_force / scale_force));
  RecordProperty("carbody_error", std::to_string(worst_q / scale_q));
}

// Item 7a: discrete supports every a = 0.6 m on smooth track: the wheel
// force has a line at v / a = 83.3 Hz (and the continuous support none).
TEST(FeEngine, DiscreteSupportsShowTheSleeperPassingFrequency) {
  const Parameters<double> p = Manchester();
  FeOptions o;
  o.sample_rate = 1000.0;
  o.samples = 1200;
  o.lead_in = 0.5;
  o.max_frequency = 400.0;
  const double f = p.v / 0.6;
  const auto line = [&](const std::vector<double>& x, double fr) {
    std::complex<double> sum = 0.0;
    for (std::size_t n = 0; n < x.size(); ++n)
      sum += x[n] * std::exp(std::complex<double>(
                        0, -2 * M_PI * fr * n / o.sample_rate));
    return 2.0 * std::abs(sum) / x.size();
  };
  const FeRecord discrete = SimulateFe(p, DiscreteSupport(), Zero, 40.0, o);
  const FeRecord continuous =
      SimulateFe(p, ContinuousSupport(p), Zero, 40.0, o);
  for (int i = 0; i < 4; ++i) {
    const double at = line(discrete.dynamic_force[i], f);
    const double off = std::max(line(discrete.dynamic_force[i], 0.73 * f),
                                line(discrete.dynamic_force[i], 1.41 * f));
    EXPECT_GT(at, 10.0) << "wheel " << i + 1;  // [N]
    EXPECT_GT(at, 20.0 * off) << "wheel " << i + 1;
    EXPECT_LT(line(continuous.dynamic_force[i], f), 0.01 * at);
    if (i == 0) RecordProperty("sleeper_line_N", std::to_string(at));
  }
}

// Item 7b: a deep short dip with the nonlinear Hertz law: intervals of
// F = 0 (loss of contact), never a negative force.
TEST(FeEngine, HertzContactLosesContactInADeepDipAndNeverPulls) {
  const Parameters<double> p = Manchester();
  FeOptions o;
  o.sample_rate = 4096.0;
  o.samples = 2048;
  o.lead_in = 0.3;
  o.max_frequency = 1500.0;
  o.anti_aliasing = false;
  o.irregularity_oversampling = 0;
  o.contact = FeContactLaw::kHertz;
  const double x0 = 0.0;
  const auto dip = [](double x) {
    const double c = 25.0, length = 0.5, depth = 2e-3;
    return std::abs(x - c) < length / 2
               ? depth * (1 + std::cos(2 * M_PI * (x - c) / length)) / 2
               : 0.0;
  };
  const FeRecord rec = SimulateFe(p, ContinuousSupport(p), dip, x0, o);
  EXPECT_GE(rec.min_contact_force, 0.0);
  EXPECT_GT(rec.contact_loss_steps, 50);
  EXPECT_EQ(rec.newton_failures, 0);
  int zero_samples = 0;
  for (int i = 0; i < 4; ++i) {
    for (double f : rec.contact_force[i]) {
      EXPECT_GE(f, 0.0);
      zero_samples += f == 0.0;
    }
  }
  EXPECT_GT(zero_samples, 20);
  RecordProperty("loss_steps", std::to_string(rec.contact_loss_steps));
  // The linear law in the same dip pulls the wheel (negative force).
  o.contact = FeContactLaw::kLinear;
  EXPECT_LT(SimulateFe(p, ContinuousSupport(p), dip, x0, o).min_contact_force,
            0.0);
}

// Absorbing ends: a window with twice the margin and absorbers gives the
// same wheel forces after an impulsive input (a dip), so nothing comes back
// from the ends.
TEST(FeEngine, NoReflectionsFromTheWindowEndsReachTheVehicle) {
  const Parameters<double> p = Manchester();
  FeOptions o;
  o.sample_rate = 2048.0;
  o.samples = 2048;
  o.lead_in = 0.1;
  o.max_frequency = 800.0;
  const auto dip = [](double x) {
    return std::abs(x - 10.0) < 0.15
               ? 3e-4 * (1 + std::cos(2 * M_PI * (x - 10.0) / 0.3)) / 2
               : 0.0;
  };
  const FeRecord base = SimulateFe(p, ContinuousSupport(p), dip, 0.0, o);
  o.margin = 2 * base.discretisation.margin;
  o.absorber_length = 2 * base.discretisation.absorber_length;
  const FeRecord longer = SimulateFe(p, ContinuousSupport(p), dip, 0.0, o);
  double peak = 0.0, diff = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (std::size_t n = 0; n < o.samples; ++n) {
      peak = std::max(peak, std::abs(base.dynamic_force[i][n]));
      diff = std::max(
          diff,
          std::abs(base.dynamic_force[i][n] - longer.dynamic_force[i][n]));
    }
  }
  EXPECT_LT(diff, 1e-3 * peak);
  RecordProperty("relative_difference", std::to_string(diff / peak));
}

}  // namespace fe_engine_test
}  // namespace railid
