// SPDX-License-Identifier: MIT
#include "railid/identification/line_profile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/parallel_for.h"
#include "railid/coupled/static_solution.h"
#include "railid/identification/free_parameters.h"
#include "railid/response/record.h"

namespace railid {
namespace {

// Sample-index rounding slack: positions k step fs / v that are whole
// numbers in exact arithmetic must not round up to the next sample.
constexpr double kIndexSlack = 1e-9;
// A run of this many equal samples in a channel is a dropout (a dead or
// held channel, or zeros written for missing data): live forces carry
// measurement noise and the vehicle's dynamic response, both far above the
// 1 mN resolution the datasets store, so 16 equal values in a row (8 ms at
// 2048 Hz) do not occur in live data.
constexpr std::size_t kHeldRunSamples = 16;
// A channel whose dynamic rms over the window is below this fraction of the
// static wheel load is flat (dead): on any track the dynamic force is of
// order 1 % of the static load or more, and measurement noise alone exceeds
// 1e-5 of it.
constexpr double kFlatRmsFraction = 1e-5;
// A window mean further than this fraction of the static wheel load from it
// is not a live contact-force channel (a dropout to zero, a wrong gain or
// offset): the dynamic force averages out over a window to far less.
constexpr double kMeanOffsetFraction = 0.5;
// Irregularity kept before a window, in units of the lead-in the dataset's
// parameters need: the record residual uses up to twice the lead-in of the
// start values; half as much again for a start that decays more slowly.
constexpr double kLeadInSliceFactor = 3.0;

std::string Number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

std::size_t SampleAt(double samples) {
  return static_cast<std::size_t>(
      std::ceil(samples - kIndexSlack * std::max(1.0, std::abs(samples))));
}

std::string Where(const ForceRecord& record, double v, std::size_t n) {
  const double t = static_cast<double>(n) / record.sample_rate;
  return "t = " + Number(t) + " s, x = " + Number(record.x0 + v * t) + " m";
}

// The window's own dataset: its samples, the irregularity it needs (lead-in
// included, and the synthesis lead-out where the profile has it, so that an
// inner window's last samples see the real rail, not the held extension)
// and the start values.
Dataset WindowDataset(const Dataset& dataset,
                      const ProfilePlan& plan,
                      const ProfileWindow& window,
                      const Parameters<double>& start,
                      int oversampling) {
  Dataset sub;
  sub.file = dataset.file;
  sub.description = dataset.description;
  sub.params = start;
  sub.fit = dataset.fit;
  const ForceRecord& record = dataset.record;
  sub.record.sample_rate = record.sample_rate;
  const double v = dataset.params.v;
  sub.record.x0 = record.x0 + v * static_cast<double>(window.first_sample) /
                                  record.sample_rate;
  for (int i = 0; i < 4; ++i) {
    const auto begin = record.contact_force[i].begin() +
                       static_cast<std::ptrdiff_t>(window.first_sample);
    sub.record.contact_force[i].assign(
        begin, begin + static_cast<std::ptrdiff_t>(window.samples));
  }
  if (dataset.irregularity) {
    const SampledProfile& profile = *dataset.irregularity;
    const DerivedQuantities<double> d = Derive(dataset.params);
    const auto [l_min, l_max] = std::minmax_element(d.L.begin(), d.L.end());
    const double lead_out = SynthesisLeadOut(record.sample_rate, oversampling);
    const double need_lo = sub.record.x0 + *l_min - v * plan.lead_in_s;
    const double need_hi =
        sub.record.x0 + v * (sub.record.duration() + lead_out) + *l_max;
    const long n = static_cast<long>(profile.values.size());
    const long j0 = std::clamp(static_cast<long>(std::floor(
                                   (need_lo - profile.x_start) / profile.dx)) -
                                   1,
                               0L,
                               n - 1);
    const long j1 = std::clamp(
        static_cast<long>(std::ceil((need_hi - profile.x_start) / profile.dx)) +
            1,
        j0 + 1,
        n - 1);
    SampledProfile slice;
    slice.dx = profile.dx;
    slice.x_start = profile.x_start + static_cast<double>(j0) * profile.dx;
    slice.values.assign(profile.values.begin() + j0,
                        profile.values.begin() + j1 + 1);
    sub.irregularity = std::move(slice);
  }
  return sub;
}

// Why a local fit is poor (kNone when it is not).
WindowFallback PoorFit(const FitSummary& s, double poor_nrmse) {
  WindowFallback out;
  const FitTermination& termination = s.local.termination;
  if (termination.kind != TerminationKind::kConverged) {
    out.reason = FallbackReason::kNotConverged;
    out.detail =
        "the local fit did not converge (" + termination.ToString() + ")";
    return out;
  }
  for (std::size_t m = 0; m < s.free.size(); ++m) {
    // A linear parameter (lower bound 0, a damping) at 0 is the physical
    // limit the record allows, not a sign of a wrong basin.
    const bool at_lower =
        s.free[m].log_scale && !(s.estimate[m] > s.free[m].lower);
    if (at_lower || !(s.estimate[m] < s.free[m].upper)) {
      out.reason = FallbackReason::kAtBound;
      out.detail = s.free[m].name + " = " + Number(s.estimate[m]) + " " +
                   s.free[m].unit + " is at or beyond its bounds [" +
                   Number(s.free[m].lower) + ", " + Number(s.free[m].upper) +
                   "]";
      return out;
    }
  }
  const std::array<double, 4>& nrmse = s.quality.nrmse_time;
  const double worst = *std::max_element(nrmse.begin(), nrmse.end());
  if (!(worst <= poor_nrmse)) {
    out.reason = FallbackReason::kNrmseTooLarge;
    out.detail = "nrmse " + Number(worst) + " above " + Number(poor_nrmse);
  }
  return out;
}

void Fill(const FitSummary& s, WindowResult* r) {
  r->estimate = s.estimate;
  r->std_error = s.uncertainty.std_error;
  r->ci95 = s.uncertainty.ci95;
  r->identifiable = s.uncertainty.identifiable;
  r->nrmse = s.quality.nrmse_time;
  r->model_check = s.quality.model_check.verdict;
  r->verdict = s.assessment.verdict;
  r->problems = s.assessment.problems;
  r->termination = s.local.termination;
  r->iterations = s.local.iterations;
  r->method = s.method;
  r->cost = s.local.cost;
}

}  // namespace

const char* ToString(WindowStatus status) {
  switch (status) {
    case WindowStatus::kOk:
      return "ok";
    case WindowStatus::kBadData:
      return "bad_data";
    case WindowStatus::kFailed:
      return "failed";
  }
  return "?";
}

std::vector<ProfileWindow> SplitWindows(const ForceRecord& record,
                                        double v,
                                        double window,
                                        double step,
                                        double band_lo_hz) {
  if (!(window > 0.0) || !std::isfinite(window)) {
    throw InputError(
        "",
        "window",
        Number(window) + " m: expected a window length > 0 m along the track");
  }
  if (!(step > 0.0) || !std::isfinite(step)) {
    throw InputError(
        "",
        "step",
        Number(step) + " m: expected a step > 0 m along the track");
  }
  if (step > window) {
    throw InputError("",
                     "step",
                     Number(step) + " m is longer than the window (" +
                         Number(window) +
                         " m): expected 0 < step <= window, so that the "
                         "windows cover the line");
  }
  RAILID_CHECK(v > 0.0 && record.sample_rate > 0.0,
               "v = " << v << ", f_s = " << record.sample_rate);
  const double per_metre = record.sample_rate / v;  // samples per metre
  const double window_samples = window * per_metre;
  if (window_samples < static_cast<double>(kMinWindowSamples)) {
    throw InputError(
        "",
        "window",
        Number(window) + " m holds " + Number(std::floor(window_samples)) +
            " samples at v = " + Number(v) + " m/s and " +
            Number(record.sample_rate) + " Hz: expected at least " +
            std::to_string(kMinWindowSamples) +
            " samples, a window of at "
            "least " +
            Number(kMinWindowSamples / per_metre) + " m");
  }
  if (band_lo_hz > 0.0 && window / v < 2.0 / band_lo_hz) {
    throw InputError("",
                     "window",
                     Number(window) + " m lasts " + Number(window / v) +
                         " s at v = " + Number(v) +
                         " m/s: the fit band starts at " + Number(band_lo_hz) +
                         " Hz, so a window must last at least two of its "
                         "periods, " +
                         Number(2.0 / band_lo_hz) + " s (" +
                         Number(2.0 * v / band_lo_hz) + " m)");
  }
  const std::size_t n = record.size();
  const double length = static_cast<double>(n) / per_metre;
  if (window > length) {
    throw InputError("",
                     "window",
                     Number(window) + " m is longer than the record (" +
                         Number(length) + " m of track at v = " + Number(v) +
                         " m/s): expected a window within the record");
  }
  std::vector<ProfileWindow> windows;
  for (int k = 0;; ++k) {
    const double offset = k * step;
    if (offset + window > length * (1.0 + kIndexSlack)) break;
    ProfileWindow w;
    w.index = k;
    w.x_start = record.x0 + offset;
    w.x_end = w.x_start + window;
    w.first_sample = SampleAt(offset * per_metre);
    const std::size_t end =
        std::min(n, SampleAt((offset + window) * per_metre));
    w.samples = end - w.first_sample;
    windows.push_back(w);
  }
  return windows;
}

std::string CheckWindowData(const ForceRecord& record,
                            double v,
                            const ProfileWindow& window,
                            const std::array<double, 4>& static_load) {
  const std::size_t a = window.first_sample, b = a + window.samples;
  RAILID_CHECK(b <= record.size(), "window beyond the record");
  for (int i = 0; i < 4; ++i) {
    const std::vector<double>& f = record.contact_force[i];
    const std::string wheel = "wheel " + std::to_string(i + 1);
    std::size_t bad = 0, first_bad = b;
    for (std::size_t n = a; n < b; ++n) {
      if (!std::isfinite(f[n])) {
        ++bad;
        first_bad = std::min(first_bad, n);
      }
    }
    if (bad > 0) {
      return wheel + ": " + std::to_string(bad) +
             " missing (null or non-finite) samples, the first at " +
             Where(record, v, first_bad);
    }
    std::size_t run = 1;
    for (std::size_t n = a + 1; n < b; ++n) {
      run = f[n] == f[n - 1] ? run + 1 : 1;
      if (run == kHeldRunSamples) {
        const std::size_t start = n + 1 - kHeldRunSamples;
        return wheel + ": dropout, " + std::to_string(kHeldRunSamples) +
               " or more equal samples (" + Number(f[n]) + " N) from " +
               Where(record, v, start);
      }
    }
    double mean = 0.0;
    for (std::size_t n = a; n < b; ++n) mean += f[n];
    mean /= static_cast<double>(b - a);
    double rms = 0.0;
    for (std::size_t n = a; n < b; ++n) rms += (f[n] - mean) * (f[n] - mean);
    rms = std::sqrt(rms / static_cast<double>(b - a));
    const double load = std::abs(static_load[i]);
    if (rms < kFlatRmsFraction * load) {
      return wheel + ": dropout, the channel is flat (dynamic rms " +
             Number(rms) + " N, static load " + Number(load) + " N) from " +
             Where(record, v, a);
    }
    if (std::abs(mean - static_load[i]) > kMeanOffsetFraction * load) {
      return wheel + ": dropout, the mean " + Number(mean) +
             " N is far from the static wheel load " + Number(static_load[i]) +
             " N over the window from " + Where(record, v, a);
    }
  }
  return "";
}

int ChainCount(int windows, int chain) {
  RAILID_CHECK(chain >= 1 && windows >= 0, "chain " << chain);
  return (windows + chain - 1) / chain;
}

ProfilePlan PlanLineProfile(const Dataset& dataset,
                            const LineProfileOptions& options) {
  if (options.chain < 1) {
    throw InputError("",
                     "chain",
                     std::to_string(options.chain) +
                         ": expected at least 1 window per warm-start chain");
  }
  if (!(dataset.params.v > 0.0)) {
    throw InputError(dataset.file,
                     "/params/v",
                     Number(dataset.params.v) +
                         " m/s: a line profile needs the vehicle to move; "
                         "expected v > 0 m/s");
  }
  if (!dataset.irregularity) {
    throw InputError(
        dataset.file, "/irregularity", DescribeDatasetCapabilities(dataset));
  }
  ProfilePlan plan;
  // Free set, bounds and band as Fit resolves them, checked once here so
  // that a bad name is an input error of the run, not of every window.
  for (const FreeParameter& f : CheckFitInputs(dataset, options.fit))
    plan.free.push_back(f.name);

  double band_lo = ResidualOptions{}.band_hz[0];
  if (options.fit.band_hz) {
    band_lo = (*options.fit.band_hz)[0];
  } else if (dataset.fit && dataset.fit->band_hz) {
    band_lo = (*dataset.fit->band_hz)[0];
  }
  plan.windows = SplitWindows(
      dataset.record, dataset.params.v, options.window, options.step, band_lo);
  const ProfileWindow& last = plan.windows.back();
  plan.dropped_tail_m = std::max(
      0.0,
      dataset.record.x0 +
          dataset.params.v * static_cast<double>(dataset.record.size()) /
              dataset.record.sample_rate -
          last.x_end);
  CheckStaticSolvable(dataset.params, dataset.file);
  plan.static_load = SolveStaticPaper(dataset.params).contact_force;
  const LeadIn lead_in =
      RequiredLeadIn(dataset.params, options.fit.residual.lead_in_tolerance);
  if (!lead_in.stable) {
    throw InputError(dataset.file,
                     "/params/v",
                     "the vehicle-track system of the dataset's parameters "
                     "is unstable at v (" +
                         lead_in.limited_by + " grows)");
  }
  plan.lead_in_s = kLeadInSliceFactor * lead_in.seconds;
  return plan;
}

std::vector<WindowResult> FitChain(
    const Dataset& dataset,
    const ProfilePlan& plan,
    int chain_index,
    const LineProfileOptions& options,
    const std::function<void(const WindowResult&)>& on_window) {
  const int n = static_cast<int>(plan.windows.size());
  RAILID_CHECK(chain_index >= 0 && chain_index < ChainCount(n, options.chain),
               "chain " << chain_index);
  const int first = chain_index * options.chain;
  const int end = std::min(n, first + options.chain);
  std::vector<WindowResult> results;
  Parameters<double> start = dataset.params;
  bool warm = false;  // start holds a previous window's estimate
  for (int w = first; w < end; ++w) {
    const auto clock = std::chrono::steady_clock::now();
    WindowResult r;
    r.window = plan.windows[w];
    r.names = plan.free;
    for (const std::string& name : plan.free) {
      const int index = ParameterIndex(name);
      r.units.push_back(ParameterTable()[index].unit);
      r.start.push_back(ParameterByIndex(start, index));
    }
    r.reason = CheckWindowData(
        dataset.record, dataset.params.v, r.window, plan.static_load);
    if (!r.reason.empty()) {
      r.status = WindowStatus::kBadData;
    } else {
      const Dataset sub = WindowDataset(
          dataset, plan, r.window, start, options.fit.residual.oversampling);
      FitOptions o = options.fit;
      o.free = plan.free;
      o.progress = {};
      // Checked once on the whole record (CheckFitInputs in the plan), so
      // that a window's own spectrum cannot fail a run already under way.
      o.check_plausibility = false;
      o.method = warm ? FitMethod::kLocal
                      : options.fit.method.value_or(FitMethod::kLocal);
      try {
        FitSummary kept = Fit(sub, o);
        WindowFallback poor = PoorFit(kept, options.poor_nrmse);
        if (poor.reason != FallbackReason::kNone && options.fallback &&
            kept.method == FitMethod::kLocal) {
          o.method = FitMethod::kGlobal;
          FitSummary global = Fit(sub, o);
          r.fallback = std::move(poor);
          r.fallback.ran = true;
          const bool better = global.local.cost < kept.local.cost;
          r.fallback.kept = better ? FitMethod::kGlobal : FitMethod::kLocal;
          if (better) kept = std::move(global);
        }
        Fill(kept, &r);
        // The next window starts here, inside the bounds (the fit may end
        // slightly outside them; a start outside is an input error).
        start = kept.params;
        for (const FreeParameter& f : kept.free) {
          if (f.index < 0) continue;  // the offset is per window
          double& value = ParameterByIndex(start, f.index);
          value = std::clamp(value, f.lower, f.upper);
        }
        warm = true;
      } catch (const InputError& e) {
        r.status = WindowStatus::kFailed;
        r.reason = e.what();
      }
    }
    r.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock)
            .count();
    if (on_window) on_window(r);
    results.push_back(std::move(r));
  }
  return results;
}

