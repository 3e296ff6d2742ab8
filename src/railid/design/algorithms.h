// SPDX-License-Identifier: MIT
// The NLopt algorithms `identify tune` accepts by name (docs/design.md). A
// unit of its own so that the study loader can check a name without linking
// the search and its evaluation chain (the fuzz targets link the loaders
// alone, fuzz/CMakeLists.txt). NLopt's ids are in nlopt_algorithm.h, which
// only the search includes, so that NLopt stays private to the library.
#ifndef RAILID_DESIGN_ALGORITHMS_H_
#define RAILID_DESIGN_ALGORITHMS_H_

#include <string>

namespace railid {

/// Whether `name` is an algorithm accepted by name, and if so whether it
/// handles the nonlinear inequality constraints.
bool KnownAlgorithm(const std::string& name, bool* handles_constraints);

}  // namespace railid

#endif  // RAILID_DESIGN_ALGORITHMS_H_
