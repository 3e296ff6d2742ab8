// SPDX-License-Identifier: MIT
// Numbers in messages: the shortest %g form with `significant` digits, so
// that 9.4e7 reads as "9.4e+07" and a message never shows 17 digits of noise.
#ifndef RAILID_CORE_FORMAT_H_
#define RAILID_CORE_FORMAT_H_

#include <cstdio>
#include <string>

namespace railid {

/// x as printf's "%.*g" with `significant` digits (what an ostream with
/// precision(significant) prints, too). 17 digits give the double back.
inline std::string FormatNumber(double x, int significant = 6) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, x);
  return buffer;
}

/// A length in a message: FormatNumber(x, significant) + " m".
inline std::string FormatMetres(double x, int significant = 6) {
  return FormatNumber(x, significant) + " m";
}

/// A name in a message, in double quotes: "s" (no escaping; for JSON string
/// literals see io/json_input.cc).
inline std::string Quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace railid

#endif  // RAILID_CORE_FORMAT_H_
