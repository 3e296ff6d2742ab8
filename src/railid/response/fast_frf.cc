// SPDX-License-Identifier: MIT
#include "railid/response/fast_frf.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/response/frf.h"
#include "railid/track/green_function.h"

namespace railid {
namespace {

using Cx = std::complex<double>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix12cd = Eigen::Matrix<Cx, 12, 12>;

/// Warm start: the predictor step |lambda' dOmega| and the Newton correction
/// must each stay below this fraction of the root's distance to the others.
constexpr double kMaxStepFraction = 0.1;
/// Newton has converged when the step is below this relative size: the
/// error after it is then ~ |step|^2 / separation, below rounding.
constexpr double kNewtonTolerance = 1e-10;
/// Warm roots closer than this (relative) to each other go to
/// SolveTrackRoots (close pairs: divided differences, Newton slow).
constexpr double kMinSeparation = 1e-2;
/// Warm roots with |Re lambda| below this fraction of max(|lambda|, beta)
/// go to SolveTrackRoots, which decides validity (kImagAxisTolerance).
constexpr double kLabelMargin = 1e-9;
/// Body eigenvalues closer than this times |A|_inf are one repeated
/// eigenvalue; its null space must then have singular values below
/// kNullTolerance |A|_inf (semisimple), else the modal form is not used.
constexpr double kClusterTolerance = 1e-9;
constexpr double kNullTolerance = 1e-8;

/// Plain complex arithmetic: libgcc's __divdc3 (C99 Annex G) is several
/// times slower and guards against overflow that cannot occur here.
inline Cx Inv(Cx b) {
  const double d = b.real() * b.real() + b.imag() * b.imag();
  return {b.real() / d, -b.imag() / d};
}
inline Cx Mul(Cx a, Cx b) {
  return {a.real() * b.real() - a.imag() * b.imag(),
          a.real() * b.imag() + a.imag() * b.real()};
}
inline Cx Exp(Cx z) {
  const double m = std::exp(z.real());
  return {m * std::cos(z.imag()), m * std::sin(z.imag())};
}
inline double Norm(Cx z) { return z.real() * z.real() + z.imag() * z.imag(); }

double MaxAbs(const Eigen::Matrix4cd& X) { return X.cwiseAbs().maxCoeff(); }

/// X = -(I + S Y)^-1 B: Gauss-Jordan elimination with partial pivoting on
/// the augmented rows [I + S Y | B], real and imaginary parts apart and
/// full-width row operations (the eliminated columns only pick up rounding)
/// so that the loops vectorise. False on a zero pivot or non-finite X.
template <int M>
bool SolveContact(const Eigen::Matrix4cd& S,
                  const Eigen::Matrix4cd& Y,
                  const Eigen::Matrix<Cx, 4, M>& B,
                  Eigen::Matrix<Cx, 4, M>* X) {
  constexpr int W = 4 + M;
  Eigen::Matrix<Cx, 4, W> augmented;
  augmented.template leftCols<4>().noalias() = S * Y;
  augmented.template leftCols<4>().diagonal().array() += 1.0;
  augmented.template rightCols<M>() = B;
  double re[4][W], im[4][W];
  for (int i = 0; i < 4; ++i) {
    for (int c = 0; c < W; ++c) {
      re[i][c] = augmented(i, c).real();
      im[i][c] = augmented(i, c).imag();
    }
  }
  for (int k = 0; k < 4; ++k) {
    int pivot = k;
    double biggest = re[k][k] * re[k][k] + im[k][k] * im[k][k];
    for (int i = k + 1; i < 4; ++i) {
      const double size = re[i][k] * re[i][k] + im[i][k] * im[i][k];
      if (size > biggest) {
        biggest = size;
        pivot = i;
      }
    }
    if (!(biggest > 0.0)) return false;
    if (pivot != k) {
      for (int c = 0; c < W; ++c) {
        std::swap(re[k][c], re[pivot][c]);
        std::swap(im[k][c], im[pivot][c]);
      }
    }
    const double pr = re[k][k] / biggest, pi = -im[k][k] / biggest;
    for (int c = 0; c < W; ++c) {
      const double xr = re[k][c], xi = im[k][c];
      re[k][c] = xr * pr - xi * pi;
      im[k][c] = xr * pi + xi * pr;
    }
    for (int i = 0; i < 4; ++i) {
      if (i == k) continue;
      const double lr = re[i][k], li = im[i][k];
      for (int c = 0; c < W; ++c) {
        re[i][c] -= lr * re[k][c] - li * im[k][c];
        im[i][c] -= lr * im[k][c] + li * re[k][c];
      }
    }
  }
  for (int c = 0; c < M; ++c) {
    for (int i = 0; i < 4; ++i) (*X)(i, c) = Cx(-re[i][4 + c], -im[i][4 + c]);
  }
  return X->allFinite();
}

/// Calls evaluate(f, workspace, &out[n]) in order with one workspace; failed
/// points are set to NaN.
template <typename Out, typename F>
bool Sweep(const std::vector<double>& frequencies_hz,
           std::vector<Out>* out,
           FastFrfWorkspace* workspace,
           F&& evaluate) {
  FastFrfWorkspace local;
  FastFrfWorkspace* ws = workspace != nullptr ? workspace : &local;
  out->resize(frequencies_hz.size());
  bool ok = true;
  for (size_t n = 0; n < frequencies_hz.size(); ++n) {
    if (!evaluate(frequencies_hz[n], ws, &(*out)[n])) {
      (*out)[n].setConstant(Cx(std::numeric_limits<double>::quiet_NaN()));
      ok = false;
    }
  }
  return ok;
}

}  // namespace

ContactForceEvaluator::ContactForceEvaluator(const CoupledModel& model,
                                             VehicleMethod preferred)
    : track_(model.params.track),
      v_(model.params.v),
      EI_(model.params.track.E * model.params.track.I),
      rhoA_(model.params.track.rho * model.params.track.A),
      beta_(std::pow(model.params.track.s / (4.0 * EI_), 0.25)),
      sH_(model.params.contact.sH),
      kH_(model.params.contact.kH),
      L_(model.L),
      model_(model) {
  RAILID_CHECK(track_.s > 0.0 && EI_ > 0.0 && rhoA_ > 0.0,
               "track needs s, EI, rhoA > 0");
  for (int k = 0; k < 3; ++k) {
    gaps_[k] = L_[k] - L_[k + 1];
    RAILID_CHECK(gaps_[k] >= 0.0, "contact offsets must not increase");
  }
  equal_outer_gaps_ = gaps_[0] == gaps_[2];
  const DirectVehicle<double>& veh = model.vehicle;
  for (int i = 0; i < 4; ++i) {
    for (int c = 0; c < kVehicleDofs; ++c) {
      RAILID_CHECK(veh.E(i, c) == (i == c ? 1.0 : 0.0),
                   "E must select the wheelset coordinates q_0..q_3");
    }
  }
  M_ = veh.M;
  C_ = veh.C;
  K_ = veh.K;
  mww_ = M_.topLeftCorner<4, 4>();
  cww_ = C_.topLeftCorner<4, 4>();
  if (preferred == VehicleMethod::kModal && BuildModal()) {
    method_ = VehicleMethod::kModal;
  } else {
    method_ = VehicleMethod::kDirect;
    poles_.clear();
  }
}

bool ContactForceEvaluator::BuildModal() {
  // The pole-residue form below has no w^2 term: it needs Mwb = Mbw = 0.
  if (!M_.topRightCorner<4, 6>().isZero(0.0) ||
      !M_.bottomLeftCorner<6, 4>().isZero(0.0)) {
    return false;
  }
  const Matrix6d mbb = M_.bottomRightCorner<6, 6>();
  const Matrix6d cbb = C_.bottomRightCorner<6, 6>();
  const Matrix6d kbb = K_.bottomRightCorner<6, 6>();
  const Eigen::Matrix<Cx, 4, 6> cwb = C_.topRightCorner<4, 6>().cast<Cx>();
  const Eigen::Matrix<Cx, 6, 4> cbw = C_.bottomLeftCorner<6, 4>().cast<Cx>();
  // Mass scaling x = D q_b (D = sqrt diag Mb) and time scaling w = omega_s
  // w_hat make the first-order matrix O(1):
  //   Kbb(w) = omega_s^2 D (Mt w_hat^2 + Ch w_hat + Kh) D,
  //   (Mt w_hat^2 + Ch w_hat + Kh)^-1 = [I 0] (w_hat - A)^-1 [0; Mt^-1].
  if (!(mbb.diagonal().minCoeff() > 0.0)) return false;
  const Eigen::Matrix<double, 6, 1> d_inv =
      mbb.diagonal().cwiseSqrt().cwiseInverse();
  const Matrix6d Mt = d_inv.asDiagonal() * mbb * d_inv.asDiagonal();
  const Matrix6d Ct = d_inv.asDiagonal() * cbb * d_inv.asDiagonal();
  const Matrix6d Kt = d_inv.asDiagonal() * kbb * d_inv.asDiagonal();
  const double trace = Kt.trace() / 6.0;
  const double omega_s = trace > 0.0 ? std::sqrt(trace) : 1.0;
  const Eigen::FullPivLU<Matrix6d> mass_lu(Mt);
  if (!mass_lu.isInvertible()) return false;
  const Matrix6d Mt_inv = mass_lu.inverse();
  Matrix12d A = Matrix12d::Zero();
  A.topRightCorner<6, 6>().setIdentity();
  A.bottomLeftCorner<6, 6>() = -Mt_inv * Kt / (omega_s * omega_s);
  A.bottomRightCorner<6, 6>() = -Mt_inv * Ct / omega_s;
  const Eigen::EigenSolver<Matrix12d> solver(A);
  if (solver.info() != Eigen::Success) return false;
  Matrix12cd V = solver.eigenvectors();
  Eigen::Matrix<Cx, 12, 1> mu_hat = solver.eigenvalues();
  // Numerically repeated eigenvalues (identical bogies decouple into exactly
  // repeated pitch pairs) get arbitrary eigenvectors from the Schur back
  // substitution. Replace them by an orthonormal basis of the null space of
  // A - mu I; a null space smaller than the multiplicity means a
  // (near-)defective eigenvalue: no modal form.
  const double a_norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  std::array<bool, 12> grouped{};
  for (int i = 0; i < 12; ++i) {
    if (grouped[i]) continue;
    std::vector<int> members{i};
    for (int j = i + 1; j < 12; ++j) {
      if (!grouped[j] &&
          std::abs(mu_hat(j) - mu_hat(i)) <= kClusterTolerance * a_norm) {
        members.push_back(j);
      }
    }
    if (members.size() == 1) continue;
    const int m = static_cast<int>(members.size());
    Cx mean(0.0);
    for (int j : members) mean += mu_hat(j);
    mean /= static_cast<double>(m);
    const Eigen::JacobiSVD<Matrix12cd> svd(
        A.cast<Cx>() - mean * Matrix12cd::Identity(), Eigen::ComputeFullV);
    if (!(svd.singularValues()(12 - m) <= kNullTolerance * a_norm)) {
      return false;
    }
    for (int c = 0; c < m; ++c) {
      grouped[members[c]] = true;
      V.col(members[c]) = svd.matrixV().col(12 - m + c);
      mu_hat(members[c]) = mean;
    }
  }
  const Eigen::PartialPivLU<Matrix12cd> lu(V);
  const Matrix12cd V_inv = lu.inverse();
  if (!V_inv.allFinite()) return false;

  // T0 = Cwb Mb^-1 Cbw: the constant part of Kwb Kbb^-1 Kbw (the moments
  // sum_k phi_k psi_k^T = 0 and sum_k mu_k phi_k psi_k^T = Mb^-1).
  const Matrix6d Mb_inv = Eigen::FullPivLU<Matrix6d>(mbb).inverse();
  kww_minus_t0_ = K_.topLeftCorner<4, 4>() - C_.topRightCorner<4, 6>() *
                                                 Mb_inv *
                                                 C_.bottomLeftCorner<6, 4>();
  for (int k = 0; k < 12; ++k) {
    const Cx mu = omega_s * mu_hat(k);
    if (mu.imag() < 0.0) continue;  // the conjugate of a pair
    // phi_k = D^-1 v_k, psi_k^T = u_k^T Mt^-1 D^-1 / omega_s (see above).
    const Eigen::Matrix<Cx, 6, 1> phi =
        d_inv.cast<Cx>().asDiagonal() * V.col(k).head<6>();
    const Eigen::Matrix<Cx, 1, 6> psi = V_inv.row(k).tail<6>() *
                                        Mt_inv.cast<Cx>() *
                                        d_inv.cast<Cx>().asDiagonal() / omega_s;
    const Eigen::Matrix<Cx, 4, 1> a =
        (cwb * mu + K_.topRightCorner<4, 6>().cast<Cx>()) * phi;
    const Eigen::Matrix<Cx, 1, 4> b =
        psi * (cbw * mu + K_.bottomLeftCorner<6, 4>().cast<Cx>());
    const Eigen::Matrix4cd R = a * b;
    // Members of a cluster share one pole: sum their residues.
    auto same = std::find_if(poles_.begin(), poles_.end(), [&](const Pole& p) {
      return p.mu == mu;
    });
    const bool real = mu.imag() == 0.0;
    if (same == poles_.end()) {
      same = poles_.insert(poles_.end(), Pole{mu, {}, {}});
      body_poles_.push_back(mu);
      if (!real) body_poles_.push_back(std::conj(mu));
    }
    for (int e = 0; e < 16; ++e) {
      same->re[e] += real ? 0.5 * R(e).real() : R(e).real();
      if (!real) same->im[e] += R(e).imag();
    }
  }

  // Check against the direct solve: zero, the poles' moduli and imaginary
  // parts, and a geometric grid over 0.1 .. 1e5 rad/s.
  std::vector<double> omegas{0.0};
  for (const Cx& mu : body_poles_) {
    omegas.push_back(std::abs(mu));
    if (mu.imag() > 0.0) omegas.push_back(mu.imag());
  }
  for (int n = 0; n <= 24; ++n) omegas.push_back(0.1 * std::pow(10.0, n / 4.0));
  double worst = 0.0;
  method_ = VehicleMethod::kModal;  // for WheelsetDynamicStiffness
  for (double omega : omegas) {
    const Cx w(0.0, omega);
    const Eigen::Matrix4cd direct = DirectWheelsetDynamicStiffness(w);
    if (!direct.allFinite()) continue;  // on an undamped body pole
    const Eigen::Matrix4cd modal = WheelsetDynamicStiffness(w);
    // Relative to the terms that cancel at low frequency (S(0) = 0 for a
    // statically determinate vehicle); a NaN sticks.
    const Eigen::Matrix4cd Kww = mww_.cast<Cx>() * (w * w) +
                                 cww_.cast<Cx>() * w +
                                 K_.topLeftCorner<4, 4>().cast<Cx>();
    const double error =
        MaxAbs(modal - direct) / std::max(MaxAbs(direct), MaxAbs(Kww));
    if (!(error <= worst) && !std::isnan(worst)) worst = error;
  }
  modal_check_error_ = worst;
  return worst <= kModalTolerance;
}

Eigen::Matrix4cd ContactForceEvaluator::DirectWheelsetDynamicStiffness(
    Cx w) const {
  const Eigen::Matrix<Cx, 10, 10> Kv =
      M_.cast<Cx>() * (w * w) + C_.cast<Cx>() * w + K_.cast<Cx>();
  return Kv.topLeftCorner<4, 4>() -
         Kv.topRightCorner<4, 6>() *
             Kv.bottomRightCorner<6, 6>().partialPivLu().solve(
                 Kv.bottomLeftCorner<6, 4>());
}

void ContactForceEvaluator::ModalParts(Cx w, double* sr, double* si) const {
  const Cx w2 = Mul(w, w);
  for (int e = 0; e < 16; ++e) {
    sr[e] = kww_minus_t0_(e) + cww_(e) * w.real() + mww_(e) * w2.real();
    si[e] = cww_(e) * w.imag() + mww_(e) * w2.imag();
  }
  for (const Pole& pole : poles_) {
    // R d1 + conj(R) d2 = Re R (d1 + d2) + Im R i (d1 - d2); a real pole
    // stores R / 2 (d1 = d2).
    const Cx d1 = Inv(w - pole.mu), d2 = Inv(w - std::conj(pole.mu));
    const Cx s = d1 + d2;
    const Cx t(d2.imag() - d1.imag(), d1.real() - d2.real());
    for (int e = 0; e < 16; ++e) {
      sr[e] -= pole.re[e] * s.real() + pole.im[e] * t.real();
      si[e] -= pole.re[e] * s.imag() + pole.im[e] * t.imag();
    }
  }
}

Eigen::Matrix4cd ContactForceEvaluator::WheelsetDynamicStiffness(Cx w) const {
  if (method_ == VehicleMethod::kDirect)
    return DirectWheelsetDynamicStiffness(w);
  double sr[16], si[16];
  ModalParts(w, sr, si);
  Eigen::Matrix4cd S;
  for (int e = 0; e < 16; ++e) S(e) = Cx(sr[e], si[e]);
  return S;
}

int ContactForceEvaluator::WarmRoots(double omega,
                                     FastFrfWorkspace* workspace,
                                     std::array<Cx, 4>* roots) const {
  const FastFrfWorkspace::Point& last = workspace->history[0];
  const std::array<Cx, 4>& previous = last.roots;
  const double d_omega = omega - last.omega;
  // Cubic Hermite extrapolation through the last two points when the step is
  // comparable to theirs, else the first-order predictor.
  bool hermite = false;
  double h00 = 0.0, h10 = 0.0, h01 = 0.0, h11 = 0.0, h = 0.0;
  if (workspace->depth >= 2) {
    h = last.omega - workspace->history[1].omega;
    if (h != 0.0 && std::abs(d_omega) <= 2.0 * std::abs(h)) {
      const double t = 1.0 + d_omega / h, t2 = t * t, t3 = t2 * t;
      h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
      h10 = t3 - 2.0 * t2 + t;
      h01 = -2.0 * t3 + 3.0 * t2;
      h11 = t3 - t2;
      hermite = true;
    }
  }
  std::array<double, 4> separation;  // squared, times kMaxStepFraction^2
  std::array<Cx, 4> predicted;
  for (int j = 0; j < 4; ++j) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      if (k != j) nearest = std::min(nearest, Norm(previous[j] - previous[k]));
    }
    separation[j] = nearest * (kMaxStepFraction * kMaxStepFraction);
    if (hermite) {
      const FastFrfWorkspace::Point& first = workspace->history[1];
      predicted[j] = h00 * first.roots[j] + (h10 * h) * first.slopes[j] +
                     h01 * previous[j] + (h11 * h) * last.slopes[j];
    } else {
      predicted[j] = previous[j] + last.slopes[j] * d_omega;
    }
    if (!(Norm(predicted[j] - previous[j]) <= separation[j])) return 1;
  }
  // P(lambda) = EI l^4 + c2 l^2 + c1 l + c0 with the coefficients of
  // TrackQuarticCoefficients at w = i omega (c2, c4 real).
  const Cx w(0.0, omega);
  const double c2 = rhoA_ * v_ * v_;
  const Cx c1 = -(v_ * (track_.k + (2.0 * rhoA_) * w));
  const Cx c0 = Cx(track_.s) + track_.k * w + rhoA_ * Mul(w, w);
  int steps = 0;
  for (int j = 0; j < 4; ++j) {
    Cx l = predicted[j];
    bool converged = false;
    for (int it = 0; it < ContactForceEvaluator::kMaxNewtonSteps; ++it) {
      const Cx l2 = Mul(l, l);
      const Cx p = Mul(EI_ * l2 + c2, l2) + Mul(c1, l) + c0;
      const Cx dp = Mul((4.0 * EI_) * l2 + 2.0 * c2, l) + c1;
      const Cx step = Mul(p, std::conj(dp)) / Norm(dp);
      l -= step;
      ++steps;
      if (Norm(step) <= (kNewtonTolerance * kNewtonTolerance) * Norm(l)) {
        converged = true;
        break;
      }
    }
    if (!converged || !(Norm(l - predicted[j]) <= separation[j])) return 2;
    // Labels: ahead (j < 2) Re < 0, behind Re > 0, clear of the axis.
    const double margin2 =
        kLabelMargin * kLabelMargin * std::max(Norm(l), beta_ * beta_);
    const bool clear = l.real() * l.real() > margin2;
    if (!clear || (j < 2 ? !(l.real() < 0.0) : !(l.real() > 0.0))) return 2;
    (*roots)[j] = l;
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double scale = std::max(Norm((*roots)[i]), Norm((*roots)[j]));
      if (!(Norm((*roots)[i] - (*roots)[j]) >=
            kMinSeparation * kMinSeparation * scale)) {
        return 2;
      }
    }
  }
  workspace->newton_steps += steps;
  return 0;
}

