// SPDX-License-Identifier: MIT
// The paper's parameter vector p (43 entries, sec. 1 of Zobory, Zoller and
// Szabo 1997) plus gravity, templated on the scalar type so that ceres::Jet
// can flow through every model kernel. SI units throughout; track values are
// for both rails together; displacements positive downward (paper's Fig. 1).
// Units and meanings of every entry: docs/parameters.md.
#ifndef RAILID_PARAMS_PARAMETERS_H_
#define RAILID_PARAMS_PARAMETERS_H_

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "railid/core/constants.h"
#include "railid/params/foundation.h"

namespace railid {

/// Beam on a damped foundation, both rails together: the paper's Winkler
/// layer (eq. 2) or, with `foundation` != kWinkler, the layered track of
/// `layers` (issue 17). s and k belong to the Winkler model only: a layered
/// parameter file has none, and its loader leaves them NaN so that no engine
/// can use them by accident.
template <typename T>
struct TrackParameters {
  T rho = T(7850.0);  ///< rail density [kg/m^3]
  T A = T(0.015372);  ///< cross-section area of the two rails [m^2]
  T I = T(6.11e-5);   ///< second moment of area of the two rails [m^4]
  T E = T(2.1e11);    ///< Young's modulus [Pa]
  T s = T(1.0e8);     ///< foundation stiffness [N/m^2]
  T k = T(1.0e5);     ///< foundation viscous damping [N s/m^2]
  /// Which foundation model is below the rail.
  FoundationModel foundation = FoundationModel::kWinkler;
  /// Layer values of a layered foundation (not read for kWinkler).
  FoundationLayers<T> layers;
};

/// Four-axle bogie vehicle (paper Fig. 1). Arrays are zero-based: l[0] is the
/// paper's l1, Theta[2] is Theta3, s[4] is s5, and so on. Defaults: the
/// Manchester benchmark coach (docs/parameters.md).
template <typename T>
struct VehicleParameters {
  /// l1..l4 half-wheelbase arms, l5, l6 carbody arms to the bogie centres [m]
  std::array<T, 6> l{T(1.28), T(1.28), T(1.28), T(1.28), T(9.5), T(9.5)};
  /// h1..h3 lever of the air drag above each mass centre [m]
  std::array<T, 3> h{T(0.0), T(0.0), T(0.0)};
  /// m1..m4 wheelset masses [kg]
  std::array<T, 4> m{T(1813.0), T(1813.0), T(1813.0), T(1813.0)};
  /// M1, M2 bogie masses, M3 carbody mass [kg]
  std::array<T, 3> M{T(2615.0), T(2615.0), T(32000.0)};
  /// Theta1, Theta2 bogie, Theta3 carbody pitch inertias [kg m^2]
  std::array<T, 3> Theta{T(1476.0), T(1476.0), T(1.97e6)};
  /// s1..s4 primary stiffness per wheelset, s5, s6 secondary per bogie [N/m]
  std::array<T, 6> s{
      T(2.4e6), T(2.4e6), T(2.4e6), T(2.4e6), T(0.86e6), T(0.86e6)};
  /// k1..k4 primary, k5, k6 secondary damping [N s/m]
  std::array<T, 6> k{T(8e3), T(8e3), T(8e3), T(8e3), T(4e4), T(4e4)};
  /// a1..a3 air-drag coefficients, drag force a v^2 [N s^2/m^2]
  std::array<T, 3> a{T(0.0), T(0.0), T(0.0)};
};

/// Linearised Hertz contact per wheelset (both wheels together).
template <typename T>
struct ContactParameters {
  T sH = T(2.5e9);  ///< contact stiffness [N/m]
  T kH = T(0.0);    ///< contact damping [N s/m]
};

/// The impedance of the linearised Hertz contact at the Laplace variable w,
/// h(w) = sH + kH w [N/m]: spring and damper in parallel, the s_H + k_H w of
/// the paper's eq. 20 (erratum 5; docs/model.md, "Characteristic
/// functions"). W is std::complex<T> (or any type with T + T * W).
template <typename T, typename W>
W ContactImpedance(const ContactParameters<T>& contact, const W& w) {
  return contact.sH + contact.kH * w;
}

/// `track` with another scalar type, each value through `convert` (as
/// Parameters::Cast), the foundation model and all layer values included.
template <typename U, typename T, typename Convert>
TrackParameters<U> CastTrack(const TrackParameters<T>& track, Convert convert) {
  TrackParameters<U> out;
  out.rho = convert(track.rho);
  out.A = convert(track.A);
  out.I = convert(track.I);
  out.E = convert(track.E);
  out.s = convert(track.s);
  out.k = convert(track.k);
  out.foundation = track.foundation;
  std::array<U, kNumFoundationParameters> values;
  ForEachFoundationParameter(
      track.layers, [&](int i, const T& x) { values[i] = convert(x); });
  ForEachFoundationParameter(out.layers, [&](int i, U& x) { x = values[i]; });
  return out;
}

/// The 43 parameters of the paper plus gravity.
template <typename T>
struct Parameters {
  TrackParameters<T> track;
  VehicleParameters<T> vehicle;
  ContactParameters<T> contact;
  T v = T(0.0);   ///< vehicle speed [m/s]
  T g = T(9.81);  ///< gravitational acceleration [m/s^2] (not one of the 43)

