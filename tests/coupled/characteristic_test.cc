// SPDX-License-Identifier: MIT
// The characteristic functions of the coupled vehicle-track system (paper
// sec. 4, eq. 20) against references they did not produce: the rigid-track
// eigenvalues of the vehicle, each other (coupled 14 x 14 block vs the
// paper's corrected 6 x 6 C(w)), central differences, the moving mass of the
// root-finding notes (sec. 6.3) and the printed eq. (20) (errata 4-7, eta).
#include "railid/coupled/characteristic.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "railid/io/params_json.h"
#include "railid/track/green_function.h"
#include "railid/vehicle/vehicle_modes.h"

namespace railid {
namespace characteristic_test {

using Cx = std::complex<double>;
constexpr double kTwoPi = 6.283185307179586;

// The four data sets and a deliberately unsymmetric vehicle (every entry
// distinct, air drag, contact damping kH > 0, 70 m/s), so that no error can
// hide behind l1 = l2, L1 - L2 = L3 - L4, h a = 0 or kH = 0.
const char* const kParameterSets[] = {"manchester_ballasted.json",
                                      "manchester_slab.json",
                                      "ave_s103_ballasted.json",
                                      "shinkansen_s300_ballasted.json",
                                      "unsymmetric"};

Parameters<double> Load(const std::string& name) {
  if (name != "unsymmetric") {
    return LoadParametersFile(RAILID_SOURCE_DIR "/datasets/params/" + name);
  }
  Parameters<double> p = Load(kParameterSets[0]);
  p.vehicle.l = {1.1, 1.4, 1.3, 1.2, 9.2, 8.7};
  p.vehicle.h = {0.3, -0.2, 1.6};
  p.vehicle.m = {1800, 1750, 1820, 1790};
  p.vehicle.M = {2600, 2900, 33000};
  p.vehicle.Theta = {1500, 1600, 2.1e6};
  p.vehicle.s = {2.3e6, 2.5e6, 2.2e6, 2.6e6, 0.8e6, 0.9e6};
  p.vehicle.k = {7e3, 9e3, 8e3, 8.5e3, 3.5e4, 4.5e4};
  p.vehicle.a = {0.4, 0.3, 2.0};
  p.contact = {2.3e9, 1.5e3};
  p.v = 70.0;
  return p;
}

/// The track of the root-finding notes, sec. 6.3 (SI): EI = 6.42e6,
/// rhoA = 60.3, s = 1e8, k = 5e4.
TrackParameters<double> NotesTrack() {
  TrackParameters<double> t;
  t.rho = 60.3;
  t.A = 1.0;
  t.I = 1.0;
  t.E = 6.42e6;
  t.s = 1e8;
  t.k = 5e4;
  return t;
}

/// s and EI times `scale` (beta = (s/4EI)^(1/4) unchanged, the track
/// stiffness 2s/beta grows by `scale`); rhoA and k kept.
Parameters<double> StiffenTrack(Parameters<double> p, double scale) {
  p.track.s *= scale;
  p.track.E *= scale;
  return p;
}

struct NewtonResult {
  Cx w;
  bool converged = false;
};

/// Newton w <- w - 1/(D'/D) on D(w) / prod (w - z) over the `deflate` zeros
/// closer than 5 % of |w| (finds the partner of a close pair); converged
/// when the step is below 1e-14 |w|.
NewtonResult Newton(const AnalyticFunction& f,
                    Cx w,
                    const std::vector<Cx>& deflate = {}) {
  for (int iteration = 0; iteration < 200; ++iteration) {
    const AnalyticSample s = f(w);
    if (!s.ok) break;
    Cx d = s.log_derivative;
    for (const Cx& z : deflate) {
      if (std::abs(w - z) < 0.05 * std::abs(z) && w != z) d -= 1.0 / (w - z);
    }
    const Cx step = 1.0 / d;
    w -= step;
    if (std::abs(step) <= 1e-14 * std::abs(w)) return {w, true};
  }
  return {w, false};
}

AnalyticFunction Coupled(const CoupledModel& model) {
  return [&model](Cx w) { return EvaluateCoupled(model, w); };
}
AnalyticFunction Paper(const CoupledModel& model) {
  return [&model](Cx w) { return EvaluatePaper6x6(model, w); };
}

std::vector<Cx> RigidEigenvalues(const Parameters<double>& p) {
  const DirectVehicle<double> v = AssembleDirectVehicle(p);
  const VehicleMatrix<double> EtE = v.E.transpose() * v.E;
  return StateSpaceEigenvalues(
      v.M, v.C + p.contact.kH * EtE, v.K + p.contact.sH * EtE);
}

/// The coupled zeros of the ten upper-half-plane modes, by homotopy from the
/// rigid-track limit: s and EI scaled by 1e6 -> 1 in `steps` geometric
/// steps, Newton (secant predictor, deflation of the modes already tracked)
/// at each step. Ordered as RigidTrackModes(p).
struct TrackedMode {
  VehicleMode rigid;
  Cx zero;
};
std::vector<TrackedMode> CoupledZerosByHomotopy(const Parameters<double>& p,
                                                int steps = 30) {
  std::vector<TrackedMode> modes;
  for (const VehicleMode& m : RigidTrackModes(p))
    modes.push_back({m, m.lambda});
  std::vector<Cx> previous(modes.size());
  for (size_t i = 0; i < modes.size(); ++i) previous[i] = modes[i].zero;
  for (int k = 0; k <= steps; ++k) {
    const double scale = std::pow(1e6, 1.0 - double(k) / steps);
    const CoupledModel model = BuildCoupledModel(StiffenTrack(p, scale));
    std::vector<Cx> found;
    for (size_t i = 0; i < modes.size(); ++i) {
      const Cx start =
          k < 2 ? modes[i].zero : 2.0 * modes[i].zero - previous[i];  // secant
      const NewtonResult r = Newton(Coupled(model), start, found);
      EXPECT_TRUE(r.converged) << "step " << k << " mode " << i;
      previous[i] = modes[i].zero;
      modes[i].zero = r.w;
      found.push_back(r.w);
    }
  }
  return modes;
}

double RelativeDistance(Cx a, Cx b) { return std::abs(a - b) / std::abs(b); }

double NearestRelative(Cx z, const std::vector<Cx>& set) {
  double nearest = 1.0;
  for (const Cx& c : set) nearest = std::min(nearest, RelativeDistance(z, c));
  return nearest;
}

/// a - b for two logarithms, the phase difference wrapped into [-pi, pi].
Cx LogDifference(Cx a, Cx b) {
  return {a.real() - b.real(), std::remainder(a.imag() - b.imag(), kTwoPi)};
}

/// (log D(w + step) - log D(w - step)) / (2 step).
Cx CentralDifference(const AnalyticFunction& f, Cx w, Cx step) {
  return LogDifference(f(w + step).log_value, f(w - step).log_value) /
         (2.0 * step);
}

/// Winding number of D on the circle |w - center| = radius (zeros minus
/// poles inside), from 512 samples with phase steps below 0.8 rad.
double Winding(const AnalyticFunction& f, Cx center, double radius) {
  constexpr int kSamples = 512;
  double total = 0.0, previous = 0.0;
  for (int k = 0; k <= kSamples; ++k) {
    const AnalyticSample s =
        f(center + std::polar(radius, kTwoPi * k / kSamples));
    EXPECT_TRUE(s.ok);
    if (k > 0) {
      const double step = std::remainder(s.log_value.imag() - previous, kTwoPi);
      EXPECT_LT(std::abs(step), 0.8);
      total += step;
    }
    previous = s.log_value.imag();
  }
  return total / kTwoPi;
}

// --- Consistency of the implementation. -----------------------------------

TEST(Characteristic, CoupledSchurPathEqualsLuOfFullBlock) {
  // EvaluateCoupled pivots first on E^T and factorises a 10 x 10 Schur
  // complement; Eigen's partial-pivoting LU of the whole 14 x 14 block must
  // give the same log det and tr(A^-1 A').
  const CoupledModel model = BuildCoupledModel(Load(kParameterSets[0]));
  for (const Cx w : {Cx(-20, 285),
                     Cx(-1, 6.7),
                     Cx(10, 1000),
                     Cx(-100, -50),
                     Cx(300, 4000),
                     Cx(-5, 0.1),
                     Cx(-150, 2000)}) {
    CoupledMatrix A, dA;
    ASSERT_TRUE(CoupledBlockMatrix(model, w, &A, &dA)) << w;
    const Eigen::PartialPivLU<CoupledMatrix> lu(A);
    const Cx log_det = std::log(lu.determinant());
    const Cx trace = lu.solve(dA).trace();
    const AnalyticSample s = EvaluateCoupled(model, w);
    ASSERT_TRUE(s.ok) << w;
    const Cx difference = LogDifference(s.log_value, log_det);
    EXPECT_LT(std::abs(difference), 1e-12 * (1 + std::abs(log_det))) << w;
    EXPECT_LE(std::abs(s.log_derivative - trace), 1e-11 * std::abs(trace)) << w;
  }
}

TEST(Characteristic, ReceptanceEqualsLibraryGreenFunction) {
  // The exponential-product receptance against the library's
  // ReceptanceMatrix (double), including the diagonal B(0+).
  const Parameters<double> p = Load(kParameterSets[0]);
  const CoupledModel model = BuildCoupledModel(p);
  for (const Cx w : {Cx(-20, 285), Cx(3, -40), Cx(-100, 1500)}) {
    ReceptanceMatrix4 G, dG;
    ASSERT_TRUE(TrackReceptance(model, w, &G, &dG));
    const TrackRoots<double> roots =
        SolveTrackRoots(p.track, p.v, Complex<double>(w.real(), w.imag()));
    const auto reference = ReceptanceMatrix(roots, model.L);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const Cx ref = ToStd(reference[i][j]);
        EXPECT_LE(std::abs(G(i, j) - ref), 1e-12 * std::abs(G(0, 0)))
            << w << " " << i << j;
      }
    }
  }
}