bool ContactForceEvaluator::Roots(double omega,
                                  FastFrfWorkspace* workspace,
                                  std::array<Cx, 4>* roots,
                                  std::array<Cx, 4>* residues) const {
  int warm = 1;
  if (workspace != nullptr && workspace->depth > 0) {
    warm = WarmRoots(omega, workspace, roots);
  }
  if (warm != 0) {
    const TrackRoots<double> r =
        SolveTrackRoots(track_, v_, Complex<double>(0.0, omega));
    if (workspace != nullptr) {
      ++(warm == 2 ? workspace->fallbacks : workspace->cold_points);
      workspace->depth = 0;  // a new branch: the labels' order may differ
    }
    if (!r.valid) {
      if (workspace != nullptr) ++workspace->failures;
      return false;
    }
    for (int j = 0; j < 2; ++j) {
      (*roots)[j] = ToStd(r.ahead[j]);
      (*roots)[j + 2] = ToStd(r.behind[j]);
    }
  } else {
    ++workspace->warm_points;
  }
  // c_j = 1 / P'(lambda_j), P'(lambda_j) = EI prod_{k != j} (l_j - l_k).
  const std::array<Cx, 4>& l = *roots;
  for (int j = 0; j < 4; ++j) {
    Cx prime(EI_);
    for (int k = 0; k < 4; ++k) {
      if (k != j) prime = Mul(prime, l[j] - l[k]);
    }
    (*residues)[j] = Inv(prime);
  }
  if (workspace != nullptr) {
    // d lambda / d Omega = -i (dP/dw) / P'(lambda),
    // dP/dw = k + 2 rhoA (w - v lambda).
    workspace->history[1] = workspace->history[0];
    FastFrfWorkspace::Point& point = workspace->history[0];
    const Cx w(0.0, omega);
    point.omega = omega;
    point.roots = l;
    for (int j = 0; j < 4; ++j) {
      const Cx dp_dw = track_.k + (2.0 * rhoA_) * (w - v_ * l[j]);
      const Cx slope = Mul(dp_dw, (*residues)[j]);
      point.slopes[j] = Cx(slope.imag(), -slope.real());  // times -i
    }
    workspace->depth = std::min(workspace->depth + 1, 2);
  }
  return true;
}

