// SPDX-License-Identifier: MIT
// The track foundation below the rail (issue 17): the paper's single damped
// Winkler layer (s, k of TrackParameters), or the layered ballasted track
// smeared over the sleeper spacing: rail - pad - sleeper mass - ballast
// (- ballast mass - subgrade) on a rigid base. All values per metre of track,
// both rails, SI units; derivation of the published set in
// docs/parameters.md, equations in docs/model.md ("Layered track").
#ifndef RAILID_PARAMS_FOUNDATION_H_
#define RAILID_PARAMS_FOUNDATION_H_

#include <array>
#include <string>

namespace railid {

/// Which foundation model the track has.
enum class FoundationModel {
  kWinkler,    ///< one Kelvin layer s, k (paper eq. 2); the default
  kTwoLayer,   ///< pad, sleeper mass, ballast on a rigid base
  kThreeLayer  ///< pad, sleeper mass, ballast, ballast mass, subgrade
};

/// "winkler", "two_layer", "three_layer": the JSON spelling.
const char* FoundationModelName(FoundationModel model);

/// Number of mass layers between rail and base (0, 1, 2).
inline int MassLayerCount(FoundationModel model) {
  switch (model) {
    case FoundationModel::kWinkler:
      return 0;
    case FoundationModel::kTwoLayer:
      return 1;
    case FoundationModel::kThreeLayer:
      return 2;
  }
  return 0;
}

/// The layer values of a layered foundation (unused for kWinkler). Springs are
/// Kelvin elements K = s + k d/dt. Defaults: Zhai, Wang and Lin, JSV 270
/// (2004) 673, per rail seat x 2 rails / 0.6 m (docs/parameters.md).
template <typename T>
struct FoundationLayers {
  T s_pad = T(2.1666666666666667e8);       ///< pad stiffness [N/m^2]
  T k_pad = T(2.5e5);                      ///< pad damping [N s/m^2]
  T m_sleeper = T(418.33333333333333);     ///< sleeper mass [kg/m]
  T s_ballast = T(4.5916666666666667e8);   ///< ballast stiffness [N/m^2]
  T k_ballast = T(1.96e5);                 ///< ballast damping [N s/m^2]
  T m_ballast = T(1771.3333333333333);     ///< ballast mass [kg/m]
  T s_subgrade = T(2.5833333333333333e8);  ///< subgrade stiffness [N/m^2]
  T k_subgrade = T(1.0383333333333333e5);  ///< subgrade damping [N s/m^2]
};

/// Number of layer values (s_pad ... k_subgrade).
inline constexpr int kNumFoundationParameters = 8;

/// Metadata of one layer value, in FoundationLayers order.
struct FoundationParameterInfo {
  const char* name;         ///< JSON key under /track/foundation ("s_pad")
  const char* unit;         ///< SI unit
  const char* description;  ///< one line
  bool positive;            ///< true: > 0 required; false: >= 0 (dampers)
  /// Fewest mass layers of a model that uses it (1: two_layer and up).
  int min_mass_layers;
};

/// The 8 layer values, s_pad first.
const std::array<FoundationParameterInfo, kNumFoundationParameters>&
FoundationParameterTable();

/// Whether `model` has layer value `index` (0..7).
inline bool FoundationUses(FoundationModel model, int index) {
  return MassLayerCount(model) >=
         FoundationParameterTable()[index].min_mass_layers;
}

/// Calls f(index, value&) for the 8 layer values in table order.
template <typename T, typename F>
void ForEachFoundationParameter(FoundationLayers<T>& layers, F&& f) {
  int i = 0;
  for (T* x : {&layers.s_pad,
               &layers.k_pad,
               &layers.m_sleeper,
               &layers.s_ballast,
               &layers.k_ballast,
               &layers.m_ballast,
               &layers.s_subgrade,
               &layers.k_subgrade}) {
    f(i++, *x);
  }
}
template <typename T, typename F>
void ForEachFoundationParameter(const FoundationLayers<T>& layers, F&& f) {
  ForEachFoundationParameter(
      const_cast<FoundationLayers<T>&>(layers),
      [&f](int i, T& x) { f(i, static_cast<const T&>(x)); });
}

}  // namespace railid

#endif  // RAILID_PARAMS_FOUNDATION_H_