// (c) D'/D against central differences of log D.
TEST(Characteristic, LogDerivativeMatchesCentralDifferences) {
  double worst = 0.0;
  for (const char* name : kParameterSets) {
    const CoupledModel model = BuildCoupledModel(Load(name));
    const std::vector<std::pair<std::string, AnalyticFunction>> functions = {
        {"coupled", Coupled(model)},
        {"paper", Paper(model)},
        {"moving_mass", [&model](Cx w) {
           return EvaluateMovingMass(
               model.params.track, model.params.v, 1500.0, w);
         }}};
    for (const auto& [label, f] : functions) {
      for (const Cx w : {Cx(-15, 270),
                         Cx(-3, 7.5),
                         Cx(-30, 60),
                         Cx(50, 900),
                         Cx(-120, 1800),
                         Cx(2, -30)}) {
        const AnalyticSample s = f(w);
        ASSERT_TRUE(s.ok) << name << " " << label << " " << w;
        const double h = 1e-6 * std::abs(w);
        // Along the real and the imaginary direction (holomorphic: both f').
        for (const Cx step : {Cx(h, 0), Cx(0, h)}) {
          const Cx fd = CentralDifference(f, w, step);
          EXPECT_LE(std::abs(fd - s.log_derivative),
                    1e-6 * std::abs(s.log_derivative))
              << name << " " << label << " w = " << w << " step " << step
              << ": exact " << s.log_derivative << " fd " << fd;
          worst = std::max(
              worst,
              std::abs(fd - s.log_derivative) / std::abs(s.log_derivative));
        }
      }
    }
  }
  std::cout << "max relative error of D'/D against central differences: "
            << worst << "\n";
}

