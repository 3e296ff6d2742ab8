// SPDX-License-Identifier: MIT
// `identify profile` as a library call (docs/profiles.md): the record is cut
// into windows along the track, each window is fitted with the
// identification machinery (identification/fit.h) on its own samples, and
// the estimates form a profile of the free parameters against position.
//
// Windows: window k covers the carbody-centre positions
//   [x0 + k step, x0 + k step + window)  (x = x0 + v t, t = n / f_s),
// i.e. the samples n with x0 + v n / f_s in that range; only whole windows
// inside the record [x0, x0 + v N / f_s) are fitted (the partial tail is
// dropped and reported).
//
// Chains: windows are grouped into fixed chains of `chain` consecutive
// windows. Inside a chain, window i starts from window i - 1's estimate (the
// last good one); a chain's first window starts from the dataset's values
// (local) or from a global search. Chains are independent, so they are the
// parallel tasks and the result does not depend on the thread count.
#ifndef RAILID_IDENTIFICATION_LINE_PROFILE_H_
#define RAILID_IDENTIFICATION_LINE_PROFILE_H_

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "railid/identification/fit.h"
#include "railid/data/dataset.h"

namespace railid {

/// Fewest samples a window may hold: below this the record residual has too
/// few frequency bins to separate s, k, sH and kH (a few hundred; 256 is
/// one second at 256 Hz).
inline constexpr std::size_t kMinWindowSamples = 256;

struct LineProfileOptions {
  double window = 100.0;  ///< window length along the track [m], > 0
  double step = 50.0;     ///< distance between window starts [m], <= window
  int chain = 8;          ///< windows per warm-start chain, >= 1
  /// The fit of every window (free set, bounds, band, ...). `method` applies
  /// to the first window of each chain (nullopt: local from the dataset's
  /// values); later windows are local from the previous estimate.
  FitOptions fit;
  /// A local fit is poor (and rerun with the global method) when the largest
  /// time-domain nrmse of the four wheels exceeds this [-]: a converged fit
  /// in the right basin leaves the noise, a few per cent of the dynamic
  /// force on the synthetic and measured records we know; a wrong basin
  /// leaves most of the dynamic force (nrmse ~ 1).
  double poor_nrmse = 0.3;
  /// Global fallback for poor local fits.
  bool fallback = true;
};

/// One window's samples and positions.
struct ProfileWindow {
  int index = 0;
  double x_start = 0.0;  ///< carbody centre [m]
  double x_end = 0.0;    ///< [m], exclusive
  std::size_t first_sample = 0;
  std::size_t samples = 0;
};

/// The windows of a record. InputError (where() the option field "window"
/// or "step")
/// for window <= 0, step <= 0, step > window, a window of fewer than
/// kMinWindowSamples samples or shorter than two periods of the band's
/// lower edge `band_lo_hz`, or a record shorter than one window.
std::vector<ProfileWindow> SplitWindows(const ForceRecord& record,
                                        double v,
                                        double window,
                                        double step,
                                        double band_lo_hz);

/// How a window ended.
enum class WindowStatus {
  kOk,       ///< fitted
  kBadData,  ///< not fitted: its samples cannot be (WindowResult::reason)
  kFailed,   ///< the fit threw an input error for it (WindowResult::reason)
};
/// "ok", "bad_data", "failed" (as the result files record it).
const char* ToString(WindowStatus status);

/// Why a local fit is poor and is rerun by the global method.
enum class FallbackReason {
  kNone,           ///< it is not poor
  kNotConverged,   ///< Ceres did not converge
  kAtBound,        ///< an estimate at or beyond its bounds
  kNrmseTooLarge,  ///< nrmse above LineProfileOptions::poor_nrmse
};

/// The global rerun of a poor local fit.
struct WindowFallback {
  bool ran = false;  ///< the local fit was poor and the global one ran
  FallbackReason reason = FallbackReason::kNone;
  std::string detail;  ///< the reason in words, with the values
  /// The fit kept: the one of lower cost.
  FitMethod kept = FitMethod::kLocal;
};

/// Result of one window.
struct WindowResult {
  ProfileWindow window;
  WindowStatus status = WindowStatus::kOk;
  std::string reason;  ///< why it is bad_data or failed ("" when ok)
  std::vector<std::string> names;  ///< free parameters (paper names)
  std::vector<std::string> units;
  std::vector<double> start;      ///< values the fit started from
  std::vector<double> estimate;   ///< empty unless status is kOk
  std::vector<double> std_error;  ///< NaN where not identifiable
  std::vector<std::array<double, 2>> ci95;
  std::vector<bool> identifiable;
  std::array<double, 4> nrmse{};
  ModelVerdict model_check = ModelVerdict::kNotTested;  ///< residual tests
  /// Whether the fit explained the window (fit_verdict.h) and if not why.
  FitVerdict verdict = FitVerdict::kNotExplained;
  std::vector<std::string> problems;
  FitTermination termination;
  int iterations = 0;
  FitMethod method = FitMethod::kLocal;  ///< of the kept fit
  WindowFallback fallback;
  double cost = 0.0;    ///< [N^2]
  double time_s = 0.0;  ///< wall-clock time of the window's fit(s)
};

/// Why a window's samples cannot be fitted ("" when they can): non-finite
/// samples, or a channel dropout (held/zero run, flat channel, or a mean far
/// from the static wheel load `static_load`), naming the wheel and the time
/// and carbody position of the first offending sample.
std::string CheckWindowData(const ForceRecord& record,
                            double v,
                            const ProfileWindow& window,
                            const std::array<double, 4>& static_load);

/// The number of chains: chain c holds windows [c chain, min((c + 1) chain,
/// windows)).
int ChainCount(int windows, int chain);

/// Everything a chain needs besides the dataset (computed once per run).
struct ProfilePlan {
  std::vector<ProfileWindow> windows;
  std::vector<std::string> free;        ///< resolved free set
  std::array<double, 4> static_load{};  ///< F_i of the static solution [N]
  double lead_in_s = 0.0;       ///< irregularity kept before a window [s]
  double dropped_tail_m = 0.0;  ///< record beyond the last whole window [m]
};

/// Validates the options against the dataset (InputError naming the
/// option field: "chain", "window", "step", or the FitOptions fields of
/// CheckFitInputs) and plans the run.
ProfilePlan PlanLineProfile(const Dataset& dataset,
                            const LineProfileOptions& options);

/// Fits chain `chain_index` of `plan`: a pure function of its arguments
/// (the MPI driver distributes chains with it). `on_window` (may be empty)
/// is called after each window.
std::vector<WindowResult> FitChain(
    const Dataset& dataset,
    const ProfilePlan& plan,
    int chain_index,
    const LineProfileOptions& options,
    const std::function<void(const WindowResult&)>& on_window = {});

struct LineProfileSummary {
  ProfilePlan plan;
  std::vector<WindowResult> windows;  ///< in window order
  int ok = 0, bad_data = 0, failed = 0, fallbacks = 0;
  /// Windows fitted (ok) whose verdict is "not explained": not results.
  int not_explained = 0;
  double time_s = 0.0;
  int threads = 1;
};

/// Plans and fits all chains on `threads` threads (ParallelFor over
/// chains). `progress` (may be empty) gets one line per finished window;
/// it is called under a lock.
LineProfileSummary FitLineProfile(
    const Dataset& dataset,
    const LineProfileOptions& options,
    int threads,
    const std::function<void(const std::string&)>& progress = {});

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_LINE_PROFILE_H_
