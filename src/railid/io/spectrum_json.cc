// SPDX-License-Identifier: MIT
#include "railid/io/spectrum_json.h"

#include <cmath>
#include <complex>
#include <string>

#include "railid/core/check.h"

namespace railid {
namespace {

using nlohmann::ordered_json;

constexpr char kLeftOfPinch[] =
    "zeros left of pinch_abscissa are not reported: there they depend on where "
    "the branch cuts are put (Kruse, Metrikine & Popp 1998)";

double Finite(double x, const char* name) {
  RAILID_CHECK(std::isfinite(x), name << " = " << x);
  return x;
}

ordered_json ComplexToJson(std::complex<double> z, const char* name) {
  return ordered_json::array({Finite(z.real(), name), Finite(z.imag(), name)});
}

// Non-finite abscissae (no pinch point) are written as null on purpose.
ordered_json Abscissa(double x) {
  return std::isfinite(x) ? ordered_json(x) : ordered_json();
}

ordered_json Region(const Rectangle& r) {
  return {{"re", {r.re_min, r.re_max}}, {"im", {r.im_min, r.im_max}}};
}

ordered_json ModeToJson(const CoupledMode& mode, bool with_shape) {
  ordered_json m;
  m["w"] = ComplexToJson(mode.w, "w");
  m["frequency_hz"] = Finite(mode.frequency_hz, "frequency_hz");
  m["damping_ratio"] = Finite(mode.damping_ratio, "damping_ratio");
  m["multiplicity"] = mode.multiplicity;
  m["cluster"] = mode.cluster;
  m["error_estimate"] = Finite(mode.error_estimate, "error_estimate");
  m["name"] = mode.name;
  if (!with_shape) return m;
  ordered_json shape;
  for (int d = 0; d < kVehicleDofs; ++d)
    shape[VehicleDofName(d)] = ComplexToJson(mode.shape[d], "shape");
  m["shape"] = shape;
  ordered_json force = ordered_json::array(), rail = ordered_json::array();
  for (int i = 0; i < 4; ++i) {
    force.push_back(ComplexToJson(mode.contact_force[i], "contact_force"));
    rail.push_back(ComplexToJson(mode.rail_deflection[i], "rail_deflection"));
  }
  m["contact_force"] = force;
  m["rail_deflection"] = rail;
  return m;
}

ordered_json SpectrumSummary(const Spectrum& s) {
  ordered_json out;
  out["region"] = Region(s.region);
  out["certified_count"] = s.certified_count;
  out["found_count"] = s.found_count;
  out["certified"] = s.certified;
  out["pinch_abscissa"] = Abscissa(s.pinch_abscissa);
  out["sign_abscissa"] = Abscissa(s.sign_abscissa);
  out["evaluations"] = s.evaluations;
  return out;
}

}  // namespace

ordered_json ModesToJson(const Spectrum& spectrum,
                         const Parameters<double>& p) {
  ordered_json out;
  out["format"] = kModesFormat;
  out["units"] = {
      {"w", "1/s (e^{wt}), [re, im]"},
      {"frequency_hz", "Hz (Im w / 2 pi)"},
      {"damping_ratio", "1 (-Re w / |w|)"},
      {"shape", "m or rad, normalised to 1 on the dominant coordinate"},
      {"contact_force", "N per unit shape"},
      {"rail_deflection", "m per unit shape"}};
  out["v"] = p.v;
  out["modes"] = ordered_json::array();
  for (const CoupledMode& mode : spectrum.modes)
    out["modes"].push_back(ModeToJson(mode, true));
  const ordered_json summary = SpectrumSummary(spectrum);
  for (const auto& [key, value] : summary.items()) out[key] = value;
  out["message"] = spectrum.message;
  out["left_of_pinch"] = kLeftOfPinch;
  return out;
}

ordered_json StabilityToJson(const StabilityResult& result) {
  ordered_json out;
  out["format"] = kStabilityFormat;
  out["points"] = ordered_json::array();
  for (const StabilityPoint& point : result.points) {
    ordered_json p = SpectrumSummary(point.spectrum);
    p["v"] = point.v;
    p["max_real_part"] = Abscissa(point.max_real_part);
    p["modes"] = ordered_json::array();
    for (const CoupledMode& mode : point.spectrum.modes)
      p["modes"].push_back(ModeToJson(mode, false));
    out["points"].push_back(p);
  }
  out["all_certified"] = result.all_certified;
  if (result.critical_speed) {
    out["critical_speed"] = *result.critical_speed;
    if (result.critical_mode)
      out["critical_mode"] = ModeToJson(*result.critical_mode, false);
    out["statement"] =
        "the least-damped mode reaches Re w = 0 at the critical speed";
  } else {
    out["critical_speed"] = nullptr;
    out["statement"] = "no mode reaches Re w = 0 in the speed range";
  }
  return out;
}

ordered_json FreeResponseToJson(const FreeResponse& r,
                                const Spectrum& spectrum) {
  ordered_json out;
  out["format"] = kFreeFormat;
  out["units"] = {{"time", "s"},
                  {"coordinates", "m (Z, z0), rad (psi)"},
                  {"contact_force", "N, compression positive"},
                  {"rail_deflection", "m at x_i = vt + L_i"}};
  out["time"] = r.time;
  ordered_json coordinates;
  for (int d = 0; d < kVehicleDofs; ++d) {
    ordered_json series = ordered_json::array();
    for (const auto& q : r.coordinates)
      series.push_back(Finite(q(d), "coordinate"));
    coordinates[VehicleDofName(d)] = series;
  }
  out["coordinates"] = coordinates;
  ordered_json force = ordered_json::array(), rail = ordered_json::array();
  for (int i = 0; i < 4; ++i) {
    ordered_json f = ordered_json::array(), z = ordered_json::array();
    for (std::size_t s = 0; s < r.time.size(); ++s) {
      f.push_back(Finite(r.contact_force[s][i], "contact_force"));
      z.push_back(Finite(r.rail_deflection[s][i], "rail_deflection"));
    }
    force.push_back(f);
    rail.push_back(z);
  }
  out["contact_force"] = force;
  out["rail_deflection"] = rail;
  out["modal_terms"] = r.modal_terms;
  out["initial_condition_residual"] =
      Finite(r.initial_condition_residual, "residual");
  out["spectrum"] = SpectrumSummary(spectrum);
  return out;
}

}  // namespace railid