TEST(Characteristic, ContinuedSheetLeftOfSignSelectionAbscissa) {
  // Left of SignSelectionAbscissa the roots are labelled by continuation
  // (root_continuation.h): D must continue analytically across the abscissa
  // (no jump) and D'/D must still match central differences there.
  const CoupledModel model = BuildCoupledModel(Load(kParameterSets[0]));
  const TrackParameters<double> notes = NotesTrack();
  const double notes_abscissa = SignSelectionAbscissa(notes);  // -414.59
  struct Case {
    std::string label;
    AnalyticFunction f;
    double abscissa;
  } const cases[] = {
      {"coupled", Coupled(model), model.sign_abscissa},
      {"paper", Paper(model), model.sign_abscissa},
      {"moving_mass",
       [&](Cx w) { return EvaluateMovingMass(notes, 100.0, 1500.0, w); },
       notes_abscissa}};
  for (const Case& c : cases) {
    for (double im : {35.0, 300.0, 2000.0}) {
      const Cx at(c.abscissa, im);
      const double e = 1e-7 * std::abs(at);
      const AnalyticSample right = c.f(at + e), left = c.f(at - e);
      ASSERT_TRUE(right.ok && left.ok) << c.label << " " << at;
      // |log D(left) - log D(right)| ~ |D'/D| 2e, no jump.
      const Cx jump = LogDifference(left.log_value, right.log_value);
      EXPECT_LT(std::abs(jump),
                10.0 * e * std::abs(right.log_derivative) + 1e-12)
          << c.label << " at " << at;
      EXPECT_LT(std::abs(left.log_derivative - right.log_derivative),
                1e-5 * std::abs(right.log_derivative))
          << c.label << " at " << at;
      // Central differences well left of the abscissa.
      const Cx w = at - 0.5 * std::abs(c.abscissa);
      const AnalyticSample s = c.f(w);
      ASSERT_TRUE(s.ok) << c.label << " " << w;
      const Cx fd = CentralDifference(c.f, w, 1e-6 * std::abs(w));
      EXPECT_LE(std::abs(fd - s.log_derivative),
                1e-6 * std::abs(s.log_derivative))
          << c.label << " at " << w;
    }
  }
}

