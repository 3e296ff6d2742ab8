// SPDX-License-Identifier: MIT
#include "railid/design/tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <nlopt.hpp>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/design/nlopt_algorithm.h"
#include "railid/design/report.h"

namespace railid {
namespace {

// What NLopt sees for a candidate that could not be evaluated (an
// uncertified spectrum, an empty band): worse than any real value, finite
// so that the algorithms' arithmetic stays defined.
constexpr double kUnusableValue = 1e30;

const TuneAlgorithm& Algorithm(const std::string& name) {
  const TuneAlgorithm* a = FindTuneAlgorithm(name);
  if (a == nullptr) {
    throw InputError(
        "", "/algorithm/name", "unknown algorithm \"" + name + "\"");
  }
  return *a;
}

// NLopt's result as a stage ending.
TuneStage StageOf(const std::string& algorithm, nlopt::result r) {
  TuneStage stage{algorithm, TuneTermination::kOtherResult, r, ""};
  switch (r) {
    case nlopt::SUCCESS:
      stage.termination = TuneTermination::kSuccess;
      break;
    case nlopt::STOPVAL_REACHED:
      stage.termination = TuneTermination::kStopvalReached;
      break;
    case nlopt::FTOL_REACHED:
      stage.termination = TuneTermination::kFtolReached;
      break;
    case nlopt::XTOL_REACHED:
      stage.termination = TuneTermination::kXtolReached;
      break;
    case nlopt::MAXEVAL_REACHED:
      stage.termination = TuneTermination::kMaxevalReached;
      break;
    case nlopt::MAXTIME_REACHED:
      stage.termination = TuneTermination::kMaxtimeReached;
      break;
    default:
      break;
  }
  return stage;
}

// The objective adaptor: NLopt's C-style callbacks (no lambdas in the
// NLopt 2.7 C++ API) land here. Evaluations are cached by x, since NLopt
// asks for the objective and then each constraint at the same point.
class TuneProblem {
 public:
  TuneProblem(const Study& study,
              const TuneOptions& options,
              int budget,
              TuneSummary* summary)
      : study_(study), options_(options), budget_(budget), summary_(summary) {}

  struct ConstraintRef {
    TuneProblem* problem;
    std::size_t index;
  };

  static double Objective(unsigned n,
                          const double* u,
                          double* grad,
                          void* data) {
    RAILID_CHECK(grad == nullptr, "derivative-free algorithms only");
    auto* self = static_cast<TuneProblem*>(data);
    const CandidateEvaluation* e = self->At(n, u);
    if (e == nullptr) throw nlopt::forced_stop();
    return e->ok ? MinimisedObjective(self->study_, *e) : kUnusableValue;
  }

  static double Constraint(unsigned n,
                           const double* u,
                           double* grad,
                           void* data) {
    RAILID_CHECK(grad == nullptr, "derivative-free algorithms only");
    auto* ref = static_cast<ConstraintRef*>(data);
    const CandidateEvaluation* e = ref->problem->At(n, u);
    if (e == nullptr) throw nlopt::forced_stop();
    const double v = e->violation[ref->index];
    return std::isnan(v) ? kUnusableValue : v;
  }

  const CandidateEvaluation* best() const {
    return has_best_ ? &best_ : nullptr;
  }
  const std::string& error() const { return error_; }

 private:
  // The evaluation at u, or nullptr after an exception (reason in error_).
  const CandidateEvaluation* At(unsigned n, const double* u) {
    std::vector<double> x(n);
    for (unsigned i = 0; i < n; ++i)
      x[i] = FromUnit(study_.variables[i], std::clamp(u[i], 0.0, 1.0));
    if (has_last_ && x == last_.x) return &last_;
    try {
      last_ = EvaluateCandidate(study_, x);
      has_last_ = true;
    } catch (const std::exception& e) {
      error_ = e.what();
      return nullptr;
    } catch (...) {
      error_ = "unknown exception";
      return nullptr;
    }
    TuneHistoryEntry h{x, last_.objective, -1e300, last_.ok, last_.feasible};
    for (double v : last_.violation)
      h.max_violation = std::isnan(v) ? v : std::max(h.max_violation, v);
    summary_->history.push_back(std::move(h));
    ++summary_->evaluations;
    if (!last_.ok) ++summary_->failed_evaluations;
    if (!has_best_ || BetterCandidate(study_, last_, best_)) {
      best_ = last_;
      has_best_ = true;
    }
    if (options_.progress) {
      options_.progress(
          summary_->evaluations,
          budget_,
          best_.ok ? best_.objective : std::numeric_limits<double>::quiet_NaN(),
          best_.feasible);
    }
    return &last_;
  }

