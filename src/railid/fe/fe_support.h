// SPDX-License-Identifier: MIT
// Track support of the finite-element engine (docs/fe-engine.md): either a
// continuous damped Winkler foundation (s, k per metre, as in the paper) or
// discrete rail seats every `spacing` metres (rail pad spring/damper,
// sleeper mass, ballast mass with its spring/damper, subgrade spring/damper).
// Values may vary along the track in segments [x_start, x_end).
//
// railid's beam is both rails together, so a rail seat here is both rail
// seats of one sleeper: the defaults are Zhai (2004)'s per-rail values
// doubled (pad 6.5e7 N/m, 7.5e4 N s/m; half-sleeper 125.5 kg; ballast
// 531.4 kg, 1.3775e8 N/m, 5.88e4 N s/m; subgrade 7.75e7 N/m, 3.115e4 N s/m).
//
// File format "railid-fe-support/1" (read strictly by io/fe_support_json.h):
//
//   {"format": "railid-fe-support/1", "type": "discrete",
//    "spacing": 0.6, "offset": 0.0,                        // m (discrete)
//    "default": {"pad_stiffness": 1.3e8, ...},             // optional
//    "segments": [{"x_start": 100, "x_end": 160,           // m
//                  "ballast_stiffness": 1.0e8}]}           // optional
//
// Continuous files use "s" [N/m^2] and "k" [N s/m^2] (defaults: the
// parameter set's); every value key is optional in "default" and in a
// segment (absent keys take the default block's value).
#ifndef RAILID_FE_FE_SUPPORT_H_
#define RAILID_FE_FE_SUPPORT_H_

#include <string>
#include <vector>

#include "railid/params/parameters.h"

namespace railid {

inline constexpr const char* kFeSupportFormat = "railid-fe-support/1";

enum class FeSupportType { kContinuous, kDiscrete };

/// "continuous" or "discrete".
const char* ToString(FeSupportType type);

/// Continuous damped Winkler foundation, both rails together.
struct WinklerValues {
  double s = 1.0e8;  ///< foundation stiffness [N/m^2]
  double k = 1.0e5;  ///< foundation viscous damping [N s/m^2]
};

/// One sleeper with both rail seats (twice Zhai's per-rail values).
struct RailSeatValues {
  double pad_stiffness = 1.3e8;        ///< rail pads k_p [N/m]
  double pad_damping = 1.5e5;          ///< rail pads c_p [N s/m]
  double sleeper_mass = 251.0;         ///< sleeper m_s [kg]
  double ballast_mass = 1062.8;        ///< ballast under the sleeper [kg]
  double ballast_stiffness = 2.755e8;  ///< ballast k_b [N/m]
  double ballast_damping = 1.176e5;    ///< ballast c_b [N s/m]
  double subgrade_stiffness = 1.55e8;  ///< subgrade k_f [N/m]
  double subgrade_damping = 6.23e4;    ///< subgrade c_f [N s/m]
};

/// Support values on [x_start, x_end) (global track position).
struct FeSegment {
  double x_start = 0.0;   ///< [m]
  double x_end = 0.0;     ///< [m], > x_start
  WinklerValues winkler;  ///< used by a continuous support
  RailSeatValues seat;    ///< used by a discrete support
};

struct FeSupport {
  FeSupportType type = FeSupportType::kContinuous;
  WinklerValues winkler;  ///< continuous: values outside every segment
  RailSeatValues seat;    ///< discrete: values outside every segment
  double spacing = 0.6;   ///< discrete: sleeper spacing a [m]
  double offset = 0.0;    ///< discrete: one sleeper sits at x = offset [m]
  /// Sorted by x_start, non-overlapping.
  std::vector<FeSegment> segments;
  std::string file;  ///< where it was loaded from ("" when built)

  /// Index of the segment holding x, or -1 (the defaults).
  int SegmentAt(double x) const;
  /// Foundation values at x (continuous).
  const WinklerValues& WinklerAt(double x) const;
  /// Rail-seat values at x (discrete).
  const RailSeatValues& SeatAt(double x) const;
  /// Support stiffness per metre that the rail feels at high frequency:
  /// s (continuous) or k_p / a (discrete), the largest over the segments,
  /// for the mesh rule [N/m^2].
  double RailStiffnessPerMetre() const;
  /// Static support stiffness per metre: s, or the series k_p, k_b, k_f
  /// per spacing (the smallest over the segments) [N/m^2].
  double StaticStiffnessPerMetre() const;
};

/// The paper's foundation: s, k of the parameter set everywhere.
FeSupport ContinuousSupport(const Parameters<double>& p);

/// Discrete supports with the (doubled) Zhai defaults every 0.6 m.
FeSupport DiscreteSupport();

}  // namespace railid

#endif  // RAILID_FE_FE_SUPPORT_H_
