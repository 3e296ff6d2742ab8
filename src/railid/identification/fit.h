// SPDX-License-Identifier: MIT
// `identify fit` as a library call: an optional NLopt global search on the
// normalised parameter box, then Ceres Levenberg-Marquardt on the record
// residual (record_residual.h), then the covariance (ceres::Covariance),
// confidence intervals, identifiability and fit quality
// (docs/identification.md).
#ifndef RAILID_IDENTIFICATION_FIT_H_
#define RAILID_IDENTIFICATION_FIT_H_

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railid/identification/free_parameters.h"
#include "railid/identification/record_residual.h"
#include "railid/identification/residual_diagnostics.h"
#include "railid/data/dataset.h"

namespace railid {

enum class FitMethod { kLocal, kGlobal };
enum class GlobalAlgorithm { kDirectL, kCrs2Lm, kMlslLds, kIsres };
enum class FitLoss { kNone, kHuber, kCauchy };

/// "direct_l", "crs2_lm", "mlsl_lds", "isres"; "none", "huber", "cauchy".
const char* ToString(GlobalAlgorithm algorithm);
const char* ToString(FitLoss loss);

struct FitOptions {
  /// Free parameters; empty: the dataset's fit block, then s, k, sH, kH.
  std::vector<std::string> free;
  /// Bounds overriding the dataset's and the built-in ones.
  std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
  /// nullopt: global when the dataset gives bounds for every free
  /// parameter, local otherwise.
  std::optional<FitMethod> method;
  GlobalAlgorithm algorithm = GlobalAlgorithm::kDirectL;  ///< NLopt search
  int global_evaluations = 400;  ///< budget of the global search
  uint64_t seed = 1;             ///< NLopt's seed (stochastic algorithms)
  /// Residual band [Hz]; nullopt: the dataset's, then 2-800 Hz.
  std::optional<std::array<double, 2>> band_hz;
  FitLoss loss = FitLoss::kNone;  ///< robust loss (scaled by the noise)
  int max_iterations = 100;       ///< Ceres iterations
  /// Parameters whose relative standard error exceeds this are reported as
  /// not identifiable from the record [-].
  double identifiable_relative_error = 0.5;
  ResidualOptions residual;  ///< node grid and oversampling of the model
  /// Tests of the residual at the estimate for model mismatch.
  ResidualDiagnosticsOptions model_check;
  /// Called with one line per iteration / global stage (may be empty).
  std::function<void(const std::string&)> progress;
};

struct FitSummary {
  std::vector<FreeParameter> free;
  std::vector<double> initial;    ///< paper values at the start
  std::vector<double> estimate;   ///< paper values at the optimum
  std::vector<double> std_error;  ///< [unit]; NaN where not identifiable
  std::vector<std::array<double, 2>> ci95;  ///< 95 % intervals [unit]
  std::vector<std::vector<double>> correlation;
  std::vector<bool> identifiable;
  std::vector<std::string> identifiability_notes;  ///< why not, per name
  bool covariance_ok = false;  ///< ceres::Covariance succeeded
  double cost = 0.0;           ///< 0.5 sum e^2 at the optimum [N^2]
  double sigma = 0.0;          ///< noise estimate sqrt(2 cost / (m - p)) [N]
  int num_residuals = 0;
  std::string termination;  ///< Ceres' termination type and message
  int iterations = 0;
  int evaluations = 0;  ///< residual evaluations (all stages)
  /// Wall time [s]; on stderr only, so that result files are reproducible.
  double time_s = 0.0;
  FitMethod method = FitMethod::kLocal;
  uint64_t seed = 1;             ///< FitOptions::seed (recorded in the result)
  std::string global_algorithm;  ///< "" when no global search ran
  int global_evaluations = 0;
  std::vector<double> global_best;  ///< paper values
  double global_cost = 0.0;
  std::array<double, 4> nrmse_time{};  ///< rms(F - F_model) / rms(F - mean)
  std::array<double, 2> band_hz{};
  double lead_in = 0.0;            ///< [s]
  std::vector<std::string> notes;  ///< remarks (short lead-in, ...)
  /// Whiteness, sleeper-line and wheel-correlation tests of the residual.
  ResidualDiagnostics model_check;
  std::vector<double> cost_history;  ///< per Ceres iteration
  std::string loss;
  Parameters<double> params;  ///< the dataset's, estimates substituted
  /// Modelled total forces at the estimate, full band [N] (for plots).
  std::array<std::vector<double>, 4> model_record;
};

/// Checks the free names, bounds and band of a fit of `dataset` without
/// evaluating the model (the InputErrors Fit would raise for them) and
/// returns the free set as Fit resolves it.
std::vector<FreeParameter> CheckFitInputs(const Dataset& dataset,
                                          const FitOptions& options);

/// Fits `dataset`. Bad names, bounds, bands or datasets are InputErrors
/// (`free_where` names where the free list came from: "--free" or
/// "/fit/free").
FitSummary Fit(const Dataset& dataset, const FitOptions& options);

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_FIT_H_
