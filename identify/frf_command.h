// SPDX-License-Identifier: MIT
// `identify frf`: exact frequency responses to a harmonic rail irregularity
// (railid-frf/1).
#ifndef IDENTIFY_FRF_COMMAND_H_
#define IDENTIFY_FRF_COMMAND_H_

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

/// Options of `identify frf`.
struct FrfOptions {
  std::string params_path;          ///< --params: parameter-set file
  std::vector<double> frequencies;  ///< --freq: list of frequencies [Hz]
  double f_min = 0.0;               ///< --fmin [Hz] (with --fmax, --n)
  double f_max = 0.0;               ///< --fmax [Hz]
  int n = 0;                        ///< --n: linearly spaced points, fmin..fmax
  std::string out_path;             ///< --out ("" = stdout)
  std::vector<double> speed;        ///< --v [m/s] (empty: the set's v)
  bool quiet = false;               ///< -q: no summary on stderr
};

void AddFrfCommand(CLI::App& app);
void RunFrf(const FrfOptions& options);

}  // namespace railid::cli

#endif  // IDENTIFY_FRF_COMMAND_H_