void ContactForceEvaluator::Receptance(const std::array<Cx, 4>& l,
                                       const std::array<Cx, 4>& c,
                                       Eigen::Matrix4cd* G) const {
  auto close = [&](int a, int b) {
    constexpr double kRatio = track_internal::kCloseRootRatio;
    return Norm(l[a] - l[b]) <
           kRatio * kRatio * std::max(Norm(l[a]), Norm(l[b]));
  };
  if (close(0, 1) || close(2, 3)) {
    // A removable collision inside one set: the library's divided
    // differences, as CoupledBlockMatrix uses.
    TrackRoots<double> roots;
    for (int j = 0; j < 2; ++j) {
      roots.ahead[j] = Complex<double>::FromDouble(l[j]);
      roots.behind[j] = Complex<double>::FromDouble(l[j + 2]);
    }
    roots.EI = EI_;
    const auto B = ReceptanceMatrix(roots, L_);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) (*G)(i, j) = ToStd(B[i][j]);
    }
    return;
  }
  // e^{lambda_j (L_i - L_m)} as products of e^{+-lambda_j d_k}, decaying on
  // the proper side: ahead roots for row i ahead of column m (xi > 0),
  // behind roots for xi < 0 (sigma_j H(sigma_j xi): minus sign).
  std::array<std::array<Cx, 3>, 4> gap;
  for (int j = 0; j < 4; ++j) {
    const Cx a = j < 2 ? l[j] : -l[j];
    gap[j][0] = Exp(a * gaps_[0]);
    gap[j][1] = Exp(a * gaps_[1]);
    gap[j][2] = equal_outer_gaps_ ? gap[j][0] : Exp(a * gaps_[2]);
  }
  const Cx at_load = c[0] + c[1];  // B(0+, w)
  for (int first = 0; first < 4; ++first) {
    (*G)(first, first) = at_load;
    Cx p0(1.0), p1(1.0), p2(1.0), p3(1.0);
    for (int last = first + 1; last < 4; ++last) {
      p0 = Mul(p0, gap[0][last - 1]);
      p1 = Mul(p1, gap[1][last - 1]);
      p2 = Mul(p2, gap[2][last - 1]);
      p3 = Mul(p3, gap[3][last - 1]);
      (*G)(first, last) = Mul(c[0], p0) + Mul(c[1], p1);     // xi > 0
      (*G)(last, first) = -(Mul(c[2], p2) + Mul(c[3], p3));  // xi < 0
    }
  }
}

