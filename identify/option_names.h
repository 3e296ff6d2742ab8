// SPDX-License-Identifier: MIT
// The library names a bad option by the field of its options struct
// (InputError::where() == "rate_hz"); the command line names it by its flag.
// Each command keeps its field -> flag table and rethrows through WithFlags,
// so that no flag name lives below identify/ (docs/architecture.md).
#ifndef RAILID_IDENTIFY_OPTION_NAMES_H_
#define RAILID_IDENTIFY_OPTION_NAMES_H_

#include <string>
#include <utility>
#include <vector>

#include "railid/core/error.h"

namespace railid {

/// A field name and the flag that sets it: {"rate_hz", "--rate"}.
using FieldFlags = std::vector<std::pair<std::string, std::string>>;

/// `error` with where() replaced by the flag of its field, when the error is
/// not from a file and its where() is a field of `field_to_flag`; otherwise
/// `error` unchanged.
InputError WithFlags(const InputError& error, const FieldFlags& field_to_flag);

}  // namespace railid

#endif  // RAILID_IDENTIFY_OPTION_NAMES_H_
