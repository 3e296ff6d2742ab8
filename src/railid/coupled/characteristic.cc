// SPDX-License-Identifier: MIT
// Characteristic functions of the coupled vehicle-track system (paper sec. 4,
// eqs. 19, 20; coupled block system of characteristic.h). Derivatives in w
// come from ceres::Jet<double, 1> with the lane d/d(Re w) through the track
// roots and B (the rest is polynomial in w and differentiated by hand).
#include "railid/coupled/characteristic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "ceres/jet.h"
#include "railid/core/check.h"
#include "railid/core/complex.h"
#include "railid/core/constants.h"
#include "railid/track/green_function.h"
#include "railid/track/root_continuation.h"
#include "railid/vehicle/paper_vehicle.h"
#include "railid/vehicle/vehicle_modes.h"

namespace railid {
namespace {

using Cx = std::complex<double>;
using Jet = ceres::Jet<double, 1>;
using JetComplex = Complex<Jet>;
using JetReceptance = std::array<std::array<JetComplex, 4>, 4>;

/// w as a Jet whose lane is d/d(Re w): for holomorphic f(w) the lane of
/// f(w_jet) is f'(w) (Cauchy-Riemann).
JetComplex JetFrequency(Cx w) {
  return JetComplex(Jet(w.real(), 0), Jet(w.imag()));
}

Cx Value(const JetComplex& z) { return {z.re.a, z.im.a}; }
Cx Derivative(const JetComplex& z) { return {z.re.v[0], z.im.v[0]}; }

TrackParameters<Jet> ToJet(const TrackParameters<double>& t) {
  return CastTrack<Jet>(t, [](double x) { return Jet(x); });
}

/// Track roots with the Jet lane, labelled on the proper sheet: sign labels
/// right of the abscissa (exact there, green_function.h), continuation along
/// Im w = const left of it (root_continuation.h).
bool LabelledRoots(const TrackParameters<double>& track,
                   double v,
                   double abscissa,
                   Cx w,
                   TrackRoots<Jet>* roots) {
  const TrackParameters<Jet> track_jet = ToJet(track);
  const JetComplex w_jet = JetFrequency(w);
  if (w.real() > abscissa) {
    *roots = SolveTrackRoots(track_jet, Jet(v), w_jet);
    return roots->valid;
  }
  // Left of it the labels are continued along Im w = const from the right
  // (horizontal-left cut convention), then polished in Jet arithmetic.
  const TrackRoots<double> labelled = SolveTrackRootsContinued(track, v, w);
  if (!labelled.valid) return false;
  *roots = PolishTrackRoots(track_jet, Jet(v), w_jet, labelled);
  return roots->valid;
}

/// G_ij = B(L_i - L_j, w) and dG/dw from Jet roots (paper sec. 3):
///   B(xi >= 0) = sum_{ahead} c_j e^{lambda_j xi},
///   B(xi < 0) = -sum_{behind} c_j e^{lambda_j xi},  c_j = 1/P'(lambda_j),
///   dB/dw = sum (c_j' + c_j xi lambda_j') e^{lambda_j xi} (same sides).
/// G depends only on L_i - L_j, and every separation is a sum of the gaps
/// d_k = L_k - L_{k+1} > 0 between neighbouring contacts, so each root needs
/// three exponentials e^{+-lambda d_k} (12 in all) and products of them. A
/// close pair inside one set (a removable collision) uses the library's
/// divided difference (GreenDerivative) for that side instead.
void ReceptanceFromRoots(const std::array<double, 4>& L,
                         const TrackRoots<Jet>& roots,
                         ReceptanceMatrix4* G,
                         ReceptanceMatrix4* dG) {
  const std::array<JetComplex, 4> all = {
      roots.ahead[0], roots.ahead[1], roots.behind[0], roots.behind[1]};
  std::array<Cx, 4> lambda, dlambda, c, dc;
  for (int j = 0; j < 4; ++j) {
    JetComplex prime(roots.EI);  // P'(lambda_j) = EI prod_{k != j} (...)
    for (int k = 0; k < 4; ++k) {
      if (k != j) prime = prime * (all[j] - all[k]);
    }
    const JetComplex inverse = JetComplex(Jet(1.0)) / prime;
    lambda[j] = Value(all[j]);
    dlambda[j] = Derivative(all[j]);
    c[j] = Value(inverse);
    dc[j] = Derivative(inverse);
  }
  auto close = [&](int a, int b) {
    return std::abs(lambda[a] - lambda[b]) <
           track_internal::kCloseRootRatio *
               std::max(std::abs(lambda[a]), std::abs(lambda[b]));
  };
  const bool close_pair[2] = {close(0, 1), close(2, 3)};
  // e^{lambda_j (L_i - L_m)} as running products of e^{+-lambda_j d_k}
  // (decaying on the proper side): row i ahead of column m for the ahead
  // roots (xi > 0), behind it for the behind roots (xi < 0).
  std::array<std::array<std::array<Cx, 4>, 4>, 4> factor;
  for (int j = 0; j < 4; ++j) {
    const bool ahead = j < 2;
    std::array<Cx, 3> gap;
    for (int k = 0; k < 3; ++k) {
      gap[k] =
          std::exp(lambda[j] * (ahead ? L[k] - L[k + 1] : L[k + 1] - L[k]));
    }
    for (int first = 0; first < 4; ++first) {
      Cx product(1.0);
      for (int last = first + 1; last < 4; ++last) {
        product *= gap[last - 1];
        if (ahead) {
          factor[j][first][last] = product;  // xi = L_first - L_last > 0
        } else {
          factor[j][last][first] = product;  // xi = L_last - L_first < 0
        }
      }
    }
  }
  std::array<Cx, 4> c_dlambda;
  for (int j = 0; j < 4; ++j) c_dlambda[j] = c[j] * dlambda[j];
  for (int m = 0; m < 4; ++m) {
    for (int i = 0; i < 4; ++i) {
      const int side = i <= m ? 0 : 1;  // ahead roots for xi >= 0 (0+)
      const double xi = L[i] - L[m];
      if (close_pair[side]) {
        const JetComplex g = Green(roots, Jet(i == m ? 0.0 : xi));
        (*G)(i, m) = Value(g);
        (*dG)(i, m) = Derivative(g);
        continue;
      }
      const int j0 = 2 * side, j1 = j0 + 1;
      Cx value, derivative;
      if (i == m) {  // B(0+, w)
        value = c[0] + c[1];
        derivative = dc[0] + dc[1];
      } else {
        const Cx f0 = factor[j0][i][m], f1 = factor[j1][i][m];
        value = c[j0] * f0 + c[j1] * f1;
        derivative = (dc[j0] + xi * c_dlambda[j0]) * f0 +
                     (dc[j1] + xi * c_dlambda[j1]) * f1;
      }
      // sigma_j H(sigma_j xi): minus for the behind roots (xi < 0).
      (*G)(i, m) = side == 0 ? value : -value;
      (*dG)(i, m) = side == 0 ? derivative : -derivative;
    }
  }
}

/// Unscaled block matrix of the coupled system and its w-derivative.
void FillPhysicalBlock(const CoupledModel& model,
                       Cx w,
                       const ReceptanceMatrix4& G,
                       const ReceptanceMatrix4& dG,
                       CoupledMatrix* A,
                       CoupledMatrix* dA) {
  const DirectVehicle<double>& veh = model.vehicle;
  const double kH = model.params.contact.kH;
  const Cx h = ContactImpedance(model.params.contact, w);
  const Cx w2 = w * w;
  constexpr int n = kVehicleDofs;
  // (M w^2 + C w + K) q + E^T F = 0: the contact force pushes the wheelset
  // up, generalised force -F_i on Z_i (displacements positive downward).
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r) {
      (*A)(r, c) = veh.M(r, c) * w2 + veh.C(r, c) * w + veh.K(r, c);
      (*dA)(r, c) = 2.0 * veh.M(r, c) * w + veh.C(r, c);
    }
  }
  for (int i = 0; i < 4; ++i) {
    for (int r = 0; r < n; ++r) {
      (*A)(r, n + i) = veh.E(i, r);  // E^T
      (*dA)(r, n + i) = 0.0;
      (*A)(n + i, r) = h * veh.E(i, r);
      (*dA)(n + i, r) = kH * veh.E(i, r);
    }
    // Contact law F = h (E q - z_rail), z_rail = G F.
    for (int j = 0; j < 4; ++j) {
      (*A)(n + i, n + j) = -(h * G(i, j));
      (*dA)(n + i, n + j) = -(kH * G(i, j) + h * dG(i, j));
    }
    (*A)(n + i, n + i) -= 1.0;
  }
}

