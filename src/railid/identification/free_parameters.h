// SPDX-License-Identifier: MIT
// The parameters an identification frees: their bounds, their scaling and
// the map between paper values and the optimiser's normalised unknowns
// u in [0, 1] (docs/identification.md):
//   log scaling (lower bound > 0):  p = lo (hi / lo)^u,
//   linear scaling (lower bound 0): p = lo + (hi - lo) u.
// The global search works on this box directly; Ceres on the same u with
// bounds [0, 1], so that positive parameters are fitted in log space.
#ifndef RAILID_IDENTIFICATION_FREE_PARAMETERS_H_
#define RAILID_IDENTIFICATION_FREE_PARAMETERS_H_

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railid/params/parameters.h"

namespace railid {

/// Most parameters a fit may free at once (the Jet width is fixed per count).
inline constexpr int kMaxFreeParameters = 8;

/// The irregularity's offset against the record [m], freed by this name:
/// the wheels read the profile at x - dx_irregularity (positive = the
/// profile moved forward along the track). Not one of the paper's
/// parameters: it registers a profile and a force record positioned by
/// different systems (docs/identification.md, "Registration and speed").
inline constexpr char kProfileOffsetName[] = "dx_irregularity";
/// FreeParameter::index of the offset (no ParameterIndex).
inline constexpr int kProfileOffsetIndex = -2;
/// Default bounds of the offset [m] (also the registration search's range).
inline constexpr double kProfileOffsetRange = 10.0;
/// Default bounds of a freed speed: v (1 -+ this) [-].
inline constexpr double kSpeedRange = 0.03;

struct FreeParameter {
  std::string name;       ///< paper name ("s", "kH", ...) or the offset's
  int index = -1;         ///< ParameterIndex(name), or kProfileOffsetIndex
  double lower = 0.0;     ///< bound [SI unit of the parameter]
  double upper = 0.0;     ///< bound, > lower
  bool log_scale = true;  ///< lower > 0: fitted in log space
  const char* unit = "";  ///< SI unit, for messages and results

  /// Paper value for the normalised unknown u (any real u; [0, 1] is the box).
  template <typename T>
  T Value(const T& u) const {
    using std::exp;
    if (log_scale) return T(lower) * exp(u * std::log(upper / lower));
    return T(lower) + T(upper - lower) * u;
  }
  /// u for a paper value (clamped to the box).
  double Normalised(double value) const;
  /// dp/du at u [unit].
  double Slope(double u) const;
  /// Its value in `p` (the offset's is 0: the record's own registration).
  double ValueIn(const Parameters<double>& p) const;
};

/// Position of `name` in `free`, -1 if it is not free.
int FindFree(const std::vector<FreeParameter>& free, const std::string& name);

/// dx_irregularity at u [m] (0 when it is not free).
double ProfileOffsetAt(const std::vector<FreeParameter>& free, const double* u);

/// The free set of a fit, and the truth of a simulated record, when nothing
/// names one: s, k, sH, kH, the track and contact parameters a record informs.
const std::vector<std::string>& DefaultFreeParameters();

/// Built-in plausible bounds (docs/identification.md): s [1e6, 1e10] N/m^2,
/// k [1e2, 1e7] N s/m^2, sH [1e8, 1e11] N/m, kH [0, 1e6] N s/m, v
/// v (1 -+ kSpeedRange) (an odometer's speed is good to ~1 %),
/// dx_irregularity +- kProfileOffsetRange m; any other positive parameter
/// [value / 10, 10 value]. nullopt when there is no default (a zero-valued
/// parameter other than kH): the caller must give bounds.
std::optional<std::array<double, 2>> DefaultBounds(const std::string& name,
                                                   double value);

/// The free set in the given order. `bounds` override the defaults per name.
/// Errors (InputError at `where` of `file`): unknown or repeated names, more
/// than kMaxFreeParameters, geometry parameters (l1..l6: they move the
/// contact points, which the fit keeps fixed), bounds that are not
/// lower < upper, a non-positive lower bound for a parameter whose value
/// must be positive, or an initial value outside the bounds (reported, with
/// the value and the bounds).
std::vector<FreeParameter> MakeFreeParameters(
    const std::vector<std::string>& names,
    const std::vector<std::pair<std::string, std::array<double, 2>>>& bounds,
    const Parameters<double>& initial,
    const std::string& file,
    const std::string& where);

/// Writes the paper values for u into a copy of `base` (scalar type T); the
/// offset, not a paper parameter, is left out (ProfileOffsetAt).
template <typename T>
Parameters<T> ApplyFree(const Parameters<double>& base,
                        const std::vector<FreeParameter>& free,
                        const T* u) {
  Parameters<T> p = base.template Cast<T>();
  for (std::size_t m = 0; m < free.size(); ++m) {
    if (free[m].index >= 0)
      ParameterByIndex(p, free[m].index) = free[m].Value(u[m]);
  }
  return p;
}

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_FREE_PARAMETERS_H_