// ---------------------------------------------------------------------------
// (a) Rigid-track limit: the zeros of D tend to the 20 state-space
// eigenvalues of the vehicle on its Hertz springs.

/// The largest relative distance between the 20 rigid-track eigenvalues and
/// the zeros of D found by Newton started at them (deflating the zeros of a
/// close pair already found, so that all 20 are distinct solutions).
double RigidTrackDeviation(const Parameters<double>& p, double scale) {
  const CoupledModel model = BuildCoupledModel(StiffenTrack(p, scale));
  const std::vector<Cx> rigid = RigidEigenvalues(p);
  EXPECT_EQ(rigid.size(), 20u);
  std::vector<Cx> found;
  double worst = 0.0;
  for (const Cx& lambda : rigid) {
    const NewtonResult r = Newton(Coupled(model), lambda, found);
    EXPECT_TRUE(r.converged) << lambda << " scale " << scale;
    worst = std::max(worst, RelativeDistance(r.w, lambda));
    found.push_back(r.w);
  }
  return worst;
}

TEST(Characteristic, RigidTrackLimitGivesVehicleEigenvalues) {
  for (const char* name : kParameterSets) {
    const Parameters<double> p = Load(name);
    // The contact spring in series with a track of stiffness ~ scale * 2s/beta
    // moves the wheelset modes by ~ sH beta / (4 s scale) (relative): 7e-6
    // at scale 1e6, so 1e-6 needs scale 1e8, and the deviation must fall
    // like 1/scale (the limit is approached, not just near).
    const double at_1e6 = RigidTrackDeviation(p, 1e6);
    const double at_1e8 = RigidTrackDeviation(p, 1e8);
    std::cout << name << ": max relative deviation " << at_1e6
              << " (scale 1e6), " << at_1e8 << " (scale 1e8)\n";
    EXPECT_LT(at_1e8, 1e-6) << name;
    EXPECT_LT(at_1e6, 2e-5) << name;
    EXPECT_NEAR(std::log10(at_1e6 / at_1e8), 2.0, 0.3) << name;  // ~ 1/scale
  }
}

// ---------------------------------------------------------------------------
// (b) The coupled block system and the paper's 6 x 6 C(w) have the same
// zeros (this proves errata 4-7 of docs/paper-errata.md).

