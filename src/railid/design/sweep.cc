// SPDX-License-Identifier: MIT
#include "railid/design/sweep.h"

#include <chrono>
#include <mutex>

#include "railid/core/error.h"
#include "railid/core/parallel_for.h"
#include "railid/design/tune.h"

namespace railid {

std::vector<double> AxisValues(const DesignVariable& v, int points) {
  std::vector<double> out;
  for (int i = 0; i < points; ++i)
    out.push_back(FromUnit(v, static_cast<double>(i) / (points - 1)));
  return out;
}

SweepSummary Sweep(const Study& study, const SweepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepSummary s;
  if (options.axes.empty() || options.axes.size() > 2)
    throw InputError("", "--grid", "expected one or two NAME=POINTS axes");
  for (const SweepAxis& axis : options.axes) {
    int found = -1;
    for (std::size_t i = 0; i < study.variables.size(); ++i) {
      if (study.variables[i].name == axis.variable) found = static_cast<int>(i);
    }
    if (found < 0) {
      throw InputError("",
                       "--grid",
                       "\"" + axis.variable +
                           "\" is not a variable of the study " + study.file);
    }
    for (int used : s.axis_variable) {
      if (used == found)
        throw InputError("", "--grid", axis.variable + " given twice");
    }
    if (axis.points < 2 || axis.points > 10000) {
      throw InputError("",
                       "--grid",
                       axis.variable + "=" + std::to_string(axis.points) +
                           ": expected 2..10000 points");
    }
    s.axis_variable.push_back(found);
    s.values.push_back(AxisValues(study.variables[found], axis.points));
  }
  s.axes = options.axes;
  const int n0 = options.axes[0].points;
  const int n1 = options.axes.size() > 1 ? options.axes[1].points : 1;
  const int total = n0 * n1;
  if (total > 1000000)
    throw InputError("", "--grid", "more than 1e6 grid points");
  s.points.resize(total);
  const std::vector<double> start = StartingPoint(study);
  std::mutex mutex;
  int done = 0;
  // Each point is stored at its grid index: the same document for any -j.
  ParallelFor(total, options.threads, [&](int k) {
    std::vector<double> x = start;
    x[s.axis_variable[0]] = s.values[0][k / n1];
    if (n1 > 1) x[s.axis_variable[1]] = s.values[1][k % n1];
    s.points[k] = EvaluateCandidate(study, x);
    const std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (options.progress) options.progress(done, total);
  });
  for (int k = 0; k < total; ++k) {
    if (!s.points[k].ok) ++s.failed_points;
    if (s.best_index < 0 ||
        BetterCandidate(study, s.points[k], s.points[s.best_index]))
      s.best_index = k;
  }
  s.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  return s;
}

}  // namespace railid
