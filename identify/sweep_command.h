// SPDX-License-Identifier: MIT
// `identify sweep`: every quantity of a design study on a 1-D or 2-D grid
// of its variables, in parallel (railid-sweep/1 out), docs/design.md.
#ifndef IDENTIFY_SWEEP_COMMAND_H_
#define IDENTIFY_SWEEP_COMMAND_H_

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

void AddSweepCommand(CLI::App& app);

}  // namespace railid::cli

#endif  // IDENTIFY_SWEEP_COMMAND_H_