bool ContactForceEvaluator::System(double frequency_hz,
                                   FastFrfWorkspace* workspace,
                                   Eigen::Matrix4cd* Y,
                                   Eigen::Matrix4cd* S) const {
  if (!std::isfinite(frequency_hz)) return false;
  const double omega = kTwoPi * frequency_hz;
  std::array<Cx, 4> roots, residues;
  if (!Roots(omega, workspace, &roots, &residues)) return false;
  Receptance(roots, residues, Y);
  const Cx w(0.0, omega);
  // I/h + G
  Y->diagonal().array() += Inv(ContactImpedance<double>({sH_, kH_}, w));
  *S = WheelsetDynamicStiffness(w);
  return true;
}

bool ContactForceEvaluator::BlockSolve(double frequency_hz,
                                       Eigen::Matrix4cd* H) const {
  Eigen::Matrix4cd dH_df;
  return ContactForceMatrixWithDerivative(model_, frequency_hz, H, &dH_df) &&
         H->allFinite();
}

bool ContactForceEvaluator::Evaluate(double frequency_hz,
                                     FastFrfWorkspace* workspace,
                                     Eigen::Matrix4cd* H) const {
  Eigen::Matrix4cd Y, S;
  if (!System(frequency_hz, workspace, &Y, &S)) return false;
  return SolveContact<4>(S, Y, S, H) || BlockSolve(frequency_hz, H);
}

