// SPDX-License-Identifier: MIT
// "Did you mean" for names given by people (parameter names, JSON keys,
// option values).
#ifndef RAILID_CORE_NAMES_H_
#define RAILID_CORE_NAMES_H_

#include <string>
#include <vector>

namespace railid {

/// The candidate closest to `name` in edit distance (ignoring case), when it
/// is a plausible typo and the single best; "" otherwise.
std::string ClosestName(const std::string& name,
                        const std::vector<std::string>& candidates);

}  // namespace railid

#endif  // RAILID_CORE_NAMES_H_
