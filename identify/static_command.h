// SPDX-License-Identifier: MIT
// `identify static --params P.json [--out F.json] [-q]`: the static solution
// (contact forces, rail deflections, displacements) of one parameter set,
// written as railid-static/1 JSON to stdout or atomically to --out.
#ifndef IDENTIFY_STATIC_COMMAND_H_
#define IDENTIFY_STATIC_COMMAND_H_

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace railid::cli {

/// Options of `identify static`.
struct StaticOptions {
  /// --params: the parameter-set file (JSON, datasets/params layout).
  std::string params_path;
  /// --out: the output file, replaced atomically; "" writes to stdout.
  std::string out_path;
  /// -q: no human-readable summary on stderr.
  bool quiet = false;
  /// --v: the speed [m/s] instead of the parameter set's (empty: its v).
  std::vector<double> speed;
};

/// Registers the `static` subcommand on `app`; it runs RunStatic when chosen.
void AddStaticCommand(CLI::App& app);

/// Runs the command. Throws InputError for bad input; prints nothing to
/// stdout (nor creates --out) unless the whole computation succeeded.
void RunStatic(const StaticOptions& options);

}  // namespace railid::cli

#endif  // IDENTIFY_STATIC_COMMAND_H_
