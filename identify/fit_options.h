// SPDX-License-Identifier: MIT
// The fit options shared by `identify fit` and `identify batch` (--free,
// --method, --band, --loss, --algorithm, --evaluations, --seed, --bounds,
// --start, --sleeper-spacing): one definition and one mapping to FitOptions,
// so that a batch fits each dataset exactly as `identify fit` would.
#ifndef IDENTIFY_FIT_OPTIONS_H_
#define IDENTIFY_FIT_OPTIONS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "railid/identification/fit.h"

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

struct FitArguments {
  std::vector<std::string> free;  ///< --free: paper names
  std::string method;             ///< --method: local, global; "" automatic
  std::vector<double> band;       ///< --band F_LO,F_HI [Hz]; empty: dataset's
  std::string loss = "none";      ///< --loss: none, huber, cauchy
  std::string algorithm = "direct_l";  ///< --algorithm of the global search
  int evaluations = 400;               ///< --evaluations: global budget
  uint64_t seed = 1;                ///< --seed of stochastic global algorithms
  double sleeper_spacing = 0.6;     ///< --sleeper-spacing of the line test [m]
  std::vector<std::string> bounds;  ///< --bounds NAME=LOWER:UPPER
  std::vector<std::string> start;   ///< --start NAME=VALUE (dataset params)
};

/// Registers the options above on `cmd`, writing into `a`.
void AddFitArguments(CLI::App& cmd, FitArguments& a);

/// The FitOptions of `a` (no progress callback); InputError naming the
/// option when a value is invalid. --start is applied to the dataset
/// (LoadFitDataset), not here.
FitOptions ToFitOptions(const FitArguments& a);

}  // namespace railid::cli

#endif  // IDENTIFY_FIT_OPTIONS_H_