TEST(Characteristic, PaperAndCoupledHaveSameZeros) {
  for (const char* name : kParameterSets) {
    const Parameters<double> p = Load(name);
    const CoupledModel model = BuildCoupledModel(p);
    const std::vector<TrackedMode> modes = CoupledZerosByHomotopy(p);
    ASSERT_EQ(modes.size(), 10u);
    std::vector<Cx> coupled;
    for (const TrackedMode& m : modes) coupled.push_back(m.zero);
    // Close pairs (bogie pitch of the two bogies, wheelset pairs) are
    // resolved by deflation, or form a double zero within rounding: around
    // every cluster both functions wind exactly as often as it has members.
    for (size_t i = 0; i < coupled.size(); ++i) {
      const double radius = 1e-5 * std::abs(coupled[i]);
      int members = 0;
      for (const Cx& c : coupled) {
        const double distance = std::abs(c - coupled[i]);
        members += distance < radius;
        EXPECT_TRUE(distance < 0.5 * radius || distance > 2.0 * radius);
      }
      EXPECT_NEAR(Winding(Coupled(model), coupled[i], radius), members, 1e-9)
          << name << " mode " << i;
      EXPECT_NEAR(Winding(Paper(model), coupled[i], radius), members, 1e-9)
          << name << " mode " << i;
    }
    // Newton on the paper function from the coupled zeros (exactly, and from
    // a start 1e-4 away, deflating paper zeros already found) must land on
    // the coupled zeros.
    std::vector<Cx> paper_zeros;
    double worst = 0.0, worst_ratio = -1e300;
    for (size_t i = 0; i < coupled.size(); ++i) {
      const Cx z = coupled[i];
      const NewtonResult stay = Newton(Paper(model), z);
      ASSERT_TRUE(stay.converged) << name << " " << i;
      EXPECT_LT(RelativeDistance(stay.w, z), 1e-9) << name << " " << i;
      const Cx start = z * (1.0 + 1e-4 * std::polar(1.0, 0.7));
      const NewtonResult moved = Newton(Paper(model), start, paper_zeros);
      ASSERT_TRUE(moved.converged) << name << " " << i;
      const double nearest = NearestRelative(moved.w, coupled);
      EXPECT_LT(nearest, 1e-9)
          << name << " " << i << ": paper zero " << moved.w;
      worst = std::max({worst, nearest, RelativeDistance(stay.w, z)});
      paper_zeros.push_back(moved.w);
      // |det C| at the zero is small against its size 1e-3 |z| away.
      const AnalyticSample at = EvaluatePaper6x6(model, z);
      const AnalyticSample near = EvaluatePaper6x6(model, z * (1.0 + 1e-3));
      ASSERT_TRUE(at.ok && near.ok);
      EXPECT_LT(at.log_value.real() - near.log_value.real(), std::log(1e-8))
          << name << " " << i;
      worst_ratio =
          std::max(worst_ratio, at.log_value.real() - near.log_value.real());
    }
    std::cout << name << ": paper vs coupled zeros, max relative distance "
              << worst << ", max |C(z)|/|C(z(1+1e-3))| "
              << std::exp(worst_ratio) << "\n";
    // The paper zeros found from the displaced starts are the same set.
    for (const Cx& c : coupled) {
      EXPECT_LT(NearestRelative(c, paper_zeros), 1e-9) << name << " " << c;
    }
  }
}

// ---------------------------------------------------------------------------
// The printed eq. (20) and the printed eta of sec. 3 do not have these zeros:
// each correction of docs/paper-errata.md is needed on its own.

enum class Printed {
  kNone,          // the corrected eq. (20)
  kZetaSum1To4,   // erratum 4: zeta_i eliminated with sum over j = 1..4 only
  kDeltaIJ,       // erratum 5: delta_ij / (sH + kH w) instead of delta_il
  kMinusMj,       // erratum 6: m_lj - m_j instead of m_lj - m_l delta_lj
  kColumnFactor,  // erratum 7: (1 - delta_5j - delta_6j) on the whole sum
  kEtaWithXi,     // sec. 3: eta_l = w^2 (sum_j m_lj xi_j - m_l xi_l)
};