bool ContactForceEvaluator::EvaluateSingleInput(double frequency_hz,
                                                FastFrfWorkspace* workspace,
                                                Eigen::Vector4cd* H) const {
  RAILID_CHECK(v_ > 0.0, "single-input transfers need v > 0, v = " << v_);
  Eigen::Matrix4cd Y, S;
  if (!System(frequency_hz, workspace, &Y, &S)) return false;
  const double kappa = kTwoPi * frequency_hz / v_;
  Eigen::Vector4cd r;  // r_j = e^{i kappa L_j}
  for (int j = 0; j < 4; ++j) r(j) = Exp(Cx(0.0, kappa * L_[j]));
  if (SolveContact<1>(S, Y, S * r, H)) return true;
  Eigen::Matrix4cd full;
  if (!BlockSolve(frequency_hz, &full)) return false;
  *H = full * r;
  return true;
}

bool ContactForceEvaluator::EvaluateSweep(
    const std::vector<double>& frequencies_hz,
    std::vector<Eigen::Matrix4cd>* H,
    FastFrfWorkspace* workspace) const {
  return Sweep(frequencies_hz, H, workspace, [this](auto&&... args) {
    return Evaluate(args...);
  });
}

bool ContactForceEvaluator::EvaluateSingleInputSweep(
    const std::vector<double>& frequencies_hz,
    std::vector<Eigen::Vector4cd>* H,
    FastFrfWorkspace* workspace) const {
  return Sweep(frequencies_hz, H, workspace, [this](auto&&... args) {
    return EvaluateSingleInput(args...);
  });
}

}  // namespace railid