/// log det A and tr(A^-1 A') in one pass: partial-pivoting LU of A carried
/// in forward mode along A' (dual numbers A + e A'), so that
/// d log det A = sum_k U'_kk / U_kk; the determinant is accumulated as
/// log|u_kk| and a unit phase, never as the raw product of the pivots. An
/// exactly zero pivot (A singular to working precision, i.e. w is a zero of
/// D within rounding) is replaced by eps times the largest entry of A.
/// Real and imaginary parts are stored apart (column-major) so that the
/// elimination loops vectorise; no heap allocation.
template <int N>
AnalyticSample LogDetSample(const Eigen::Matrix<Cx, N, N>& A,
                            const Eigen::Matrix<Cx, N, N>& dA) {
  AnalyticSample out;
  double ar[N][N], ai[N][N], dr[N][N], di[N][N];  // [column][row]
  double largest = 0.0;
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      ar[j][i] = A(i, j).real();
      ai[j][i] = A(i, j).imag();
      dr[j][i] = dA(i, j).real();
      di[j][i] = dA(i, j).imag();
      largest = std::max(largest, std::abs(ar[j][i]) + std::abs(ai[j][i]));
    }
  }
  if (!std::isfinite(largest) || !(largest > 0.0) || !dA.allFinite()) {
    return out;
  }
  double log_abs = 0.0;
  Cx phase(1.0), trace(0.0);
  for (int k = 0; k < N; ++k) {
    int pivot = k;
    double biggest = ar[k][k] * ar[k][k] + ai[k][k] * ai[k][k];
    for (int i = k + 1; i < N; ++i) {
      const double size = ar[k][i] * ar[k][i] + ai[k][i] * ai[k][i];
      if (size > biggest) {
        biggest = size;
        pivot = i;
      }
    }
    if (pivot != k) {
      for (int j = 0; j < N; ++j) {
        std::swap(ar[j][k], ar[j][pivot]);
        std::swap(ai[j][k], ai[j][pivot]);
        std::swap(dr[j][k], dr[j][pivot]);
        std::swap(di[j][k], di[j][pivot]);
      }
      phase = -phase;
    }
    if (biggest == 0.0) {
      ar[k][k] = std::numeric_limits<double>::epsilon() * largest;
    }
    const Cx u(ar[k][k], ai[k][k]), du(dr[k][k], di[k][k]);
    const Cx inverse = 1.0 / u;
    const double size = std::abs(u);
    log_abs += std::log(size);
    phase *= u / size;
    trace += du * inverse;
    // Multipliers l_i = a_ik / u and l_i' = (a_ik' - l_i u') / u in column k.
    for (int i = k + 1; i < N; ++i) {
      const Cx l = Cx(ar[k][i], ai[k][i]) * inverse;
      const Cx dl = (Cx(dr[k][i], di[k][i]) - l * du) * inverse;
      ar[k][i] = l.real();
      ai[k][i] = l.imag();
      dr[k][i] = dl.real();
      di[k][i] = dl.imag();
    }
    for (int j = k + 1; j < N; ++j) {
      const double xr = ar[j][k], xi = ai[j][k];
      const double yr = dr[j][k], yi = di[j][k];
      for (int i = k + 1; i < N; ++i) {
        const double lr = ar[k][i], li = ai[k][i];
        const double mr = dr[k][i], mi = di[k][i];
        dr[j][i] -= (mr * xr - mi * xi) + (lr * yr - li * yi);
        di[j][i] -= (mr * xi + mi * xr) + (lr * yi + li * yr);
        ar[j][i] -= lr * xr - li * xi;
        ai[j][i] -= lr * xi + li * xr;
      }
    }
  }
  out.log_value = Cx(log_abs, std::arg(phase));
  out.log_derivative = trace;
  out.ok = std::isfinite(log_abs) && std::isfinite(trace.real()) &&
           std::isfinite(trace.imag());
  return out;
}

