// SPDX-License-Identifier: MIT
// `identify fit` as a library call: an optional NLopt global search on the
// normalised parameter box, then Ceres Levenberg-Marquardt on the record
// residual (record_residual.h), then the covariance (ceres::Covariance),
// confidence intervals, identifiability and fit quality
// (docs/identification.md). One stage per function: fit_stages.h.
#ifndef RAILID_IDENTIFICATION_FIT_H_
#define RAILID_IDENTIFICATION_FIT_H_

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railid/data/dataset.h"
#include "railid/identification/fit_verdict.h"
#include "railid/identification/free_parameters.h"
#include "railid/identification/record_residual.h"
#include "railid/identification/registration.h"
#include "railid/identification/residual_diagnostics.h"

namespace railid {

enum class FitMethod { kLocal, kGlobal };
enum class GlobalAlgorithm { kDirectL, kCrs2Lm, kMlslLds, kIsres };
enum class FitLoss { kNone, kHuber, kCauchy };

/// "direct_l", "crs2_lm", "mlsl_lds", "isres"; "none", "huber", "cauchy".
const char* ToString(GlobalAlgorithm algorithm);
const char* ToString(FitLoss loss);

struct FitOptions {
  /// Free parameters; empty: the dataset's fit block, then
  /// DefaultFreeParameters() (s, k, sH, kH).
  std::vector<std::string> free;
  /// Bounds overriding the dataset's and the built-in ones.
  std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
  /// nullopt: global when the dataset gives bounds for every free
  /// parameter, local otherwise.
  std::optional<FitMethod> method;
  GlobalAlgorithm algorithm = GlobalAlgorithm::kDirectL;  ///< NLopt search
  int global_evaluations = 400;  ///< budget of the global search, 1..1e6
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
  /// Limits of the verdict (explained or not).
  FitVerdictOptions verdict;
  /// Refuse implausible records (a force unit or profile unit off by 1000,
  /// coupled/plausibility.h) before any work; false: not checked, and the
  /// result says so (FitSummary::plausibility_checked).
  bool check_plausibility = true;
  /// Called with one line per iteration / global stage (may be empty).
  std::function<void(const std::string&)> progress;