  /// Copy with another scalar type (double -> ceres::Jet, Jet -> double uses
  /// the value part through the conversion `convert`).
  template <typename U, typename Convert>
  Parameters<U> Cast(Convert convert) const;
  template <typename U>
  Parameters<U> Cast() const {
    return Cast<U>([](const T& x) { return U(x); });
  }
};

/// Number of entries of the paper's parameter vector p.
inline constexpr int kNumParameters = 43;

/// Metadata of one entry of p, in the paper's order.
struct ParameterInfo {
  const char* name;         ///< the paper's symbol as a JSON key ("Theta3")
  const char* group;        ///< "track", "vehicle", "contact" or "" (v)
  const char* unit;         ///< SI unit ("N/m^2")
  const char* description;  ///< one line
  enum Constraint { kPositive, kNonNegative, kAny } constraint;
};

/// The 43 entries in the paper's order (rho, A, ..., sH, kH, v).
const std::array<ParameterInfo, kNumParameters>& ParameterTable();

/// Index (0..42) of a paper name, or -1 when there is none.
int ParameterIndex(const std::string& name);

/// For a name that is not a paper parameter: " (did you mean E and I?)"
/// (SuggestName over the 43 names and `extra`: a typo, two names run
/// together, or a few near misses), "" when nothing is close.
std::string ParameterNameHint(const std::string& name,
                              const std::vector<std::string>& extra = {});
/// The paper's 43 entries followed by the 8 layer values of the foundation
/// (s_pad = 43 ... k_subgrade = 50): the names `--free`, studies and
/// overrides may use. Indices below kNumParameters are ParameterIndex's.
inline constexpr int kNumExtendedParameters =
    kNumParameters + kNumFoundationParameters;

/// Index (0..50) of a paper or foundation-layer name, or -1.
int ExtendedParameterIndex(const std::string& name);

/// Name of extended entry `index` (0..50).
const char* ExtendedParameterName(int index);

/// Throws InputError(file, pointer + "/track/foundation/model", ...) unless
/// the foundation is kWinkler: `engine` ("static solution") has no layered
/// track yet (issue 17), and must never fall back on s, k.
void RequireWinklerFoundation(const TrackParameters<double>& track,
                              const std::string& engine,
                              const std::string& file,
                              const std::string& pointer = "");

/// Calls f(index, value&) for the 43 entries of p in the paper's order.
template <typename T, typename F>
void ForEachParameter(Parameters<T>& p, F&& f) {
  int i = 0;
  auto& t = p.track;
  for (T* x : {&t.rho, &t.A, &t.I, &t.E, &t.s, &t.k}) f(i++, *x);
  auto& veh = p.vehicle;
  for (T& x : veh.l) f(i++, x);
  for (T& x : veh.h) f(i++, x);
  for (T& x : veh.m) f(i++, x);
  for (T& x : veh.M) f(i++, x);
  for (T& x : veh.Theta) f(i++, x);
  for (T& x : veh.s) f(i++, x);
  for (T& x : veh.k) f(i++, x);
  for (T& x : veh.a) f(i++, x);
  f(i++, p.contact.sH);
  f(i++, p.contact.kH);
  f(i++, p.v);
}
template <typename T, typename F>
void ForEachParameter(const Parameters<T>& p, F&& f) {
  ForEachParameter(const_cast<Parameters<T>&>(p),
                   [&f](int i, T& x) { f(i, static_cast<const T&>(x)); });
}

/// Entry `index` (0..42) of p.
template <typename T>
T& ParameterByIndex(Parameters<T>& p, int index) {
  T* found = nullptr;
  ForEachParameter(p, [&](int i, T& x) {
    if (i == index) found = &x;
  });
  return *found;  // index validated by callers (ParameterIndex)
}

/// Extended entry `index` (0..50): a paper entry or a foundation layer value.
template <typename T>
T& ExtendedParameterByIndex(Parameters<T>& p, int index) {
  if (index < kNumParameters) return ParameterByIndex(p, index);
  T* found = nullptr;
  ForEachFoundationParameter(p.track.layers, [&](int i, T& x) {
    if (kNumParameters + i == index) found = &x;
  });
  return *found;  // index validated by callers (ExtendedParameterIndex)
}

template <typename T>
template <typename U, typename Convert>
Parameters<U> Parameters<T>::Cast(Convert convert) const {
  Parameters<U> out;
  ForEachParameter(
      *this, [&](int i, const T& x) { ParameterByIndex(out, i) = convert(x); });
  out.track = CastTrack<U>(track, convert);
  out.g = convert(g);
  return out;
}

/// Quantities derived from p that all code uses (sec. 2.1 of the paper and
/// the classical Winkler-beam results in docs/model.md).
template <typename T>
struct DerivedQuantities {
  T EI;                ///< bending stiffness [N m^2]
  T rhoA;              ///< mass per length [kg/m]
  std::array<T, 4> L;  ///< contact offsets L1..L4 from the carbody centre [m]
  std::array<T, 2>
      bogie_x;   ///< bogie mass-centre offsets from the carbody centre [m]
  T beta;        ///< (s / 4EI)^(1/4) [1/m] (Hetenyi's lambda)
  T v_cr;        ///< (4 s EI / (rhoA)^2)^(1/4) [m/s]
  T alpha;       ///< v / v_cr [-]
  T zeta;        ///< foundation damping ratio k / (2 sqrt(s rhoA)) [-]
  T omega_cut;   ///< cut-on angular frequency sqrt(s / rhoA) [rad/s]
  T f_cut_hz;    ///< cut-on frequency omega_cut / 2 pi [Hz]
  T decay_rate;  ///< k / (2 rhoA) [1/s]
  T static_track_stiffness;  ///< 2 s / beta, point load over deflection [N/m]
  T total_mass;              ///< sum m_i + sum M_j [kg]
  T total_weight;            ///< total_mass * g [N]
};

template <typename T>
DerivedQuantities<T> Derive(const Parameters<T>& p) {
  using std::pow;
  using std::sqrt;
  const auto& veh = p.vehicle;
  const auto& l = veh.l;
  DerivedQuantities<T> d;
  d.EI = p.track.E * p.track.I;
  d.rhoA = p.track.rho * p.track.A;
  // Paper sec. 2.1 (below eq. 2).
  d.L[0] = l[4] + (l[0] + l[1]) / T(2.0);
  d.L[1] = l[4] - (l[0] + l[1]) / T(2.0);
  d.L[2] = -l[5] + (l[2] + l[3]) / T(2.0);
  d.L[3] = -l[5] - (l[2] + l[3]) / T(2.0);
  // The secondary acts at the midpoint of each bogie's two primary points,
  // directly below carbody point z5 (z6): docs/conventions.md.
  d.bogie_x[0] = l[4] - (l[0] - l[1]) / T(2.0);
  d.bogie_x[1] = -l[5] - (l[2] - l[3]) / T(2.0);
  d.beta = pow(p.track.s / (T(4.0) * d.EI), T(0.25));
  d.v_cr = pow(T(4.0) * p.track.s * d.EI / (d.rhoA * d.rhoA), T(0.25));
  d.alpha = p.v / d.v_cr;
  d.zeta = p.track.k / (T(2.0) * sqrt(p.track.s * d.rhoA));
  d.omega_cut = sqrt(p.track.s / d.rhoA);
  d.f_cut_hz = d.omega_cut / T(2.0 * kPi);
  d.decay_rate = p.track.k / (T(2.0) * d.rhoA);
  d.static_track_stiffness = T(2.0) * p.track.s / d.beta;
  d.total_mass = T(0.0);
  for (const T& x : veh.m) d.total_mass += x;
  for (const T& x : veh.M) d.total_mass += x;
  d.total_weight = d.total_mass * p.g;
  return d;
}

}  // namespace railid

#endif  // RAILID_PARAMS_PARAMETERS_H_