/// Eq. (20), corrected (errata 4-7), for any scalar T: B holds
/// B(L_i - L_l, w) for the four contact points.
template <typename T>
void FillPaperMatrix(const CoupledModel& model,
                     const Complex<T>& w,
                     const std::array<std::array<Complex<T>, 4>, 4>& B,
                     std::array<std::array<Complex<T>, 6>, 6>* C) {
  const auto& veh = model.params.vehicle;
  const Eigen::Matrix<double, 6, 6>& m = model.paper_mass;
  const Complex<T> w2 = w * w;
  const Complex<T> one(T(1.0));
  // a_i = w^2 / (s_i + k_i w) (from the first line of eq. 19).
  std::array<Complex<T>, 6> a;
  for (int i = 0; i < 6; ++i) {
    a[i] = w2 / (Complex<T>(T(veh.s[i])) + T(veh.k[i]) * w);
  }
  // Rows 1..6 share delta_ij - w^2 m_ij / (s_i + k_i w).
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      (*C)[i][j] = a[i] * (-T(m(i, j)));
      if (i == j) (*C)[i][j] += one;
    }
  }
  // eta_l = w^2 sum_j N_lj xi_j with zeta_l eliminated (erratum 4, j = 1..6):
  // N_lj = m_lj - m_l delta_lj + w^2 m_l m_lj / (s_l + k_l w)   (erratum 6).
  std::array<std::array<Complex<T>, 6>, 4> N;
  for (int l = 0; l < 4; ++l) {
    const Complex<T> factor = one + T(veh.m[l]) * a[l];
    for (int j = 0; j < 6; ++j) {
      N[l][j] = factor * T(m(l, j));
      if (l == j) N[l][j] -= Complex<T>(T(veh.m[l]));
    }
  }
  // R_il = delta_il / (sH + kH w) + B(L_i - L_l, w)   (erratum 5); the sum
  // runs over all six columns (erratum 7).
  const Complex<T> compliance = one / (Complex<T>(T(model.params.contact.sH)) +
                                       T(model.params.contact.kH) * w);
  for (int i = 0; i < 4; ++i) {
    std::array<Complex<T>, 4> R;
    for (int l = 0; l < 4; ++l) {
      R[l] = B[i][l];
      if (l == i) R[l] += compliance;
      R[l] = R[l] * w2;
    }
    for (int j = 0; j < 6; ++j) {
      Complex<T> sum = R[0] * N[0][j];
      for (int l = 1; l < 4; ++l) sum += R[l] * N[l][j];
      (*C)[i][j] -= sum;
    }
  }
  // Rows 5, 6 (eq. 19, secondary): - (delta_{2i-9,j} + delta_{2i-8,j}) / 2.
  for (int r = 4; r < 6; ++r) {
    const int first = 2 * (r - 4);  // zero-based 2i-9 for i = r + 1
    (*C)[r][first] -= Complex<T>(T(0.5));
    (*C)[r][first + 1] -= Complex<T>(T(0.5));
  }
}