  const Study& study_;
  const TuneOptions& options_;
  int budget_;
  TuneSummary* summary_;
  CandidateEvaluation last_, best_;
  bool has_last_ = false, has_best_ = false;
  std::string error_;
};

// One NLopt stage from u.
TuneStage RunStage(const Study& study,
                   const std::string& name,
                   int evaluations,
                   TuneProblem* problem,
                   std::vector<double>* u) {
  const TuneAlgorithm& info = Algorithm(name);
  const unsigned n = static_cast<unsigned>(u->size());
  nlopt::opt opt(info.algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(&TuneProblem::Objective, problem);
  std::vector<TuneProblem::ConstraintRef> refs;
  for (std::size_t c = 0; c < study.constraints.size(); ++c)
    refs.push_back({problem, c});
  for (auto& ref : refs)
    opt.add_inequality_constraint(&TuneProblem::Constraint, &ref, 0.0);
  opt.set_maxeval(evaluations);
  opt.set_xtol_rel(study.algorithm.xtol_rel);
  if (study.algorithm.population > 0 && info.algorithm == nlopt::GN_ISRES)
    opt.set_population(static_cast<unsigned>(study.algorithm.population));
  if (info.algorithm == nlopt::LN_COBYLA || info.algorithm == nlopt::LN_BOBYQA)
    opt.set_initial_step(0.05);  // 5 % of each variable's range
  double f = 0.0;
  try {
    return StageOf(name, opt.optimize(*u, f));
  } catch (const nlopt::forced_stop&) {
    return {name, TuneTermination::kForcedStop, 0, problem->error()};
  } catch (const nlopt::roundoff_limited&) {
    return {name, TuneTermination::kRoundoffLimited, 0, ""};
  } catch (const std::exception& e) {
    // NLopt reports its own failures (invalid arguments, out of memory)
    // as exceptions; evaluation errors never get there.
    if (!problem->error().empty())
      return {name, TuneTermination::kForcedStop, 0, problem->error()};
    return {name, TuneTermination::kFailure, 0, e.what()};
  }
}

// The before/after evaluation with spectra; after a search stopped by an
// evaluation error the same error may come back: it is then reported in the
// candidate (every quantity not ok) instead of escaping.
CandidateEvaluation GuardedEvaluation(const Study& study,
                                      const std::vector<double>& x) {
  try {
    return EvaluateCandidate(study, x, true);
  } catch (const std::exception& e) {
    CandidateEvaluation failed;
    failed.x = x;
    failed.message = e.what();
    QuantityValue q;
    q.message = e.what();
    for (const ObjectiveTerm& t : study.objective.terms) {
      q.name = QuantityName(t.quantity);
      failed.terms.push_back(q);
    }
    for (const DesignConstraint& c : study.constraints) {
      q.name = QuantityName(c.quantity);
      failed.constraints.push_back(q);
      failed.violation.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    return failed;
  }
}

// The global stage from the start and, when the study asks for one and the
// search did not stop on an error, the refinement from its best point.
void RunStages(const Study& study, TuneProblem* problem, TuneSummary* s) {
  const AlgorithmSpec& a = study.algorithm;
  std::vector<double> u;
  for (std::size_t i = 0; i < s->start.size(); ++i)
    u.push_back(ToUnit(study.variables[i], s->start[i]));
  nlopt::srand(a.seed);
  s->stages.push_back(RunStage(study, a.name, a.max_evaluations, problem, &u));
  if (!a.refine.empty() && problem->error().empty() && problem->best()) {
    std::vector<double> ub;
    for (std::size_t i = 0; i < u.size(); ++i)
      ub.push_back(ToUnit(study.variables[i], problem->best()->x[i]));
    s->stages.push_back(
        RunStage(study, a.refine, a.refine_evaluations, problem, &ub));
  }
  s->stopped_by_error = !problem->error().empty();
}

// The optimum, its parameters and the start and optimum with their spectra.
void EvaluateEnds(const Study& study,
                  const TuneProblem& problem,
                  TuneSummary* s) {
  s->before = GuardedEvaluation(study, s->start);
  if (problem.best()) {
    s->optimum = problem.best()->x;
    s->after = GuardedEvaluation(study, s->optimum);
  } else {
    s->optimum = s->start;
    s->after = s->before;
  }
  s->params = ApplyVariables(study, s->optimum);
}

}  // namespace

std::string ToString(TuneTermination termination) {
  switch (termination) {
    case TuneTermination::kSuccess:
      return "SUCCESS";
    case TuneTermination::kStopvalReached:
      return "STOPVAL_REACHED";
    case TuneTermination::kFtolReached:
      return "FTOL_REACHED";
    case TuneTermination::kXtolReached:
      return "XTOL_REACHED";
    case TuneTermination::kMaxevalReached:
      return "MAXEVAL_REACHED";
    case TuneTermination::kMaxtimeReached:
      return "MAXTIME_REACHED";
    case TuneTermination::kOtherResult:
      return "NLOPT_RESULT";
    case TuneTermination::kRoundoffLimited:
      return "ROUNDOFF_LIMITED";
    case TuneTermination::kForcedStop:
      return "FORCED_STOP";
    case TuneTermination::kFailure:
      return "FAILURE";
  }
  return "";
}

std::string ToString(const TuneStage& stage) {
  std::string out = stage.algorithm + ": " + ToString(stage.termination);
  if (stage.termination == TuneTermination::kOtherResult)
    out += "_" + std::to_string(stage.nlopt_result);
  if (stage.termination == TuneTermination::kForcedStop ||
      stage.termination == TuneTermination::kFailure)
    out += ": " + stage.message;
  return out;
}

std::string TuneSummary::Termination() const {
  std::string out;
  for (const TuneStage& stage : stages)
    out += (out.empty() ? "" : "; ") + ToString(stage);
  return out;
}

std::string TuneSummary::BriefReport(const Study& study) const {
  std::string out;
  AppendFormat(&out,
               "%s: %d evaluations (%d not usable) in %.2f s; %s\n",
               study.file.c_str(),
               evaluations,
               failed_evaluations,
               time_s,
               Termination().c_str());
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    const DesignVariable& v = study.variables[i];
    const BoundSide side = AtBound(v, optimum[i]);
    std::string flag;
    if (side != BoundSide::kInside) {
      AppendFormat(&flag,
                   "  AT ITS %s BOUND %.6g %s: the optimum may lie beyond it "
                   "(widen the bounds)",
                   side == BoundSide::kLower ? "LOWER" : "UPPER",
                   v.bounds[side == BoundSide::kLower ? 0 : 1],
                   v.unit.c_str());
    }
    AppendFormat(&out,
                 "  %-16s %.6g -> %.6g %s%s\n",
                 v.name.c_str(),
                 start[i],
                 optimum[i],
                 v.unit.c_str(),
                 flag.c_str());
  }
  out += CandidateReport("before", study, before);
  out += CandidateReport("after ", study, after);
  return out;
}

BoundSide AtBound(const DesignVariable& v, double x) {
  const double u = ToUnit(v, x);
  if (u <= kAtBoundFraction) return BoundSide::kLower;
  if (u >= 1.0 - kAtBoundFraction) return BoundSide::kUpper;
  return BoundSide::kInside;
}

double FromUnit(const DesignVariable& v, double u) {
  const double lo = v.bounds[0], hi = v.bounds[1];
  if (u <= 0.0) return lo;
  if (u >= 1.0) return hi;
  return v.log_scale ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
}

double ToUnit(const DesignVariable& v, double x) {
  const double lo = v.bounds[0], hi = v.bounds[1];
  const double u =
      v.log_scale ? std::log(x / lo) / std::log(hi / lo) : (x - lo) / (hi - lo);
  return std::clamp(u, 0.0, 1.0);
}

TuneSummary Tune(const Study& study, const TuneOptions& options) {
  options.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  TuneSummary s;
  s.start = StartingPoint(study);
  const AlgorithmSpec& a = study.algorithm;
  TuneProblem problem(
      study, options, a.max_evaluations + a.refine_evaluations, &s);
  RunStages(study, &problem, &s);
  EvaluateEnds(study, problem, &s);
  s.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  return s;
}

}  // namespace railid
