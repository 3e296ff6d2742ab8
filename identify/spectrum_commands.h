// SPDX-License-Identifier: MIT
// `identify modes`, `identify stability` and `identify free`: the certified
// spectrum of the hybrid system, its root locus versus speed, and the
// paper's closed-form free response (docs/spectrum.md).
#ifndef IDENTIFY_SPECTRUM_COMMANDS_H_
#define IDENTIFY_SPECTRUM_COMMANDS_H_

#include <limits>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

/// Options shared by the three commands.
struct RegionOptions {
  /// --params: the parameter-set file.
  std::string params_path;
  /// --fmax: upper end of the frequency band searched [Hz].
  double fmax_hz = 250.0;
  /// --re-min / --re-max: real-part limits of the region [1/s]; NaN = default.
  double re_min = std::numeric_limits<double>::quiet_NaN();
  double re_max = std::numeric_limits<double>::quiet_NaN();
  /// --out: result file ("" = stdout).
  std::string out_path;
  /// -q: no summary on stderr.
  bool quiet = false;
  /// --v: the speed [m/s] instead of the parameter set's (empty: its v).
  std::vector<double> speed;
};

/// Options of `identify stability`.
struct StabilityCommandOptions {
  RegionOptions region;
  double v_min = 0.0;    ///< --vmin [m/s]
  double v_max = 100.0;  ///< --vmax [m/s]
  int steps = 11;        ///< --steps, speeds on the grid
  bool verbose = false;  ///< -v: a progress line per speed
};

/// Options of `identify free`.
struct FreeCommandOptions {
  RegionOptions region;
  std::string initial_path;  ///< --initial: railid-initial/1 file
  double duration = 1.0;     ///< --duration [s]
  double rate = 1000.0;      ///< --rate: samples per second [Hz]
};

void AddSpectrumCommands(CLI::App& app);

void RunModes(const RegionOptions& options);
void RunStability(const StabilityCommandOptions& options);
void RunFree(const FreeCommandOptions& options);

}  // namespace railid::cli

#endif  // IDENTIFY_SPECTRUM_COMMANDS_H_
