// SPDX-License-Identifier: MIT
#include "fit_options.h"

#include <CLI/CLI.hpp>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "railid/core/error.h"
#include "railid/data/band.h"

namespace railid::cli {
namespace {

// The band's own check, before the record's sample rate is known.
constexpr double kNoRecord = std::numeric_limits<double>::infinity();

// "s=1e7:1e9" -> ("s", {1e7, 1e9}).
std::pair<std::string, std::array<double, 2>> ParseBound(
    const std::string& text) {
  const std::size_t eq = text.find('='), colon = text.find(':');
  const auto fail = [&] {
    throw InputError("",
                     "--bounds",
                     "\"" + text +
                         "\": expected NAME=LOWER:UPPER in the parameter's SI "
                         "unit, e.g. s=1e7:1e9");
  };
  if (eq == std::string::npos || colon == std::string::npos || colon < eq)
    fail();
  std::array<double, 2> b{};
  try {
    std::size_t used = 0;
    const std::string lo = text.substr(eq + 1, colon - eq - 1);
    const std::string hi = text.substr(colon + 1);
    b[0] = std::stod(lo, &used);
    if (used != lo.size()) fail();
    b[1] = std::stod(hi, &used);
    if (used != hi.size()) fail();
  } catch (const std::logic_error&) {
    fail();
  }
  return {text.substr(0, eq), b};
}

}  // namespace

void AddNoCheckFlag(CLI::App& cmd, bool& flag) {
  cmd.add_flag("--no-check",
               flag,
               "Skip the plausibility checks (mean force against the static "
               "wheel load, irregularity size; they name a likely kN / mm "
               "unit mistake); recorded in the result");
}

void AddFitArguments(CLI::App& cmd, FitArguments& a) {
  cmd.add_option(
         "--free", a.free, "Parameters to fit (paper names), e.g. s,k,sH,kH")
      ->delimiter(',');
  cmd.add_option("--method",
                 a.method,
                 "local (Ceres) or global (NLopt, then Ceres); default: global "
                 "when the dataset bounds every free parameter");
  cmd.add_option("--band", a.band, "Residual band F_LO,F_HI [Hz]")
      ->delimiter(',');
  cmd.add_option("--loss", a.loss, "none, huber or cauchy")
      ->capture_default_str();
  cmd.add_option("--algorithm",
                 a.algorithm,
                 "Global search: direct_l, crs2_lm, mlsl_lds, isres")
      ->capture_default_str();
  cmd.add_option("--evaluations", a.evaluations, "Budget of the global search")
      ->capture_default_str();
  cmd.add_option("--seed", a.seed, "Seed of stochastic global algorithms")
      ->capture_default_str();
  cmd.add_option("--bounds",
                 a.bounds,
                 "Bounds NAME=LOWER:UPPER[,...] in SI units (override the "
                 "dataset's and the built-in ones)")
      ->delimiter(',');
  cmd.add_option(
         "--start",
         a.start,
         "Initial values NAME=VALUE[,...] (default: the dataset's params)")
      ->delimiter(',');
  cmd.add_option("--sleeper-spacing",
                 a.sleeper_spacing,
                 "Sleeper spacing a of the residual's line test at n v / a "
                 "[m]; 0: no line test")
      ->capture_default_str();
  AddNoCheckFlag(cmd, a.no_check);
}

const FieldFlags& FitFieldFlags() {
  static const FieldFlags flags = {
      {"free", "--free"},
      {"bounds", "--bounds"},
      {"band_hz", "--band"},
      {"global_evaluations", "--evaluations"},
      {"model_check.sleeper_spacing", "--sleeper-spacing"},
      {"start", "--start"}};
  return flags;
}

std::optional<std::array<double, 2>> BandArgument(
    const std::vector<double>& band) {
  if (band.empty()) return std::nullopt;
  if (band.size() != 2 ||
      CheckBand({band[0], band[1]}, kNoRecord) != BandFault::kNone)
    throw InputError(
        "", "--band", "expected F_LO,F_HI in Hz with 0 <= F_LO < F_HI");
  return std::array<double, 2>{band[0], band[1]};
}

FitOptions ToFitOptions(const FitArguments& a) {
  FitOptions o;
  o.free = a.free;
  o.check_plausibility = !a.no_check;
  if (a.method == "local") {
    o.method = FitMethod::kLocal;
  } else if (a.method == "global") {
    o.method = FitMethod::kGlobal;
  } else if (!a.method.empty()) {
    throw InputError(
        "", "--method", "\"" + a.method + "\": expected local or global");
  }
  o.band_hz = BandArgument(a.band);
  if (a.loss == "none") {
    o.loss = FitLoss::kNone;
  } else if (a.loss == "huber") {
    o.loss = FitLoss::kHuber;
  } else if (a.loss == "cauchy") {
    o.loss = FitLoss::kCauchy;
  } else {
    throw InputError(
        "", "--loss", "\"" + a.loss + "\": expected none, huber or cauchy");
  }
  const std::vector<std::pair<std::string, GlobalAlgorithm>> algorithms = {
      {"direct_l", GlobalAlgorithm::kDirectL},
      {"crs2_lm", GlobalAlgorithm::kCrs2Lm},
      {"mlsl_lds", GlobalAlgorithm::kMlslLds},
      {"isres", GlobalAlgorithm::kIsres}};
  bool known = false;
  for (const auto& [name, value] : algorithms) {
    if (name == a.algorithm) {
      o.algorithm = value;
      known = true;
    }
  }
  if (!known) {
    throw InputError("",
                     "--algorithm",
                     "\"" + a.algorithm +
                         "\": expected direct_l, crs2_lm, mlsl_lds or isres");
  }
  o.global_evaluations = a.evaluations;
  o.seed = a.seed;
  o.model_check.sleeper_spacing = a.sleeper_spacing;
  WithFitFlags([&] { o.Validate(); });
  for (const std::string& b : a.bounds) o.bounds.push_back(ParseBound(b));
  return o;
}

}  // namespace railid::cli
