// SPDX-License-Identifier: MIT
// Shared by the subcommands: results go to stdout or, with --out, atomically
// to a file that must not be one of the inputs.
#ifndef IDENTIFY_OUTPUT_H_
#define IDENTIFY_OUTPUT_H_

#include <stdexcept>
#include <string>
#include <vector>

namespace railid::cli {

/// Exit code of a command that ran and wrote its result, but whose result
/// is not valid (a fit that did not explain its record, a simulation whose
/// contact went tensile) under --strict.
inline constexpr int kExitResultRejected = 4;

/// Thrown by a command under --strict after its result was written; main
/// prints the message and exits with kExitResultRejected.
class ResultRejected : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws InputError before any work when `out_path` is one of `inputs`.
void CheckOutputPath(const std::string& out_path,
                     const std::vector<std::string>& inputs);

/// Writes `text` to stdout ("" out_path) or atomically to out_path.
void WriteResult(const std::string& text, const std::string& out_path);

/// Throws InputError naming `option` unless lo < x < hi (x finite).
void RequireInRange(double x,
                    double lo,
                    double hi,
                    const std::string& option,
                    const std::string& expected);

}  // namespace railid::cli

#endif  // IDENTIFY_OUTPUT_H_
