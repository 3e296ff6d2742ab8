// SPDX-License-Identifier: MIT
#include "railid/io/response_json.h"

#include <cmath>

#include "railid/core/check.h"

namespace railid {
namespace {

using nlohmann::ordered_json;

ordered_json ComplexToJson(std::complex<double> z) {
  RAILID_CHECK(std::isfinite(z.real()) && std::isfinite(z.imag()),
               "frf value " << z);
  return ordered_json::array({z.real(), z.imag()});
}

template <typename Array>
ordered_json ComplexArray(const Array& values) {
  ordered_json out = ordered_json::array();
  for (const auto& z : values) out.push_back(ComplexToJson(z));
  return out;
}

}  // namespace

ordered_json FrequencyResponsesToJson(
    const std::vector<FrequencyResponse>& responses,
    const Parameters<double>& p) {
  ordered_json out;
  out["format"] = kFrfFormat;
  out["units"] = {{"frequency_hz", "Hz"},
                  {"contact_force",
                   "N per m of irregularity, [re, im], compression positive"},
                  {"rail_deflection", "m per m at x_i = vt + L_i, [re, im]"},
                  {"carbody_acceleration",
                   "m/s^2 per m at the carbody centre, downward, [re, im]"}};
  out["convention"] =
      "irregularity r(x) = Re{e^{i kappa x}}, kappa = 2 pi f / v, positive "
      "downward; "
      "response X(t) = Re{H e^{i 2 pi f t}} for x0 = 0 (wheel i sees e^{i "
      "kappa L_i})";
  out["v"] = p.v;
  ordered_json f = ordered_json::array(), force = ordered_json::array(),
               rail = ordered_json::array(), accel = ordered_json::array();
  for (const FrequencyResponse& r : responses) {
    RAILID_CHECK(r.ok, "response at " << r.frequency_hz << " Hz not computed");
    f.push_back(r.frequency_hz);
    force.push_back(ComplexArray(r.contact_force));
    rail.push_back(ComplexArray(r.rail_deflection));
    accel.push_back(ComplexToJson(r.carbody_acceleration));
  }
  out["frequency_hz"] = f;
  out["contact_force"] = force;
  out["rail_deflection"] = rail;
  out["carbody_acceleration"] = accel;
  return out;
}

}  // namespace railid