/// Ruiz equilibration of |X| (iterated row and column max-norm scaling),
/// rounded to powers of two so that scaling is exact.
void Equilibrate(const Eigen::Matrix<double, kCoupledSize, kCoupledSize>& X,
                 Eigen::Matrix<double, kCoupledSize, 1>* row,
                 Eigen::Matrix<double, kCoupledSize, 1>* column) {
  row->setOnes();
  column->setOnes();
  for (int iteration = 0; iteration < 40; ++iteration) {
    for (int r = 0; r < kCoupledSize; ++r) {
      double big = 0.0;
      for (int c = 0; c < kCoupledSize; ++c) {
        big = std::max(big, (*row)(r)*X(r, c) * (*column)(c));
      }
      RAILID_CHECK(big > 0.0 && std::isfinite(big), "row " << r << " of A");
      (*row)(r) /= std::sqrt(big);
    }
    for (int c = 0; c < kCoupledSize; ++c) {
      double big = 0.0;
      for (int r = 0; r < kCoupledSize; ++r) {
        big = std::max(big, (*row)(r)*X(r, c) * (*column)(c));
      }
      RAILID_CHECK(big > 0.0 && std::isfinite(big), "column " << c << " of A");
      (*column)(c) /= std::sqrt(big);
    }
  }
  for (int i = 0; i < kCoupledSize; ++i) {
    (*row)(i) = std::exp2(std::round(std::log2((*row)(i))));
    (*column)(i) = std::exp2(std::round(std::log2((*column)(i))));
  }
}

}  // namespace

