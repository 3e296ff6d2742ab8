// SPDX-License-Identifier: MIT
#include "railid/design/sweep.h"

#include <chrono>
#include <mutex>

#include "railid/core/error.h"
#include "railid/core/parallel_for.h"
#include "railid/design/report.h"
#include "railid/design/tune.h"

namespace railid {
namespace {

// The options field an axis error is about (the CLI names its flag).
constexpr const char* kAxesField = "axes";

[[noreturn]] void BadAxes(const std::string& what) {
  throw InputError("", kAxesField, what);
}

// The study variable of each axis and its grid values, into s.
void ResolveAxes(const Study& study,
                 const std::vector<SweepAxis>& axes,
                 SweepSummary* s) {
  if (axes.empty() || axes.size() > 2)
    BadAxes("expected one or two NAME=POINTS axes");
  for (const SweepAxis& axis : axes) {
    int found = -1;
    for (std::size_t i = 0; i < study.variables.size(); ++i) {
      if (study.variables[i].name == axis.variable) found = static_cast<int>(i);
    }
    if (found < 0) {
      BadAxes("\"" + axis.variable + "\" is not a variable of the study " +
              study.file);
    }
    for (int used : s->axis_variable) {
      if (used == found) BadAxes(axis.variable + " given twice");
    }
    if (axis.points < 2 || axis.points > 10000) {
      BadAxes(axis.variable + "=" + std::to_string(axis.points) +
              ": expected 2..10000 points");
    }
    s->axis_variable.push_back(found);
    s->values.push_back(AxisValues(study.variables[found], axis.points));
  }
  s->axes = axes;
}

// Every grid point, each stored at its index: the same document for any
// number of threads.
void EvaluateGrid(const Study& study,
                  const SweepOptions& options,
                  SweepSummary* s) {
  const int n1 = s->axes.size() > 1 ? s->axes[1].points : 1;
  const int total = static_cast<int>(s->points.size());
  const std::vector<double> start = StartingPoint(study);
  std::mutex mutex;
  int done = 0;
  ParallelFor(total, options.threads, [&](int k) {
    std::vector<double> x = start;
    x[s->axis_variable[0]] = s->values[0][k / n1];
    if (n1 > 1) x[s->axis_variable[1]] = s->values[1][k % n1];
    s->points[k] = EvaluateCandidate(study, x);
    const std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (options.progress) options.progress(done, total);
  });
}

// failed_points and best_index from the evaluated points.
void RankPoints(const Study& study, SweepSummary* s) {
  for (int k = 0; k < static_cast<int>(s->points.size()); ++k) {
    if (!s->points[k].ok) ++s->failed_points;
    if (s->best_index < 0 ||
        BetterCandidate(study, s->points[k], s->points[s->best_index]))
      s->best_index = k;
  }
}

}  // namespace

void SweepOptions::Validate() const {
  if (threads < 1 || threads > 256) {
    throw InputError(
        "", "threads", std::to_string(threads) + ": expected 1..256 threads");
  }
}

std::vector<double> AxisValues(const DesignVariable& v, int points) {
  std::vector<double> out;
  for (int i = 0; i < points; ++i)
    out.push_back(FromUnit(v, static_cast<double>(i) / (points - 1)));
  return out;
}

SweepSummary Sweep(const Study& study, const SweepOptions& options) {
  options.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  SweepSummary s;
  s.threads = options.threads;
  ResolveAxes(study, options.axes, &s);
  const int n0 = options.axes[0].points;
  const int n1 = options.axes.size() > 1 ? options.axes[1].points : 1;
  if (n0 * n1 > 1000000) BadAxes("more than 1e6 grid points");
  s.points.resize(n0 * n1);
  EvaluateGrid(study, options, &s);
  RankPoints(study, &s);
  s.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  return s;
}

std::string SweepSummary::BriefReport(const Study& study) const {
  std::string out;
  AppendFormat(&out,
               "%s: %zu points (%d not usable) in %.2f s on %d threads\n",
               study.file.c_str(),
               points.size(),
               failed_points,
               time_s,
               threads);
  if (best_index < 0) return out;
  const CandidateEvaluation& b = points[best_index];
  out += "  best grid point:";
  for (std::size_t i = 0; i < study.variables.size(); ++i)
    AppendFormat(&out, " %s = %.6g", study.variables[i].name.c_str(), b.x[i]);
  AppendFormat(&out,
               "; objective %.6g%s\n",
               b.objective,
               b.feasible ? "" : " (NOT feasible)");
  return out;
}

}  // namespace railid
