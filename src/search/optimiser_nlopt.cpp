// The NLopt driver of search::Optimise: algorithm names, one run's evaluations with the guards of
// optimiser.h (non-finite values, the objective's exceptions and stop requests), the global phase
// and one local polish.
#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <nlopt.hpp>
#include <stdexcept>

#include "search/optimiser_internal.h"

namespace tumbledock::search::internal {
namespace {

std::string ResultText(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "objective reached stopval";
    case nlopt::FTOL_REACHED: return "relative change of the objective below ftol_rel";
    case nlopt::XTOL_REACHED: return "relative change of x below xtol_rel";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget reached";
    case nlopt::MAXTIME_REACHED: return "time limit reached";
    default: return "NLopt result " + std::to_string(static_cast<int>(r));
  }
}

double NloptObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  Run& run = *static_cast<Run*>(data);
  if (run.budget > 0 && static_cast<long>(run.evaluations.size()) >= run.budget) {
    run.budget_spent = true;
    throw nlopt::forced_stop();
  }
  try {
    const Evaluation e = EvaluateAt(run, std::vector<double>(x, x + n));
    if (run.stop_requested) throw nlopt::forced_stop();
    return e.value;
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (...) {
    run.error = std::current_exception();  // rethrown with its message after optimize()
    throw nlopt::forced_stop();
  }
}

}  // namespace

nlopt::algorithm GlobalAlgorithm(const std::string& name) {
  if (name == "DIRECT") return nlopt::GN_DIRECT;
  if (name == "DIRECT_L") return nlopt::GN_DIRECT_L;
  if (name == "CRS2") return nlopt::GN_CRS2_LM;
  if (name == "MLSL") return nlopt::G_MLSL_LDS;
  if (name == "ISRES") return nlopt::GN_ISRES;
  if (name == "ESCH") return nlopt::GN_ESCH;
  throw std::invalid_argument("unknown global algorithm \"" + name + "\"");
}

nlopt::algorithm LocalAlgorithm(const std::string& name, unsigned n) {
  if (name == "BOBYQA") return n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA;  // BOBYQA needs n ≥ 2
  if (name == "COBYLA") return nlopt::LN_COBYLA;
  if (name == "NELDERMEAD") return nlopt::LN_NELDERMEAD;
  if (name == "SBPLX") return nlopt::LN_SBPLX;
  throw std::invalid_argument("unknown local algorithm \"" + name + "\"");
}

Evaluation EvaluateAt(Run& run, const std::vector<double>& x_asked) {
  Evaluation e;
  e.index = static_cast<long>(run.evaluations.size());
  e.phase = run.phase;
  e.start = run.start;
  std::vector<double> x = x_asked;
  if (run.projection != nullptr) {
    if (std::optional<std::vector<double>> y = (*run.projection)(x_asked); y && y->size() == x.size()) {
      x = std::move(*y);
    }
  }
  e.x = x;
  // An answer already in the restart journal is not simulated again (search/evaluation_cache.h).
  EvaluationCache* cache = run.options->cache;
  const std::string key = cache != nullptr ? EvaluationCache::Key(run.options->identity, x) : "";
  const std::optional<CachedAnswer> known = cache != nullptr ? cache->Find(key) : std::nullopt;
  ObjectiveValue v;
  if (known) {
    v = {known->value, known->failed, known->detail, known->stop};
  } else {
    v = (*run.objective)(x);
  }
  e.failed = v.failed;
  if (!std::isfinite(v.value)) {
    v.value = run.options->failure_value;
    e.failed = true;
    v.detail["non_finite_objective"] = true;
  }
  e.value = v.value;
  e.detail = std::move(v.detail);
  e.stop = v.stop;
  // Kept as the search saw it (after the guards), so a replay goes through them unchanged.
  if (cache != nullptr && !known) cache->Record(key, {e.value, e.failed, e.stop, e.detail});
  if (v.stop) {
    run.stop_requested = true;
    if (e.detail.contains("stop_message")) run.stop_message = e.detail["stop_message"];
  }
  run.evaluations.push_back(e);
  if (*run.observer) {
    const std::lock_guard<std::mutex> lock(*run.observer_mutex);
    (*run.observer)(e);
  }
  return e;
}