LineProfileSummary FitLineProfile(
    const Dataset& dataset,
    const LineProfileOptions& options,
    int threads,
    const std::function<void(const std::string&)>& progress) {
  const auto clock = std::chrono::steady_clock::now();
  LineProfileSummary out;
  out.plan = PlanLineProfile(dataset, options);
  out.threads = std::max(1, threads);
  const int n = static_cast<int>(out.plan.windows.size());
  const int chains = ChainCount(n, options.chain);
  std::vector<std::vector<WindowResult>> by_chain(chains);
  std::mutex mutex;
  int done = 0;
  const auto report = [&](const WindowResult& r) {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(mutex);
    ++done;
    char line[256];
    std::snprintf(line,
                  sizeof line,
                  "window %d/%d (#%d) x = %.6g-%.6g m: %s%s%s, %.2f s",
                  done,
                  n,
                  r.window.index,
                  r.window.x_start,
                  r.window.x_end,
                  ToString(r.status),
                  r.fallback.ran ? ", global fallback" : "",
                  r.status == WindowStatus::kOk ? "" : (": " + r.reason).c_str(),
                  r.time_s);
    progress(line);
  };
  ParallelFor(chains, out.threads, [&](int c) {
    by_chain[c] = FitChain(dataset, out.plan, c, options, report);
  });
  for (std::vector<WindowResult>& chain : by_chain) {
    for (WindowResult& r : chain) {
      if (r.status == WindowStatus::kOk) ++out.ok;
      if (r.status == WindowStatus::kOk &&
          r.verdict == FitVerdict::kNotExplained)
        ++out.not_explained;
      if (r.status == WindowStatus::kBadData) ++out.bad_data;
      if (r.status == WindowStatus::kFailed) ++out.failed;
      if (r.fallback.ran) ++out.fallbacks;
      out.windows.push_back(std::move(r));
    }
  }
  out.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock)
          .count();
  return out;
}

}  // namespace railid