  /// The checks that need no dataset: InputError whose where() is the field
  /// ("global_evaluations", "model_check.sleeper_spacing"). Fit and
  /// CheckFitInputs call it; the band is checked against the record there.
  void Validate() const;
};

/// How the last Ceres stage ended: Ceres' TerminationType as our own kind.
enum class TerminationKind {
  kConverged,      ///< ceres::CONVERGENCE
  kNoConvergence,  ///< ceres::NO_CONVERGENCE (the iteration limit)
  kFailure,        ///< any other (ceres::FAILURE; no user callback stops)
};
/// Ceres' names: "CONVERGENCE", "NO_CONVERGENCE", "FAILURE".
const char* ToString(TerminationKind kind);
/// "local", "global".
const char* ToString(FitMethod method);

struct FitTermination {
  TerminationKind kind = TerminationKind::kFailure;
  std::string message;  ///< Ceres' message
  /// "CONVERGENCE: <message>", as the result files record it.
  std::string ToString() const;
};

/// The NLopt search on the normalised box (FitMethod::kGlobal only).
struct GlobalStage {
  bool ran = false;  ///< false: no global search (local method)
  GlobalAlgorithm algorithm = GlobalAlgorithm::kDirectL;  ///< the one run
  int evaluations = 0;       ///< band-power evaluations it used
  std::vector<double> best;  ///< best point, paper values [unit]
  double cost = 0.0;         ///< its band-power cost [N^2]
};

/// The coarse registration search before the other stages, when v or
/// dx_irregularity is free (registration.h).
struct RegistrationStage {
  bool ran = false;           ///< false: neither is free
  RegistrationSearch search;  ///< its best point starts the fit
};

/// The Ceres stages (band power, record, robust record).
struct LocalStage {
  FitTermination termination;  ///< of the last stage
  int iterations = 0;          ///< all stages
  double cost = 0.0;           ///< 0.5 sum e^2 at the optimum [N^2]
  /// Per Ceres iteration, stage after stage: the band-power stage's cost
  /// is dimensionless, the record stages' in N^2.
  std::vector<double> cost_history;
  /// Where each stage that ran starts in cost_history, and its name
  /// ("band-power", "record", "robust record").
  std::vector<std::pair<int, std::string>> stage_starts;
  FitLoss loss = FitLoss::kNone;  ///< of the last stage
};

/// The covariance of the estimate and what it says.
struct Uncertainty {
  bool covariance_ok = false;     ///< ceres::Covariance succeeded
  double sigma = 0.0;             ///< noise estimate sqrt(2 cost / (m - p)) [N]
  std::vector<double> std_error;  ///< [unit]; NaN where not identifiable
  std::vector<std::array<double, 2>> ci95;         ///< 95 % intervals [unit]
  std::vector<std::vector<double>> correlation;    ///< [-]; NaN: unknown
  std::vector<bool> identifiable;                  ///< per free parameter
  std::vector<std::string> identifiability_notes;  ///< why not, per name
};

/// How well the estimate explains the record.
struct FitQuality {
  std::array<double, 4> nrmse_time{};  ///< rms(F - F_model) / rms(F - mean)
  /// Whiteness, sleeper-line and wheel-correlation tests of the residual.
  ResidualDiagnostics model_check;
  /// Misregistration test at the estimate (not run when v and
  /// dx_irregularity are both free): a shift of the profile or another
  /// speed that explains the record significantly better.
  bool registration_checked = false;
  RegistrationSearch registration;
  /// Modelled total forces at the estimate, full band [N] (for plots).
  std::array<std::vector<double>, 4> model_record;
  /// Its smallest sample; < 0 (tensile, a note says so): the linear contact
  /// is outside its validity there.
  ContactMinimum min_contact;
};

struct FitSummary {
  std::vector<FreeParameter> free;  ///< the resolved free set, in order
  std::vector<double> initial;      ///< paper values at the start [unit]
  std::vector<double> estimate;     ///< paper values at the optimum [unit]
  FitMethod method = FitMethod::kLocal;
  uint64_t seed = 1;  ///< FitOptions::seed (recorded in the result)
  RegistrationStage registration;  ///< coarse search of v, dx_irregularity
  GlobalStage global;              ///< the NLopt search (global method only)
  LocalStage local;                ///< the Ceres stages
  Uncertainty uncertainty;         ///< errors, intervals, identifiability
  FitQuality quality;              ///< nrmse, model check, modelled record
  /// Whether the model explained the record, and if not, why.
  FitAssessment assessment;
  int num_residuals = 0;            ///< record residuals m
  int evaluations = 0;              ///< residual evaluations (all stages)
  std::array<double, 2> band_hz{};  ///< residual band [Hz]
  double lead_in = 0.0;             ///< [s]
  /// FitOptions::check_plausibility (false: recorded in the result).
  bool plausibility_checked = true;
  /// Record samples left out at the start (a profile that starts late: the
  /// transient's track part) and the modal amplitudes estimated with the
  /// fit (RecordResidual::transient_parameters); quality.model_record
  /// starts after the skipped samples.
  int skipped_samples = 0;
  int transient_parameters = 0;
  std::vector<std::string> notes;  ///< remarks (short lead-in, ...)
  /// Wall time [s]; on stderr only, so that result files are reproducible.
  double time_s = 0.0;
  Parameters<double> params;  ///< the dataset's, estimates substituted

  /// The human summary `identify fit` prints: method, effort, noise, nrmse,
  /// one line per estimate, the model check and its notes, the verdict with
  /// its problems and likely causes, each
  /// '\n'-terminated; detail lines start with a blank, the others are the
  /// ones a caller may prefix with its name.
  std::string BriefReport() const;
};

/// Checks the free names, bounds and band of a fit of `dataset`, and that
/// its record is plausible (coupled/plausibility.h, unless
/// options.check_plausibility is false), without evaluating the model (the
/// InputErrors Fit would raise for them) and returns the free set as Fit
/// resolves it.
std::vector<FreeParameter> CheckFitInputs(const Dataset& dataset,
                                          const FitOptions& options);

/// Fits `dataset`. Bad names, bounds, bands or datasets are InputErrors; one
/// about an option names its FitOptions field ("free", "bounds", "band_hz"),
/// one from the dataset's fit block its file and JSON pointer.
FitSummary Fit(const Dataset& dataset, const FitOptions& options);

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_FIT_H_
