// SPDX-License-Identifier: MIT
// `identify tune`: NLopt search of a railid-study/1 design study
// (railid-tune/1 out), docs/design.md.
#ifndef IDENTIFY_TUNE_COMMAND_H_
#define IDENTIFY_TUNE_COMMAND_H_

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

void AddTuneCommand(CLI::App& app);

/// Writes `result_text` to DIR/<name>.json and runs tools/plot_study.py on
/// it into DIR (shared by tune and sweep); InputError("--plot") on failure.
void PlotStudyResult(const std::string& plot_dir,
                     const std::string& name,
                     const std::string& result_text);

}  // namespace railid::cli

#endif  // IDENTIFY_TUNE_COMMAND_H_