/// det C(w) of eq. (20) with one printed form restored (no derivative).
Cx PaperDeterminantVariant(const CoupledModel& model, Cx w, Printed variant) {
  ReceptanceMatrix4 G, dG;
  EXPECT_TRUE(TrackReceptance(model, w, &G, &dG));
  const auto& veh = model.params.vehicle;
  const Eigen::Matrix<double, 6, 6>& m = model.paper_mass;
  const Cx w2 = w * w;
  const Cx h = model.params.contact.sH + model.params.contact.kH * w;
  Cx a[6];
  for (int i = 0; i < 6; ++i) a[i] = w2 / (veh.s[i] + veh.k[i] * w);
  // zeta_l = sum_j Z_lj xi_j.
  auto zeta = [&](int l, int j) {
    if (variant == Printed::kZetaSum1To4 && j >= 4) return Cx(0.0);
    return (l == j ? 1.0 : 0.0) - a[l] * m(l, j);
  };
  // Rows 1..4: zeta_i - sum_l (delta_il / h + B_il) eta_l = 0 (eq. 19).
  Eigen::Matrix<Cx, 6, 6> C;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      C(i, j) = i < 4 ? zeta(i, j) : (i == j ? 1.0 : 0.0) - a[i] * m(i, j);
    }
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (variant == Printed::kColumnFactor && j >= 4) continue;
      Cx sum(0.0);
      for (int l = 0; l < 4; ++l) {
        const double delta = variant == Printed::kDeltaIJ ? (i == j) : (i == l);
        // eta_l / w^2 = sum_j (m_lj - m_l zeta_lj) xi_j.
        Cx N = m(l, j) - veh.m[l] * zeta(l, j);
        if (variant == Printed::kMinusMj)
          N = m(l, j) - (j < 4 ? veh.m[j] : 0.0) +
              w2 * veh.m[l] * m(l, j) / (veh.s[l] + veh.k[l] * w);
        if (variant == Printed::kEtaWithXi)
          N = m(l, j) - (l == j ? veh.m[l] : 0.0);
        sum += (delta / h + G(i, l)) * N;
      }
      C(i, j) -= w2 * sum;
    }
  }
  for (int r = 4; r < 6; ++r) {
    C(r, 2 * (r - 4)) -= 0.5;
    C(r, 2 * (r - 4) + 1) -= 0.5;
  }
  return Eigen::PartialPivLU<Eigen::Matrix<Cx, 6, 6>>(C).determinant();
}

TEST(Characteristic, PrintedEquation20MissesTheZeros) {
  const Parameters<double> p = Load("manchester_ballasted.json");
  const CoupledModel model = BuildCoupledModel(p);
  const std::vector<TrackedMode> modes = CoupledZerosByHomotopy(p);
  // |det C(z)| / |det C(z (1 + 1e-3))|: ~1e-13 at a zero; a zero moved by
  // more than ~1e-6 |z| gives a ratio above 1e-3.
  auto ratio = [&](Cx z, Printed v) {
    return std::abs(PaperDeterminantVariant(model, z, v)) /
           std::abs(PaperDeterminantVariant(model, z * (1.0 + 1e-3), v));
  };
  for (const TrackedMode& m : modes) {
    EXPECT_LT(ratio(m.zero, Printed::kNone), 1e-8) << m.rigid.name;
  }
  for (int variant = 1; variant <= 5; ++variant) {  // all printed forms
    double largest = 0.0;
    for (const TrackedMode& m : modes) {
      largest = std::max(largest, ratio(m.zero, static_cast<Printed>(variant)));
    }
    EXPECT_GT(largest, 1e-2) << "variant " << variant;
  }
}

// ---------------------------------------------------------------------------
// (d) A single mass in permanent contact (root-finding notes sec. 6.3):
// D(w) = 1 + M w^2 B(0+, w), EI = 6.42e6, rhoA = 60.3, s = 1e8, k = 5e4.

TEST(Characteristic, MovingMassZerosMatchNotes) {
  const TrackParameters<double> track = NotesTrack();
  struct Case {
    double v;
    Cx zero;
  };
  for (const Case& c :
       {Case{0.0, Cx(-17.313172, 301.454514)},
        Case{100.0, Cx(-17.606975346, 300.698753919)},
        Case{1200.0, Cx(46.28368795, 498.89615294)}}) {  // > v_cr
    const AnalyticFunction f = [&](Cx w) {
      return EvaluateMovingMass(track, c.v, 1500.0, w);
    };
    for (const Cx zero : {c.zero, std::conj(c.zero)}) {
      for (double angle : {0.3, 2.0, 4.4}) {
        const Cx start = zero + 0.02 * std::abs(zero) * std::polar(1.0, angle);
        const NewtonResult r = Newton(f, start);
        ASSERT_TRUE(r.converged) << "v = " << c.v << " start " << start;
        EXPECT_LT(RelativeDistance(r.w, zero), 1e-6)
            << "v = " << c.v << ": " << r.w << " vs " << zero;
        EXPECT_LT(std::exp(f(r.w).log_value.real()), 1e-12);
      }
    }
  }
}

