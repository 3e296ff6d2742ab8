// SPDX-License-Identifier: MIT
// `identify profile`: track stiffness and damping (and contact parameters)
// along the line, one fit per window of a long record (railid-dataset/1 in,
// railid-line-profile/1 out; docs/profiles.md).
#ifndef IDENTIFY_PROFILE_COMMAND_H_
#define IDENTIFY_PROFILE_COMMAND_H_

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

void AddProfileCommand(CLI::App& app);

}  // namespace railid::cli

#endif  // IDENTIFY_PROFILE_COMMAND_H_