std::string RunNlopt(nlopt::opt& opt, Run& run, std::vector<double> x) {
  opt.set_max_objective(NloptObjective, &run);
  if (!run.options->maximise) opt.set_min_objective(NloptObjective, &run);
  run.budget = opt.get_maxeval();
  double f = 0.0;
  std::string reason;
  try {
    reason = ResultText(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
    reason = run.stop_requested ? "stopped by the objective: " + run.stop_message
             : run.budget_spent ? ResultText(nlopt::MAXEVAL_REACHED)
                                : "forced stop";
  } catch (const nlopt::roundoff_limited&) {
    reason = "round-off limited";
  } catch (const std::exception& e) {
    if (!run.error) reason = std::string("NLopt: ") + e.what();
  }
  if (run.error) std::rethrow_exception(run.error);
  return reason;
}

void Configure(nlopt::opt& opt, const Box& box, const OptimiserSettings& s, long budget) {
  opt.set_lower_bounds(box.lower);
  opt.set_upper_bounds(box.upper);
  opt.set_maxeval(static_cast<int>(std::max<long>(1, budget)));
  if (s.xtol_rel > 0) opt.set_xtol_rel(s.xtol_rel);
  if (s.ftol_rel > 0) opt.set_ftol_rel(s.ftol_rel);
  if (s.max_time_s > 0) opt.set_maxtime(s.max_time_s);
}

// Global phase: NLopt's algorithms are sequential; seeded for the stochastic ones.
void RunGlobal(Search& search, nlopt::algorithm global) {
  const OptimiserSettings& s = search.settings;
  const std::size_t n = search.n;
  const Box& box = search.box;
  nlopt::srand(search.options.seed);
  nlopt::opt opt(global, static_cast<unsigned>(n));
  Configure(opt, box, s, s.max_evaluations);
  if (s.population > 0) opt.set_population(static_cast<unsigned>(s.population));
  if (global == nlopt::G_MLSL_LDS) {
    nlopt::opt local(LocalAlgorithm(s.local_algorithm, static_cast<unsigned>(n)),
                     static_cast<unsigned>(n));
    if (s.xtol_rel > 0) local.set_xtol_rel(s.xtol_rel);
    if (s.ftol_rel > 0) local.set_ftol_rel(s.ftol_rel);
    local.set_maxeval(static_cast<int>(std::max<long>(1, s.local_evaluations)));
    opt.set_local_optimizer(local);
  }
  std::vector<double> x0(n);
  for (std::size_t i = 0; i < n; ++i) x0[i] = 0.5 * (box.lower[i] + box.upper[i]);
  if (!search.options.initial_x.empty()) x0 = search.Clamp(search.options.initial_x);
  Run run = search.MakeRun(Phase::kGlobal, 0);
  search.reasons.push_back("global " + s.algorithm + ": " + RunNlopt(opt, run, x0));
  search.stopped = run.stop_requested;
  for (Evaluation& e : run.evaluations) search.result.history.push_back(std::move(e));
}

std::string Search::RunPolish(Run& run, const std::vector<double>& x0) const {
  nlopt::opt local(LocalAlgorithm(settings.local_algorithm, static_cast<unsigned>(n)),
                   static_cast<unsigned>(n));
  Configure(local, box, settings, settings.local_evaluations);
  std::vector<double> step(n);
  for (std::size_t k = 0; k < n; ++k) step[k] = kPolishStep * (box.upper[k] - box.lower[k]);
  local.set_initial_step(step);
  return RunNlopt(local, run, x0);
}

}  // namespace tumbledock::search::internal