TEST(Characteristic, MovingMassOtherPolynomialRootsAreOnOtherSheets) {
  // v = 0: D = 0 implies 64 EI (s + k w + rhoA w^2)^3 = M^4 w^8, whose eight
  // roots include the two zeros; the other six are not zeros on the
  // physical sheet (|D| of order 1 there).
  const TrackParameters<double> track = NotesTrack();
  const double EI = 6.42e6, rhoA = 60.3, s = 1e8, k = 5e4, M = 1500;
  auto polynomial = [&](Cx w) {
    const Cx r = s + k * w + rhoA * w * w;
    return (64.0 * EI * r * r * r - std::pow(M, 4) * std::pow(w, 8)) /
           (64.0 * EI * std::norm(r) * std::abs(r));
  };
  for (const Cx w : {Cx(-17.313172, 301.454514), Cx(-17.313172, -301.454514)}) {
    EXPECT_LT(std::abs(polynomial(w)), 1e-5) << w;
    EXPECT_LT(EvaluateMovingMass(track, 0.0, M, w).log_value.real(), -11.0);
  }
  for (const Cx root : {Cx(-213.433819, 204.743137),
                        Cx(-296.731085, 0.0),
                        Cx(212.450434, 240.320070),
                        Cx(333.324199, 0.0)}) {
    for (const Cx w : {root, std::conj(root)}) {
      EXPECT_LT(std::abs(polynomial(w)), 1e-5) << w;  // a polynomial root
      const AnalyticSample d = EvaluateMovingMass(track, 0.0, M, w);
      ASSERT_TRUE(d.ok) << w;
      const double size = std::exp(d.log_value.real());  // |D|
      EXPECT_GT(size, 0.5) << w;
      EXPECT_LT(size, 5.0) << w;
    }
  }
}

// ---------------------------------------------------------------------------
// (e) Physical check: the Manchester coach on ballasted track at 50 m/s.

TEST(Characteristic, ManchesterBallastedSpectrumIsStableAndPhysical) {
  const Parameters<double> p = Load("manchester_ballasted.json");
  const std::vector<TrackedMode> modes = CoupledZerosByHomotopy(p);
  std::ostringstream table;
  table << "Manchester coach, ballasted track, v = " << p.v
        << " m/s: zeros of D(w)\nmode (rigid)       Re w [1/s]   Im w [1/s]"
        << "   Im w/2pi    |w|/2pi  -Re w/|w|\n";
  for (const TrackedMode& m : modes) {
    table << std::left << std::setw(16) << m.rigid.name << std::right
          << std::fixed << std::setprecision(6) << std::setw(13)
          << m.zero.real() << std::setw(13) << m.zero.imag()
          << std::setprecision(4) << std::setw(11) << m.zero.imag() / kTwoPi
          << std::setw(11) << std::abs(m.zero) / kTwoPi << std::setw(11)
          << -m.zero.real() / std::abs(m.zero) << "\n";
    EXPECT_LT(m.zero.real(), 0.0) << m.rigid.name;  // stable
    EXPECT_GT(m.zero.imag(), 0.0) << m.rigid.name;
  }
  std::cout << table.str();
  // Carbody bounce and pitch sit far below the track resonances: within 2 %
  // of the rigid-track values (1.08 Hz and 1.31 Hz).
  int checked = 0;
  for (const TrackedMode& m : modes) {
    if (m.rigid.name != "carbody_bounce" && m.rigid.name != "carbody_pitch") {
      continue;
    }
    const double expected = m.rigid.name == "carbody_bounce" ? 1.08 : 1.31;
    EXPECT_NEAR(m.rigid.natural_frequency_hz, expected, 0.005) << m.rigid.name;
    EXPECT_NEAR(std::abs(m.zero) / kTwoPi,
                m.rigid.natural_frequency_hz,
                0.02 * m.rigid.natural_frequency_hz)
        << m.rigid.name;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

}  // namespace characteristic_test
}  // namespace railid
