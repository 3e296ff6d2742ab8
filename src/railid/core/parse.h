// SPDX-License-Identifier: MIT
// Numbers from text fields (CSV cells): the whole field or nothing, in the
// C locale, so that "1e5" reads the same on every machine and "5 m" is an
// error rather than 5.
#ifndef RAILID_CORE_PARSE_H_
#define RAILID_CORE_PARSE_H_

#include <string>

namespace railid {

/// Parses the whole of `field` as a double (std::from_chars, general format,
/// one optional leading '+'); "inf" and "nan" parse. False when `field` is
/// empty, has anything after the number, or is out of the range of a double
/// (then *out_of_range is true; otherwise it is set false).
bool ParseDouble(const std::string& field, double* x, bool* out_of_range);

}  // namespace railid

#endif  // RAILID_CORE_PARSE_H_
