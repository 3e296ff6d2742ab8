// SPDX-License-Identifier: MIT
// The fit options shared by `identify fit` and `identify batch` (--free,
// --method, --band, --loss, --algorithm, --evaluations, --seed, --bounds,
// --start, --sleeper-spacing, --no-check): one definition and one mapping to
// FitOptions, so that a batch fits each dataset exactly as `identify fit`
// would.
#ifndef IDENTIFY_FIT_OPTIONS_H_
#define IDENTIFY_FIT_OPTIONS_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "option_names.h"
#include "railid/core/error.h"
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
  bool no_check = false;  ///< --no-check: skip the plausibility checks
};

/// Registers --no-check (skip the plausibility checks of
/// coupled/plausibility.h; the result records it) on `cmd`, writing `flag`.
/// `import`, `fit`, `batch` and `profile` share it.
void AddNoCheckFlag(CLI::App& cmd, bool& flag);

/// Registers the options above on `cmd`, writing into `a`.
void AddFitArguments(CLI::App& cmd, FitArguments& a);

/// The FitOptions of `a` (no progress callback); InputError naming the
/// option when a value is invalid. --start is applied to the dataset
/// (LoadFitDataset), not here.
FitOptions ToFitOptions(const FitArguments& a);

/// The --band argument: nullopt when not given; InputError (--band) unless
/// two frequencies 0 <= F_LO < F_HI [Hz].
std::optional<std::array<double, 2>> BandArgument(
    const std::vector<double>& band);

/// The fields of FitOptions (and LoadFitDataset's "start") with the flags
/// above that set them.
const FieldFlags& FitFieldFlags();

/// f(), an InputError naming a field of `field_to_flag` renamed to its flag.
template <typename F>
auto CallWithFlags(const FieldFlags& field_to_flag, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw WithFlags(e, field_to_flag);
  }
}

/// CallWithFlags(FitFieldFlags(), f).
template <typename F>
auto WithFitFlags(F&& f) -> decltype(f()) {
  return CallWithFlags(FitFieldFlags(), std::forward<F>(f));
}

}  // namespace railid::cli

#endif  // IDENTIFY_FIT_OPTIONS_H_
