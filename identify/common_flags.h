// SPDX-License-Identifier: MIT
// The flags every command spells the same way: -q (nothing on stderr but
// errors), -v (every progress line), --v (the speed, overriding the
// parameter set's v).
#ifndef RAILID_IDENTIFY_COMMON_FLAGS_H_
#define RAILID_IDENTIFY_COMMON_FLAGS_H_

#include <vector>

#include "railid/params/parameters.h"

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

/// Adds -q,--quiet to `cmd`.
void AddQuietFlag(CLI::App* cmd, bool* quiet);

/// Adds -q,--quiet and -v,--verbose (progress lines unthrottled) to `cmd`.
void AddQuietVerboseFlags(CLI::App* cmd, bool* quiet, bool* verbose);

/// Adds --v SPEED [m/s], which overrides the parameter set's v.
void AddSpeedOption(CLI::App* cmd, std::vector<double>* speed);

/// `p` with v = speed[0] when --v was given; InputError at "--v" unless it
/// is in (0, 1e4) m/s.
Parameters<double> WithSpeed(Parameters<double> p,
                             const std::vector<double>& speed);

}  // namespace railid::cli

#endif  // RAILID_IDENTIFY_COMMON_FLAGS_H_
