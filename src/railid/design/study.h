// SPDX-License-Identifier: MIT
// A suspension design study (railid-study/1, docs/study-format.md): a base
// parameter set, design variables that each tie one or more of the paper's
// parameters to one value, an objective built from design quantities
// (quantities.h), constraints on quantities, the speeds at which the
// speed-dependent quantities are evaluated, and the NLopt algorithm.
// Immutable once loaded (io/study_json.h validates it).
#ifndef RAILID_DESIGN_STUDY_H_
#define RAILID_DESIGN_STUDY_H_

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "railid/irregularity/spectra.h"
#include "railid/params/parameters.h"

namespace railid {

/// What a design quantity measures (docs/design.md gives the formulas). Each
/// kind has its row(s) in QuantityTable() (quantity_table.h) and its
/// evaluation function (quantity_functions.h).
enum class QuantityKind {
  kMinDampingRatio,   ///< least damping ratio over the band and speeds [-]
  kCriticalSpeed,     ///< first speed where max Re w reaches 0 [m/s]
  kWheelForceRms,     ///< sqrt(mean over wheels of sigma_F^2) [N]
  kWheelForceMaxRms,  ///< max over wheels of sigma_F [N]
  kCarbodyAccelerationRms,  ///< carbody acceleration rms [m/s^2]
  kModalFrequency,          ///< Im w / 2 pi of the lowest mode of a name [Hz]
  kStaticSuspensionDeflection,  ///< largest static spring compression [m]
};

/// Where the carbody acceleration is taken.
enum class CarbodyPosition {
  kCentre,  ///< z03
  kBogie1,  ///< carbody point z5 above the leading bogie
  kBogie2,  ///< carbody point z6 above the trailing bogie
  kMax,     ///< the largest of the three
};

/// Which static spring compression.
enum class SuspensionStage {
  kPrimary,    ///< max over s1..s4 of z_i - Z_i
  kSecondary,  ///< max over s5, s6 of z_5 - (z_1 + z_2)/2, ...
  kTotal,      ///< max over bogies of z_5 - (Z_1 + Z_2)/2, ...
};

/// One quantity with its settings (each kind reads only its own fields).
struct QuantitySpec {
  std::string name;  ///< as written in the study ("carbody_bounce_hz")
  QuantityKind kind = QuantityKind::kMinDampingRatio;
  /// kModalFrequency: the mode name ("carbody_bounce", spectrum.h).
  std::string mode_name;
  /// Modes counted (min_damping_ratio, modal frequencies) or the frequency
  /// band of the forced quantities, intersected with the irregularity's
  /// wavelength band mapped to f = v / lambda [Hz].
  std::array<double, 2> band_hz{0.0, 250.0};
  /// Evaluate at this speed only [m/s]; nullopt: at every study speed.
  std::optional<double> speed;
  /// kCriticalSpeed: the searched range and grid (spectrum/stability.h).
  double v_min = 0.0;
  double v_max = 1000.0;
  int steps = 11;
  /// Forced quantities: the spatial irregularity PSD, its wavelength band
  /// [m] and a scale factor on the PSD [-].
  IrregularitySpectrum spectrum = IrregularitySpectrum::kGermanLow;
  double wavelength_min = 0.5;
  double wavelength_max = 80.0;
  double psd_scale = 1.0;
  /// Quadrature points of the PSD integral (Simpson in log f, odd).
  int points = 1201;
  /// kCarbodyAccelerationRms.
  CarbodyPosition position = CarbodyPosition::kMax;
  bool wb_weighting = false;  ///< EN 12299 / ISO 2631-4 W_b filter
  /// kStaticSuspensionDeflection.
  SuspensionStage stage = SuspensionStage::kTotal;
};

/// A design variable: one value written to every parameter of `set`.
struct DesignVariable {
  std::string name;              ///< the study's key ("primary_k")
  std::vector<int> parameters;   ///< indices into p (ParameterIndex)
  std::array<double, 2> bounds;  ///< [lower, upper] in the parameters' unit
  bool log_scale = false;        ///< search in log x (bounds > 0)
  double start = 0.0;            ///< starting value (inside the bounds)
  std::string unit;              ///< the parameters' SI unit
};

/// One term of the objective: weight * quantity.
struct ObjectiveTerm {
  QuantitySpec quantity;
  double weight = 1.0;  ///< [objective unit per quantity unit]
};

struct Objective {
  bool maximize = true;
  std::vector<ObjectiveTerm> terms;  ///< summed; one term: just the quantity
};

/// min <= quantity <= max at every evaluated speed (either bound optional).
struct DesignConstraint {
  QuantitySpec quantity;
  std::optional<double> min;
  std::optional<double> max;
};

struct AlgorithmSpec {
  std::string name = "GN_ISRES";  ///< as NLopt spells it
  int max_evaluations = 2000;     ///< objective evaluations
  uint64_t seed = 1;              ///< nlopt::srand (stochastic algorithms)
  double xtol_rel = 1e-6;         ///< relative tolerance on the variables
  int population = 0;             ///< ISRES population (0: NLopt's default)
  /// Optional local refinement from the best point (LN_COBYLA, LN_BOBYQA).
  std::string refine;
  int refine_evaluations = 0;  ///< its budget
};

struct Study {
  std::string file;         ///< where it was loaded from
  std::string description;  ///< free text
  Parameters<double> params;
  std::vector<DesignVariable> variables;  ///< in the file's key order
  Objective objective;
  std::vector<DesignConstraint> constraints;
  std::vector<double> speeds;  ///< [m/s], > 0
  AlgorithmSpec algorithm;
};

/// `study.params` with variable i set to x[i] on every parameter of its set.
Parameters<double> ApplyVariables(const Study& study,
                                  const std::vector<double>& x);

/// The variables' starting values.
std::vector<double> StartingPoint(const Study& study);

/// The kind's name in QuantityTable() for messages and output
/// ("wheel_force_rms"); modal frequencies give "<mode_name>_hz".
std::string QuantityName(const QuantitySpec& spec);

}  // namespace railid

#endif  // RAILID_DESIGN_STUDY_H_
