// SPDX-License-Identifier: MIT
// The NLopt algorithms `identify tune` accepts by name (docs/design.md). A
// unit of its own so that the study loader can check a name without linking
// the search and its evaluation chain (the fuzz targets link the loaders
// alone, fuzz/CMakeLists.txt).
#ifndef RAILID_DESIGN_ALGORITHMS_H_
#define RAILID_DESIGN_ALGORITHMS_H_

#include <nlopt.hpp>
#include <string>

namespace railid {

struct TuneAlgorithm {
  const char* name;            ///< NLopt's name without the prefix, "GN_ISRES"
  nlopt::algorithm algorithm;  ///< NLopt's id
  bool constraints = false;    ///< handles nonlinear inequality constraints
};

/// The algorithm called `name`, or nullptr.
const TuneAlgorithm* FindTuneAlgorithm(const std::string& name);

/// Algorithms accepted by name, and whether each handles the constraints.
bool KnownAlgorithm(const std::string& name, bool* handles_constraints);

}  // namespace railid

#endif  // RAILID_DESIGN_ALGORITHMS_H_