CoupledModel BuildCoupledModel(const Parameters<double>& p) {
  CoupledModel model;
  model.params = p;
  model.vehicle = AssembleDirectVehicle(p);
  model.paper_mass = AssemblePaperVehicle(p).M;
  model.L = Derive(p).L;
  model.sign_abscissa = SignSelectionAbscissa(p.track);

  for (int i = 0; i + 1 < 4; ++i) {
    // Coincident contacts (L_i = L_i+1) are allowed: symmetry tests use them.
    RAILID_CHECK(model.L[i] >= model.L[i + 1],
                 "contact offsets must not increase: L = " << model.L[i] << ", "
                                                           << model.L[i + 1]);
  }

  // omega_ref: geometric mean of the rigid-track eigenvalue magnitudes.
  const VehicleMatrix<double> EtE =
      model.vehicle.E.transpose() * model.vehicle.E;
  const std::vector<Cx> rigid =
      StateSpaceEigenvalues(model.vehicle.M,
                            model.vehicle.C + p.contact.kH * EtE,
                            model.vehicle.K + p.contact.sH * EtE);
  double log_sum = 0.0;
  for (const Cx& lambda : rigid) {
    RAILID_CHECK(std::abs(lambda) > 0.0, "rigid-track eigenvalue 0");
    log_sum += std::log(std::abs(lambda));
  }
  model.omega_ref = std::exp(log_sum / static_cast<double>(rigid.size()));

  // Equilibrate the unscaled block at w_ref (Re w_ref > 0 >= abscissa).
  const Cx w_ref = std::polar(model.omega_ref, kPi / 3.0);
  ReceptanceMatrix4 G, dG;
  RAILID_CHECK(TrackReceptance(model, w_ref, &G, &dG),
               "track roots not valid at w_ref = " << w_ref);
  CoupledMatrix A, dA;
  FillPhysicalBlock(model, w_ref, G, dG, &A, &dA);
  Equilibrate(A.cwiseAbs(), &model.row_scale, &model.column_scale);
  return model;
}

bool TrackReceptance(const CoupledModel& model,
                     std::complex<double> w,
                     ReceptanceMatrix4* G,
                     ReceptanceMatrix4* dG) {
  TrackRoots<Jet> roots;
  if (!LabelledRoots(
          model.params.track, model.params.v, model.sign_abscissa, w, &roots)) {
    return false;
  }
  ReceptanceFromRoots(model.L, roots, G, dG);
  return G->allFinite() && dG->allFinite();
}

bool CoupledBlockMatrix(const CoupledModel& model,
                        std::complex<double> w,
                        CoupledMatrix* A,
                        CoupledMatrix* dA) {
  ReceptanceMatrix4 G, dG;
  if (!TrackReceptance(model, w, &G, &dG)) return false;
  FillPhysicalBlock(model, w, G, dG, A, dA);
  for (int c = 0; c < kCoupledSize; ++c) {
    for (int r = 0; r < kCoupledSize; ++r) {
      const double scale = model.row_scale(r) * model.column_scale(c);
      (*A)(r, c) *= scale;
      (*dA)(r, c) *= scale;
    }
  }
  return true;
}

