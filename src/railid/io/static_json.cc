// SPDX-License-Identifier: MIT
#include "railid/io/static_json.h"

#include <array>
#include <cmath>
#include <cstddef>

#include "railid/core/check.h"

namespace railid {
namespace {

using nlohmann::ordered_json;

double FiniteOutput(double x, const char* name) {
  RAILID_CHECK(std::isfinite(x), "static output " << name << " = " << x);
  return x;
}

template <std::size_t N>
ordered_json FiniteArray(const std::array<double, N>& x, const char* name) {
  ordered_json out = ordered_json::array();
  for (double xi : x) out.push_back(FiniteOutput(xi, name));
  return out;
}

}  // namespace

ordered_json StaticSolutionToJson(const StaticSolution<double>& sol,
                                  const Parameters<double>& p) {
  const DerivedQuantities<double> d = Derive(p);
  ordered_json out;
  out["format"] = kStaticFormat;
  out["units"] = {
      {"contact_force", "N"},
      {"rail_deflection", "m"},
      {"wheelset_displacement", "m"},
      {"body_points", "m"},
      {"bogie", {{"z0", "m"}, {"psi", "rad"}}},
      {"carbody", {{"z0", "m"}, {"psi", "rad"}}},
      {"total_weight", "N"},
      {"derived",
       {{"EI", "N m^2"},
        {"rhoA", "kg/m"},
        {"L", "m"},
        {"beta", "1/m"},
        {"v_cr", "m/s"},
        {"alpha", "1"},
        {"zeta", "1"},
        {"f_cut_hz", "Hz"},
        {"static_track_stiffness", "N/m"}}},
  };
  out["contact_force"] = FiniteArray(sol.contact_force, "contact_force");
  out["rail_deflection"] = FiniteArray(sol.rail_deflection, "rail_deflection");
  out["wheelset_displacement"] =
      FiniteArray(sol.wheelset_displacement, "wheelset_displacement");
  out["body_points"] = FiniteArray(sol.body_points, "body_points");
  out["bogie"]["z0"] = FiniteArray(sol.bogie_z0, "bogie.z0");
  out["bogie"]["psi"] = FiniteArray(sol.bogie_psi, "bogie.psi");
  out["carbody"]["z0"] = FiniteOutput(sol.carbody_z0, "carbody.z0");
  out["carbody"]["psi"] = FiniteOutput(sol.carbody_psi, "carbody.psi");
  out["total_weight"] = FiniteOutput(d.total_weight, "total_weight");
  ordered_json& derived = out["derived"];
  derived["EI"] = FiniteOutput(d.EI, "EI");
  derived["rhoA"] = FiniteOutput(d.rhoA, "rhoA");
  derived["L"] = FiniteArray(d.L, "L");
  derived["beta"] = FiniteOutput(d.beta, "beta");
  derived["v_cr"] = FiniteOutput(d.v_cr, "v_cr");
  derived["alpha"] = FiniteOutput(d.alpha, "alpha");
  derived["zeta"] = FiniteOutput(d.zeta, "zeta");
  derived["f_cut_hz"] = FiniteOutput(d.f_cut_hz, "f_cut_hz");
  derived["static_track_stiffness"] =
      FiniteOutput(d.static_track_stiffness, "static_track_stiffness");
  return out;
}

}  // namespace railid
