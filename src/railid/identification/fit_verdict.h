// SPDX-License-Identifier: MIT
// The verdict of a fit (docs/identification.md, "Verdicts"): did the model
// explain the record, and if not, which causes the tool can test. A fit
// that did not explain its record is never a result, whatever Ceres'
// termination says: the verdict is on stderr, in the result file, counted
// apart by batch and profile, and `identify fit --strict` exits 4 on it.
#ifndef RAILID_IDENTIFICATION_FIT_VERDICT_H_
#define RAILID_IDENTIFICATION_FIT_VERDICT_H_

#include <string>
#include <vector>

namespace railid {

struct FitSummary;
struct Dataset;

enum class FitVerdict {
  /// The model reproduces the record to its storage precision (a
  /// noise-free synthetic record): the band's unexplained power fraction
  /// is below FitVerdictOptions::exact_fraction on every wheel.
  kExact,
  /// Every check passed: the residual is consistent with noise.
  kExplained,
  /// At least one check failed (FitAssessment::problems).
  kNotExplained,
};
/// "exact", "explained", "not explained".
const char* ToString(FitVerdict verdict);

struct FitVerdictOptions {
  /// Largest band power fraction the model may leave unexplained on any
  /// wheel [-]: 0.25 is noise of half the dynamic force's amplitude, far
  /// more than instrumented wheelsets carry; a wrong basin, registration or
  /// model class leaves ~1.
  double max_unexplained = 0.25;
  /// Unexplained fraction below which a fit is exact [-] (noise-free
  /// records stored to 1 mN leave ~1e-14).
  double exact_fraction = 1e-8;
  /// Largest start-up transient left by the lead-in [-] (RecordResidual).
  double max_transient = 1e-3;
  /// Mean force / static wheel load outside [1 / ratio, ratio] is
  /// implausible (units, a record without its static part) [-].
  double static_ratio = 2.0;
  void Validate() const;  ///< InputError naming the field
};

struct FitAssessment {
  FitVerdict verdict = FitVerdict::kNotExplained;
  /// What failed, one readable sentence each (empty unless kNotExplained).
  std::vector<std::string> problems;
  /// Likely causes the tool tested, with what to do, one sentence each.
  std::vector<std::string> causes;
};

/// Assesses a finished fit of `dataset` (everything but `assessment` of
/// `summary` filled in).
FitAssessment AssessFit(const FitSummary& summary,
                        const Dataset& dataset,
                        double transient,
                        const FitVerdictOptions& options);

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_FIT_VERDICT_H_
