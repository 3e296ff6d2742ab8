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

/// `s` with its ASCII letters in lower case (header names, unit words).
std::string AsciiLower(std::string s);

/// What `name` may have meant, for a "did you mean ...?" message: when
/// `name` is two candidates written together ("EI" for E and I, "rhoA"),
/// both ("E and I"); else the ClosestName; else the candidates tied at the
/// smallest plausible edit distance, at most three ("sH or kH"); "" when
/// nothing is close.
std::string SuggestName(const std::string& name,
                        const std::vector<std::string>& candidates);

}  // namespace railid

#endif  // RAILID_CORE_NAMES_H_
