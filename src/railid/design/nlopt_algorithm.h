// SPDX-License-Identifier: MIT
// NLopt's ids of the algorithms in algorithms.h: for the search (tune.cc)
// alone; not installed, so that no public header names NLopt.
#ifndef RAILID_DESIGN_NLOPT_ALGORITHM_H_
#define RAILID_DESIGN_NLOPT_ALGORITHM_H_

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

}  // namespace railid

#endif  // RAILID_DESIGN_NLOPT_ALGORITHM_H_
