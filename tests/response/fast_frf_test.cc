// SPDX-License-Identifier: MIT
// The fast contact-force evaluator (response/fast_frf.h) against the 14 x 14
// block solve of ContactForceMatrix (response/frf.h): sweeps up, down and in
// random order for every parameter file, an unsymmetric vehicle with contact
// damping, standing and slow vehicles; the modal vehicle form against direct
// solves and its fallback; invalid track roots; the single-input transfers;
// concurrent use of one evaluator.
#include "railid/response/fast_frf.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "railid/core/check.h"
#include "railid/io/params_json.h"
#include "railid/response/frf.h"
#include "railid/track/green_function.h"
#include "railid/vehicle/vehicle_modes.h"
#include "testing/test_util.h"

namespace railid {
namespace fast_frf_test {

using Cx = std::complex<double>;

/// Max-norm relative agreement with ContactForceMatrix.
constexpr double kAgreementTolerance = 1e-10;
/// Modal S(w) against the direct solves (relative, rounding only).
constexpr double kModalTolerance = 1e-11;
/// H(0) = 0 for the statically determinate vehicle: both evaluations return
/// rounding noise of the primary stiffness there (~eps s_1 ~ 1e-9 N/m), so
/// errors are measured against max(|H|_max, kForceFloor) [N/m]; |H| exceeds
/// 1e5 N/m above 2 Hz for every bundled vehicle.
constexpr double kForceFloor = 1e3;
constexpr int kSweepIntervals = 1000;
constexpr double kTopHz = 2048.0;

double Error(const Eigen::Matrix4cd& H, const Eigen::Matrix4cd& reference) {
  return (H - reference).cwiseAbs().maxCoeff() /
         std::max(reference.cwiseAbs().maxCoeff(), kForceFloor);
}

std::vector<double> Grid(double top_hz, int intervals) {
  std::vector<double> f(intervals + 1);
  for (int n = 0; n <= intervals; ++n) f[n] = top_hz * n / intervals;
  return f;
}

/// Every parameter file in datasets/params, sorted.
std::vector<std::string> AllParameterFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(
           RAILID_SOURCE_DIR "/datasets/params")) {
    if (entry.path().extension() == ".json") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

CoupledModel Manchester() {
  return BuildCoupledModel(LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json"));
}

struct SweepStats {
  double worst = 0.0;           ///< Error over all points
  double worst_positive = 0.0;  ///< over f > 0 (the floor inactive there)
  FastFrfWorkspace workspace;
};

/// Evaluates `order` (indices into f) as one sweep and compares each point
/// with the reference.
SweepStats CompareSweep(const ContactForceEvaluator& evaluator,
                        const std::vector<double>& f,
                        const std::vector<Eigen::Matrix4cd>& reference,
                        const std::vector<int>& order,
                        const std::string& label) {
  std::vector<double> frequencies;
  for (int n : order) frequencies.push_back(f[n]);
  SweepStats stats;
  std::vector<Eigen::Matrix4cd> H;
  EXPECT_TRUE(evaluator.EvaluateSweep(frequencies, &H, &stats.workspace))
      << label;
  for (size_t m = 0; m < order.size(); ++m) {
    const double error = Error(H[m], reference[order[m]]);
    EXPECT_LE(error, kAgreementTolerance)
        << label << " at " << frequencies[m] << " Hz";
    stats.worst = std::max(stats.worst, error);
    if (frequencies[m] > 0.0) {
      stats.worst_positive = std::max(stats.worst_positive, error);
    }
  }
  return stats;
}

/// Up, down and shuffled sweeps of kSweepIntervals + 1 points over
/// [0, kTopHz]; warm starts must carry the sorted sweeps.
void CheckAllOrders(const CoupledModel& model, const std::string& label) {
  // On w = i Omega the reference labels the roots by sign iff the track is
  // damped (Re w = 0 > sign_abscissa), as the evaluator does.
  EXPECT_LT(model.sign_abscissa, 0.0) << label;
  const ContactForceEvaluator evaluator(model);
  EXPECT_EQ(evaluator.method(), VehicleMethod::kModal) << label;
  const std::vector<double> f = Grid(kTopHz, kSweepIntervals);
  std::vector<Eigen::Matrix4cd> reference;
  for (double x : f) reference.push_back(ContactForceMatrix(model, x));
  std::vector<int> up(f.size());
  for (size_t n = 0; n < f.size(); ++n) up[n] = static_cast<int>(n);
  std::vector<int> down(up.rbegin(), up.rend());
  std::vector<int> shuffled = up;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(20240611));
  const long n = static_cast<long>(f.size());
  for (const auto& [name, order] : {std::pair{"up", up},
                                    std::pair{"down", down},
                                    std::pair{"shuffled", shuffled}}) {
    const SweepStats s =
        CompareSweep(evaluator, f, reference, order, label + " " + name);
    const FastFrfWorkspace& ws = s.workspace;
    EXPECT_EQ(ws.warm_points + ws.cold_points + ws.fallbacks, n);
    EXPECT_EQ(ws.failures, 0);
    if (order != shuffled) {
      EXPECT_GE(ws.warm_points, n - 2) << label << " " << name;
      // Hermite predictor: about one Newton step per root.
      EXPECT_LE(ws.newton_steps, 2 * 4 * ws.warm_points);
    } else {
      EXPECT_GT(ws.cold_points, n / 2) << label << " " << name;
    }
    std::printf(
        "%s %s: worst %.2e (f > 0: %.2e), warm %ld, cold %ld, fallbacks %ld, "
        "Newton steps/root %.2f\n",
        label.c_str(),
        name,
        s.worst,
        s.worst_positive,
        ws.warm_points,
        ws.cold_points,
        ws.fallbacks,
        ws.warm_points ? ws.newton_steps / (4.0 * ws.warm_points) : 0.0);
  }
}

TEST(ContactForceEvaluator, AgreesOnSweepsForEveryParameterFile) {
  const std::vector<std::string> files = AllParameterFiles();
  for (const std::string& bundled : testing::BundledParameterFiles()) {
    EXPECT_NE(std::find(files.begin(), files.end(), bundled), files.end());
  }
  for (const std::string& path : files) {
    CheckAllOrders(BuildCoupledModel(LoadParametersFile(path)), path);
  }
}

TEST(ContactForceEvaluator, AgreesForUnsymmetricVehicleWithContactDamping) {
  const Parameters<double> p = testing::UnsymmetricVehicle();
  ASSERT_GT(p.contact.kH, 0.0);
  CheckAllOrders(BuildCoupledModel(p), "unsymmetric");
}

TEST(ContactForceEvaluator, AgreesForStandingAndSlowVehicles) {
  for (double v : {0.0, 1e-3, 0.5, 5.0}) {
    Parameters<double> p = LoadParametersFile(
        RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
    p.v = v;
    CheckAllOrders(BuildCoupledModel(p), "v = " + std::to_string(v));
    p = testing::UnsymmetricVehicle();
    p.v = v;
    CheckAllOrders(BuildCoupledModel(p),
                   "unsymmetric v = " + std::to_string(v));
  }
}

TEST(ContactForceEvaluator, AgreesAroundCriticalSpeedOnLightlyDampedTrack) {
  // Roots pass close to Re lambda = 0 and to each other.
  Parameters<double> p = Manchester().params;
  p.track.k = 10.0;
  for (double ratio : {0.99, 1.0, 1.01, 3.0}) {
    p.v = ratio * Derive(p).v_cr;
    const CoupledModel model = BuildCoupledModel(p);
    const ContactForceEvaluator evaluator(model);
    const std::vector<double> f = Grid(kTopHz, 2000);
    FastFrfWorkspace workspace;
    std::vector<Eigen::Matrix4cd> H;
    ASSERT_TRUE(evaluator.EvaluateSweep(f, &H, &workspace));
    for (size_t n = 0; n < f.size(); ++n) {
      EXPECT_LE(Error(H[n], ContactForceMatrix(model, f[n])),
                kAgreementTolerance)
          << "v / v_cr = " << ratio << " at " << f[n] << " Hz";
    }
    EXPECT_GT(workspace.warm_points, 0.95 * f.size()) << ratio;
  }
}

TEST(ContactForceEvaluator, AgreesAtLowFrequencyAndForCoincidentContacts) {
  // Fine steps where S(w) = O(w^2) cancels the primary stiffness.
  const CoupledModel model = Manchester();
  const ContactForceEvaluator evaluator(model);
  const std::vector<double> f = Grid(5.0, 500);
  std::vector<Eigen::Matrix4cd> H;
  ASSERT_TRUE(evaluator.EvaluateSweep(f, &H));
  for (size_t n = 0; n < f.size(); ++n) {
    EXPECT_LE(Error(H[n], ContactForceMatrix(model, f[n])), kAgreementTolerance)
        << f[n] << " Hz";
  }
  // All four contacts at x = 2 m (zero gaps), as in frf_test: the bogie
  // pitch has no stiffness, Kbb(0) is singular and f = 0 takes the block
  // solve.
  Parameters<double> p = model.params;
  p.vehicle.l = {1.0, -1.0, 1.0, -1.0, 2.0, -2.0};
  const CoupledModel coincident = BuildCoupledModel(p);
  const ContactForceEvaluator together(coincident);
  FastFrfWorkspace workspace;
  for (double x : Grid(kTopHz, 200)) {
    Eigen::Matrix4cd Hx;
    ASSERT_TRUE(together.Evaluate(x, &workspace, &Hx));
    EXPECT_LE(Error(Hx, ContactForceMatrix(coincident, x)), kAgreementTolerance)
        << x << " Hz";
  }
}

TEST(ContactForceEvaluator, NegativeFrequencyConjugatesAndNanFails) {
  const ContactForceEvaluator evaluator(Manchester());
  Eigen::Matrix4cd H, Hm;
  for (double f : {3.0, 45.0, 700.0}) {
    ASSERT_TRUE(evaluator.Evaluate(f, nullptr, &H));
    ASSERT_TRUE(evaluator.Evaluate(-f, nullptr, &Hm));
    EXPECT_LE(Error(Hm, H.conjugate()), kAgreementTolerance);
  }
  EXPECT_FALSE(evaluator.Evaluate(std::nan(""), nullptr, &H));
}

/// S(w) and W = E (Kv + h E^T E)^-1 E^T from the 10 x 10 vehicle directly.
Eigen::Matrix4cd DirectContactReceptance(const CoupledModel& model, Cx w) {
  const DirectVehicle<double>& veh = model.vehicle;
  const Cx h = model.params.contact.sH + model.params.contact.kH * w;
  const Eigen::Matrix<Cx, 10, 10> Kd =
      veh.M.cast<Cx>() * (w * w) + veh.C.cast<Cx>() * w + veh.K.cast<Cx>() +
      h * (veh.E.transpose() * veh.E).cast<Cx>();
  return veh.E.cast<Cx>() * Kd.fullPivLu().solve(veh.E.transpose().cast<Cx>());
}

TEST(ContactForceEvaluator, ModalFormMatchesDirectSolves) {
  for (const CoupledModel& model :
       {Manchester(), BuildCoupledModel(testing::UnsymmetricVehicle())}) {
    const ContactForceEvaluator evaluator(model);
    ASSERT_EQ(evaluator.method(), VehicleMethod::kModal);
    EXPECT_LE(evaluator.modal_check_error(), kModalTolerance);
    // Distinct poles: the identical bogies' pitch pairs of the Manchester
    // coach coincide (10 of 12), the unsymmetric vehicle has 12.
    EXPECT_EQ(
        evaluator.body_poles().size(),
        model.params.vehicle.l[0] == model.params.vehicle.l[2] ? 10u : 12u);
    for (const Cx& mu : evaluator.body_poles()) EXPECT_LT(mu.real(), 0.0);
    const Cx h0 = model.params.contact.sH;
    const double kH = model.params.contact.kH;
    // On and off the imaginary axis, up to the wheelset-on-contact range.
    for (const Cx w : {Cx(0.0, 0.0),
                       Cx(0.0, 3.0),
                       Cx(0.0, 45.0),
                       Cx(-2.0, 8.0),
                       Cx(5.0, -70.0),
                       Cx(0.0, 1100.0),
                       Cx(30.0, 2e4)}) {
      const Eigen::Matrix4cd S = evaluator.WheelsetDynamicStiffness(w);
      const Eigen::Matrix4cd D = evaluator.DirectWheelsetDynamicStiffness(w);
      const double scale =
          std::max(D.cwiseAbs().maxCoeff(),
                   (model.vehicle.M.topLeftCorner<4, 4>().cast<Cx>() * (w * w) +
                    model.vehicle.K.topLeftCorner<4, 4>().cast<Cx>())
                       .cwiseAbs()
                       .maxCoeff());
      EXPECT_LE((S - D).cwiseAbs().maxCoeff() / scale, kModalTolerance) << w;
      // W = (S + h I)^-1: the contact spring in series with the vehicle.
      const Cx h = h0 + kH * w;
      const Eigen::Matrix4cd W =
          (S + h * Eigen::Matrix4cd::Identity()).fullPivLu().inverse();
      const Eigen::Matrix4cd W10 = DirectContactReceptance(model, w);
      EXPECT_LE((W - W10).cwiseAbs().maxCoeff() / W10.cwiseAbs().maxCoeff(),
                kModalTolerance)
          << w;
    }
  }
}

/// Number of exactly real eigenvalues of the body on clamped wheelsets.
int RealBodyEigenvalues(const Parameters<double>& p) {
  const DirectVehicle<double> veh = AssembleDirectVehicle(p);
  int real = 0;
  for (const Cx& mu : StateSpaceEigenvalues(veh.M.bottomRightCorner<6, 6>(),
                                            veh.C.bottomRightCorner<6, 6>(),
                                            veh.K.bottomRightCorner<6, 6>())) {
    real += mu.imag() == 0.0;
  }
  return real;
}

TEST(ContactForceEvaluator, NearDefectiveBodyFallsBackToDirectSolve) {
  // Raise the secondary damping until the first body pair turns overdamped:
  // bisection to adjacent doubles lands on a (numerically) double real
  // eigenvalue with a single eigenvector.
  Parameters<double> p = Manchester().params;
  auto with_damping = [&](double k) {
    Parameters<double> q = p;
    q.vehicle.k[4] = q.vehicle.k[5] = k;
    return q;
  };
  double lo = p.vehicle.k[4], hi = 100.0 * lo;
  ASSERT_EQ(RealBodyEigenvalues(with_damping(lo)), 0);
  ASSERT_GT(RealBodyEigenvalues(with_damping(hi)), 0);
  for (int it = 0; it < 200 && std::nextafter(lo, hi) < hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (RealBodyEigenvalues(with_damping(mid)) == 0 ? lo : hi) = mid;
  }
  for (double k : {lo, hi}) {
    const CoupledModel model = BuildCoupledModel(with_damping(k));
    const ContactForceEvaluator evaluator(model);
    EXPECT_EQ(evaluator.method(), VehicleMethod::kDirect)
        << "k5 = " << k << ", modal error " << evaluator.modal_check_error();
    std::printf("k5 = %.17g: modal check error %.2e\n",
                k,
                evaluator.modal_check_error());
    FastFrfWorkspace workspace;
    for (double f : Grid(kTopHz, 100)) {
      Eigen::Matrix4cd H;
      ASSERT_TRUE(evaluator.Evaluate(f, &workspace, &H));
      EXPECT_LE(Error(H, ContactForceMatrix(model, f)), kAgreementTolerance)
          << f << " Hz";
    }
  }
  // The direct solve on request, for a well-conditioned vehicle.
  const CoupledModel model = Manchester();
  const ContactForceEvaluator direct(model, VehicleMethod::kDirect);
  EXPECT_EQ(direct.method(), VehicleMethod::kDirect);
  const std::vector<double> f = Grid(kTopHz, 200);
  std::vector<Eigen::Matrix4cd> H;
  ASSERT_TRUE(direct.EvaluateSweep(f, &H));
  for (size_t n = 0; n < f.size(); ++n) {
    EXPECT_LE(Error(H[n], ContactForceMatrix(model, f[n])),
              kAgreementTolerance);
  }
}

TEST(ContactForceEvaluator, UndampedTrackOnTheContinuousSpectrumFails) {
  // k = 0: the roots are purely imaginary where Omega = v kappa +-
  // sqrt((EI kappa^4 + s) / rhoA) for a real kappa, i.e. above ~135 Hz for
  // the Manchester track at 50 m/s; below it the roots are valid.
  Parameters<double> p = Manchester().params;
  p.track.k = 0.0;
  const CoupledModel model = BuildCoupledModel(p);
  const ContactForceEvaluator evaluator(model);
  ASSERT_FALSE(
      SolveTrackRoots(p.track, p.v, Complex<double>(0.0, 2e3 * M_PI)).valid);
  Eigen::Matrix4cd H;
  FastFrfWorkspace workspace;
  EXPECT_FALSE(evaluator.Evaluate(1000.0, &workspace, &H));
  EXPECT_EQ(workspace.failures, 1);
  // A sweep into the spectrum: valid points agree, the rest fail (NaN).
  const std::vector<double> f = Grid(300.0, 300);
  std::vector<Eigen::Matrix4cd> sweep;
  EXPECT_FALSE(evaluator.EvaluateSweep(f, &sweep));
  int valid = 0;
  for (size_t n = 0; n < f.size(); ++n) {
    const bool roots_valid =
        SolveTrackRoots(p.track, p.v, Complex<double>(0.0, 2 * M_PI * f[n]))
            .valid;
    EXPECT_EQ(sweep[n].allFinite(), roots_valid) << f[n] << " Hz";
    if (!sweep[n].allFinite()) {
      EXPECT_TRUE(sweep[n].array().isNaN().all());
      continue;
    }
    ++valid;
    EXPECT_LE(Error(sweep[n], ContactForceMatrix(model, f[n])),
              kAgreementTolerance)
        << f[n] << " Hz";
  }
  EXPECT_GT(valid, 100);
  EXPECT_LT(valid, 200);
}

TEST(ContactForceEvaluator, SingleInputTransfersMatchFrequencyResponse) {
  for (const CoupledModel& model :
       {Manchester(), BuildCoupledModel(testing::UnsymmetricVehicle())}) {
    const ContactForceEvaluator evaluator(model);
    std::vector<double> f = Grid(kTopHz, 400);
    f[0] = 0.25;  // ComputeFrequencyResponse needs f > 0
    std::vector<Eigen::Vector4cd> Hi;
    std::vector<Eigen::Matrix4cd> H;
    ASSERT_TRUE(evaluator.EvaluateSingleInputSweep(f, &Hi));
    ASSERT_TRUE(evaluator.EvaluateSweep(f, &H));
    for (size_t n = 0; n < f.size(); ++n) {
      const FrequencyResponse r = ComputeFrequencyResponse(model, f[n]);
      ASSERT_TRUE(r.ok);
      const double kappa = 2 * M_PI * f[n] / model.params.v;
      Eigen::Vector4cd reference, e;
      for (int i = 0; i < 4; ++i) {
        reference(i) = r.contact_force[i];
        e(i) = std::exp(Cx(0.0, kappa * model.L[i]));
      }
      const double scale = std::max(reference.cwiseAbs().maxCoeff(), 1.0);
      EXPECT_LE((Hi[n] - reference).cwiseAbs().maxCoeff() / scale,
                kAgreementTolerance)
          << f[n] << " Hz";
      EXPECT_LE((Hi[n] - H[n] * e).cwiseAbs().maxCoeff() / scale,
                kAgreementTolerance);
    }
  }
  Parameters<double> p = Manchester().params;
  p.v = 0.0;
  const ContactForceEvaluator standing(BuildCoupledModel(p));
  Eigen::Vector4cd Hi;
  EXPECT_THROW(standing.EvaluateSingleInput(1.0, nullptr, &Hi), InternalError);
}

TEST(ContactForceEvaluator, OneEvaluatorServesConcurrentSweeps) {
  // All methods are const and the warm-start state lives in the caller's
  // workspace: concurrent sweeps reproduce the serial ones bit for bit.
  const ContactForceEvaluator evaluator(Manchester());
  const std::vector<double> f = Grid(kTopHz, 2000);
  std::vector<Eigen::Matrix4cd> serial;
  ASSERT_TRUE(evaluator.EvaluateSweep(f, &serial));
  constexpr int kThreads = 4;
  std::vector<std::vector<Eigen::Matrix4cd>> results(kThreads);
  std::vector<char> ok(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back(
        [&, t] { ok[t] = evaluator.EvaluateSweep(f, &results[t]); });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_TRUE(ok[t]);
    for (size_t n = 0; n < f.size(); ++n) {
      ASSERT_TRUE(results[t][n] == serial[n]) << "thread " << t << " " << f[n];
    }
  }
}

}  // namespace fast_frf_test
}  // namespace railid
