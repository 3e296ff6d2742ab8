// SPDX-License-Identifier: MIT
// The `identify` command line. Subcommands live in one file each
// (<name>_command.h/.cc) and register themselves on the app; this is the only
// place that catches exceptions and maps them to exit codes:
//   0 success (and --help), 2 bad input or bad options, 3 internal error,
//   4 a result written but not valid, under --strict (output.h).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "batch_command.h"
#include "fit_command.h"
#include "frf_command.h"
#include "import_command.h"
#include "option_names.h"
#include "output.h"
#include "profile_command.h"
#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/names.h"
#include "simulate_command.h"
#include "spectrum_commands.h"
#include "static_command.h"
#include "sweep_command.h"
#include "tune_command.h"
#include "version.h"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 3;

// Options that any command may take, by the name the library gives them:
// MpiSession names "mpi" when the MPI library cannot run threads.
const railid::FieldFlags kProcessFlags = {{"mpi", "--mpi"}};

int InternalError(const std::string& message) {
  std::cerr << "identify: internal error (this is a bug in railid, please "
               "report it): "
            << message << "\n";
  return kExitInternalError;
}

// A first argument that is neither an option nor a subcommand: InputError
// with the closest subcommand ("fitt": did you mean fit?) or the list.
void CheckSubcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string given = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->check_name(given)) return;
    names.push_back(sub->get_name());
  }
  const std::string hint = railid::SuggestName(given, names);
  std::string list;
  for (const std::string& name : names)
    list += (list.empty() ? "" : ", ") + name;
  throw railid::InputError(
      "",
      "subcommand",
      "\"" + given + "\" is not a subcommand" +
          (hint.empty() ? "" : " (did you mean " + hint + "?)") +
          "; expected one of " + list);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    CLI::App app{
        "Hybrid vehicle-track model (Zobory, Zoller and Szabo 1997): exact "
        "moving-frame solution, identification and design",
        "identify"};
    app.require_subcommand(1);
    app.set_version_flag("--version",
                         railid::cli::VersionText,
                         "Version, commit, compiler and dependency versions");
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
      return "identify: error: " + std::string(e.what()) +
             "\nRun with --help for more information.\n";
    });
    railid::cli::AddStaticCommand(app);
    railid::cli::AddSpectrumCommands(app);
    railid::cli::AddFrfCommand(app);
    railid::cli::AddSimulateCommand(app);
    railid::cli::AddFitCommand(app);
    railid::cli::AddBatchCommand(app);
    railid::cli::AddProfileCommand(app);
    railid::cli::AddImportCommand(app);
    railid::cli::AddTuneCommand(app);
    railid::cli::AddSweepCommand(app);
    CheckSubcommand(app, argc, argv);
    try {
      app.parse(argc, argv);  // runs the chosen subcommand's callback
    } catch (const CLI::ParseError& e) {
      // --help arrives as a ParseError with exit code 0 and prints to stdout.
      app.exit(e, std::cout, std::cerr);
      return e.get_exit_code() == 0 ? 0 : kExitBadInput;
    }
    return 0;
  } catch (const railid::InputError& e) {
    std::cerr << "identify: error: "
              << railid::WithFlags(e, kProcessFlags).what() << "\n";
    return kExitBadInput;
  } catch (const railid::cli::ResultRejected& e) {
    std::cerr << "identify: " << e.what() << "\n";
    return railid::cli::kExitResultRejected;
  } catch (const railid::InternalError& e) {
    return InternalError(e.what());
  } catch (const std::exception& e) {
    return InternalError(e.what());
  } catch (...) {
    return InternalError("unknown exception");
  }
}
