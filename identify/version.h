// SPDX-License-Identifier: MIT
// `identify --version`: what was built, from what, with what.
#ifndef RAILID_IDENTIFY_VERSION_H_
#define RAILID_IDENTIFY_VERSION_H_

#include <string>

namespace railid::cli {

/// Lines "identify (railid) 0.1.0", "commit ...", "compiler ...", and one
/// per dependency with the version its headers declare (Eigen, Ceres,
/// nlohmann-json, CLI11; NLopt's from its CMake package, which has no
/// version macros); no final newline.
std::string VersionText();

}  // namespace railid::cli

#endif  // RAILID_IDENTIFY_VERSION_H_