AnalyticSample EvaluateCoupled(const CoupledModel& model,
                               std::complex<double> w) {
  ReceptanceMatrix4 G, dG;
  if (!TrackReceptance(model, w, &G, &dG)) return AnalyticSample{};
  // The first four LU pivots of the scaled block are taken on the constant
  // entries of E^T, A(Z_i, F_j) = delta_ij r_Zi c_Fi. Moving the F columns
  // first is an even permutation (4 x 10 transpositions), so
  //   det A = prod_i r_Zi c_Fi det S,   S = diag(r_R, r_F) S_phys diag(c_q),
  //   S_phys = [ Dq[R, :]                       ]   (R: the six body dofs)
  //            [ h E + (I + h G) Dq[Z, :]        ],  Dq = M w^2 + C w + K,
  // the Schur complement; the remaining ten pivots by partial pivoting.
  constexpr int n = kVehicleDofs;
  constexpr int body = n - 4;
  const DirectVehicle<double>& veh = model.vehicle;
  const double kH = model.params.contact.kH;
  const Cx h = ContactImpedance(model.params.contact, w);
  const Cx w2 = w * w, two_w = 2.0 * w;
  using Square = Eigen::Matrix<Cx, n, n>;
  Square S, dS;
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < body; ++r) {
      const int row = 4 + r;
      S(r, c) = veh.M(row, c) * w2 + veh.C(row, c) * w + veh.K(row, c);
      dS(r, c) = veh.M(row, c) * two_w + veh.C(row, c);
    }
    for (int i = 0; i < 4; ++i) {
      S(body + i, c) = h * veh.E(i, c);
      dS(body + i, c) = kH * veh.E(i, c);
    }
    // (I + h G) Dq[Z, c] and its derivative; Dq[Z_j, c] is sparse.
    for (int j = 0; j < 4; ++j) {
      if (veh.M(j, c) == 0.0 && veh.C(j, c) == 0.0 && veh.K(j, c) == 0.0) {
        continue;
      }
      const Cx d = veh.M(j, c) * w2 + veh.C(j, c) * w + veh.K(j, c);
      const Cx dd = veh.M(j, c) * two_w + veh.C(j, c);
      for (int i = 0; i < 4; ++i) {
        const Cx t = (i == j ? 1.0 : 0.0) + h * G(i, j);
        const Cx dt = kH * G(i, j) + h * dG(i, j);
        S(body + i, c) += t * d;
        dS(body + i, c) += dt * d + t * dd;
      }
    }
    for (int r = 0; r < n; ++r) {
      const double scale = model.row_scale(4 + r) * model.column_scale(c);
      S(r, c) *= scale;
      dS(r, c) *= scale;
    }
  }
  AnalyticSample out = LogDetSample<n>(S, dS);
  for (int i = 0; i < 4; ++i) {
    out.log_value += std::log(model.row_scale(i) * model.column_scale(n + i));
  }
  return out;
}

bool PaperCharacteristicMatrix(const CoupledModel& model,
                               std::complex<double> w,
                               PaperMatrix* C,
                               PaperMatrix* dC) {
  ReceptanceMatrix4 G, dG;
  if (!TrackReceptance(model, w, &G, &dG)) return false;
  JetReceptance B;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      B[i][j] = JetComplex(Jet(G(i, j).real(), 0), Jet(G(i, j).imag(), 0));
      B[i][j].re.v[0] = dG(i, j).real();
      B[i][j].im.v[0] = dG(i, j).imag();
    }
  }
  std::array<std::array<JetComplex, 6>, 6> c;
  FillPaperMatrix(model, JetFrequency(w), B, &c);
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      (*C)(i, j) = Value(c[i][j]);
      (*dC)(i, j) = Derivative(c[i][j]);
    }
  }
  return C->allFinite() && dC->allFinite();
}

AnalyticSample EvaluatePaper6x6(const CoupledModel& model,
                                std::complex<double> w) {
  PaperMatrix C, dC;
  if (!PaperCharacteristicMatrix(model, w, &C, &dC)) return AnalyticSample{};
  return LogDetSample<6>(C, dC);
}

AnalyticSample EvaluateMovingMass(const TrackParameters<double>& track,
                                  double v,
                                  double M,
                                  std::complex<double> w) {
  AnalyticSample out;
  TrackRoots<Jet> roots;
  if (!LabelledRoots(track, v, SignSelectionAbscissa(track), w, &roots)) {
    return out;
  }
  const JetComplex B = Green(roots, Jet(0.0));  // xi = 0+
  const JetComplex w_jet = JetFrequency(w);
  const JetComplex D = JetComplex(Jet(1.0)) + (w_jet * w_jet) * Jet(M) * B;
  const Cx value = Value(D);
  if (!(std::abs(value) > 0.0) || !std::isfinite(std::abs(value))) return out;
  out.log_value = std::log(value);
  out.log_derivative = Derivative(D) / value;
  out.ok = true;
  return out;
}

}  // namespace railid
