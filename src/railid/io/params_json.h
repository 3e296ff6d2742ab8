// SPDX-License-Identifier: MIT
// Parameter-set files (datasets/params/*.json): the paper's 43 parameters in
// SI units, grouped as
//
//   {"track":   {"rho", "A", "I", "E", "s", "k"},
//    "vehicle": {"l1".."l6", "h1".."h3", "m1".."m4", "M1".."M3",
//                "Theta1".."Theta3", "s1".."s6", "k1".."k6", "a1".."a3"},
//    "contact": {"sH", "kH"},
//    "v": speed, "g": gravity (optional, default 9.81)}
//
// Names, groups, units and sign constraints come from railid::ParameterTable().
// Every key is required (except g) and no other key is allowed, so that a
// typo can never leave a parameter at a silent default.
#ifndef RAILID_IO_PARAMS_JSON_H_
#define RAILID_IO_PARAMS_JSON_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "railid/io/json_input.h"
#include "railid/params/parameters.h"

namespace railid {

/// Reads and validates a parameter-set file. Throws InputError naming `path`,
/// the JSON pointer, the value and the expected value with its unit.
Parameters<double> LoadParametersFile(const std::string& path);

/// Parses and validates the text of a parameter-set file; `file` labels the
/// errors. LoadParametersFile is this on the file's bytes.
Parameters<double> ParametersFromText(const std::string& text,
                                      const std::string& file);

/// Validates a parsed parameter set; `file` labels the errors. Beyond the
/// per-value checks, the bogies must not overlap: l5 + l6 > (l1+l2+l3+l4)/2,
/// i.e. the contact offsets satisfy L1 > L2 > L3 > L4; and the products the
/// model forms (EI, rhoA, v_cr, rhoA v^2, weight, ...) must stay finite and
/// non-zero in double precision (E = I = 1e300 is rejected, not solved).
Parameters<double> ParametersFromJson(const nlohmann::json& j,
                                      const std::string& file);

/// As above for a parameter set embedded at `pointer` of `file` (the
/// "params" block of a dataset: "/params"). Every error's JSON pointer, and
/// every pointer its message mentions, starts with `pointer`; with "" this is
/// exactly the overload above.
Parameters<double> ParametersFromJson(const nlohmann::json& j,
                                      const std::string& file,
                                      const std::string& pointer);

/// The same layout, keys in the paper's order, g included; numbers are
/// written in shortest round-trip form, so ParametersFromJson gives back
/// exactly `p`. All values must be finite (RAILID_CHECK).
nlohmann::ordered_json ParametersToJson(const Parameters<double>& p);

/// `p` with "name=value" assignments applied (paper names, SI units), each
/// checked as the file loader checks it. Errors are InputErrors at `option`
/// ("--set") naming the assignment; the result is validated as a whole.
Parameters<double> ApplyParameterOverrides(
    const Parameters<double>& p,
    const std::vector<std::string>& assignments,
    const std::string& option);

/// The NumberSpec of the parameter at `pointer` ("/vehicle/m2", "/g"), or
/// nullopt; lets the parser word an overflowing number with its unit.
std::optional<NumberSpec> ParameterSpecAt(const std::string& pointer);

}  // namespace railid

#endif  // RAILID_IO_PARAMS_JSON_H_
