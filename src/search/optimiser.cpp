#include "search/optimiser.h"


#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <nlopt.hpp>
#include <stdexcept>

#include "analysis/sampling.h"
#include "engine/batch.h"

namespace tumbledock::search {
namespace {

using Clock = std::chrono::steady_clock;

/// Philox stream of the random comparison (a word no other sampler of the project uses).
constexpr std::uint32_t kRandomStream = 0x5EA4C0u;
/// Philox stream of the screening sample's Sobol shift.
constexpr std::uint32_t kScreeningStream = 0x5C4EE7u;
/// Two polish starts closer than this (in box-normalised coordinates, Euclidean) are one start.
constexpr double kDistinctStart = 0.05;
/// First trust-region radius of a polish as a fraction of each box side: a polish refines the
/// global phase's basin, it does not search the box again.
constexpr double kPolishStep = 0.05;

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

/// One NLopt run's bookkeeping: its evaluations, the objective's exception, a stop request.
struct Run {
  const Objective* objective = nullptr;
  const OptimiseOptions* options = nullptr;
  const EvaluationObserver* observer = nullptr;
  std::mutex* observer_mutex = nullptr;
  Phase phase = Phase::kGlobal;
  int start = 0;
  std::vector<Evaluation> evaluations;
  std::exception_ptr error;
  bool stop_requested = false;
  std::string stop_message;
  /// The derived polish: each point NLopt asks for is mapped by this projection first (the
  /// history records the point evaluated).
  const OptimiseOptions::Projection* projection = nullptr;
};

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
  ObjectiveValue v = (*run.objective)(x);
  e.failed = v.failed;
  if (!std::isfinite(v.value)) {
    v.value = run.options->failure_value;
    e.failed = true;
    v.detail["non_finite_objective"] = true;
  }
  e.value = v.value;
  e.detail = std::move(v.detail);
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

double NloptObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  Run& run = *static_cast<Run*>(data);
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

/// Runs `opt` from x and returns its stop reason; the objective's own exception is rethrown.
std::string RunNlopt(nlopt::opt& opt, Run& run, std::vector<double> x) {
  opt.set_max_objective(NloptObjective, &run);
  if (!run.options->maximise) opt.set_min_objective(NloptObjective, &run);
  double f = 0.0;
  std::string reason;
  try {
    reason = ResultText(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
    reason = run.stop_requested ? "stopped by the objective: " + run.stop_message : "forced stop";
  } catch (const nlopt::roundoff_limited&) {
    reason = "round-off limited";
  } catch (const std::exception& e) {
    if (!run.error) reason = std::string("NLopt: ") + e.what();
  }
  if (run.error) std::rethrow_exception(run.error);
  return reason;
}

bool Better(double a, double b, bool maximise) { return maximise ? a > b : a < b; }

void Configure(nlopt::opt& opt, const Box& box, const OptimiserSettings& s, long budget) {
  opt.set_lower_bounds(box.lower);
  opt.set_upper_bounds(box.upper);
  opt.set_maxeval(static_cast<int>(std::max<long>(1, budget)));
  if (s.xtol_rel > 0) opt.set_xtol_rel(s.xtol_rel);
  if (s.ftol_rel > 0) opt.set_ftol_rel(s.ftol_rel);
  if (s.max_time_s > 0) opt.set_maxtime(s.max_time_s);
}

double NormalisedDistance(const std::vector<double>& a, const std::vector<double>& b,
                          const Box& box) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = box.upper[i] - box.lower[i];
    const double d = w > 0 ? (a[i] - b[i]) / w : 0.0;
    d2 += d * d;
  }
  return std::sqrt(d2);
}

}  // namespace

const char* ToString(Phase phase) {
  switch (phase) {
    case Phase::kWarmStart: return "warm_start";
    case Phase::kScreening: return "screening";
    case Phase::kGlobal: return "global";
    case Phase::kDerived: return "derived";
    case Phase::kLocal: return "local";
    case Phase::kRandom: return "random";
  }
  return "unknown";
}

nlohmann::json Evaluation::ToJson() const {
  nlohmann::json j{{"index", index}, {"phase", ToString(phase)}, {"x", x},
                   {"value", value}, {"failed", failed}};
  if (phase == Phase::kLocal || phase == Phase::kDerived) j["start"] = start;
  if (detail.is_object()) {
    for (const auto& [k, v] : detail.items()) j[k] = v;
  }
  return j;
}

const std::vector<std::string>& GlobalAlgorithmNames() {
  static const std::vector<std::string> names = {"DIRECT", "DIRECT_L", "CRS2", "MLSL", "ISRES", "ESCH"};
  return names;
}
const std::vector<std::string>& LocalAlgorithmNames() {
  static const std::vector<std::string> names = {"BOBYQA", "COBYLA", "NELDERMEAD", "SBPLX", "none"};
  return names;
}

std::vector<double> BestSoFar(const std::vector<Evaluation>& history, bool maximise) {
  std::vector<double> best;
  for (const Evaluation& e : history) {
    best.push_back(best.empty() || Better(e.value, best.back(), maximise) ? e.value : best.back());
  }
  return best;
}

OptimiseResult Optimise(const Objective& objective, const Box& box, const OptimiseOptions& options,
                        const EvaluationObserver& observer) {
  const Clock::time_point t0 = Clock::now();
  const std::size_t n = box.lower.size();
  if (n == 0) throw std::invalid_argument("the search box has no coordinates");
  if (box.upper.size() != n) throw std::invalid_argument("search box bounds differ in size");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(box.lower[i] < box.upper[i])) {
      throw std::invalid_argument("search box coordinate " + std::to_string(i) + ": lower " +
                                  std::to_string(box.lower[i]) + " is not below upper " +
                                  std::to_string(box.upper[i]));
    }
  }
  const OptimiserSettings& s = options.settings;
  const nlopt::algorithm global = GlobalAlgorithm(s.algorithm);
  const bool polish = s.local_algorithm != "none" && s.local_evaluations > 0 && s.local_starts > 0;
  engine::BatchOptions batch;
  batch.threads = std::max(1, options.threads);
  std::mutex observer_mutex;
  auto make_run = [&](Phase phase, int start) {
    Run r;
    r.objective = &objective;
    r.options = &options;
    r.observer = &observer;
    r.observer_mutex = &observer_mutex;
    r.phase = phase;
    r.start = start;
    return r;
  };
  auto clamp = [&](std::vector<double> x) {
    for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], box.lower[i], box.upper[i]);
    return x;
  };

  OptimiseResult result;
  std::vector<std::string> reasons;

  // Warm starts (a previous worst point): evaluated first, in parallel, in their order.
  std::vector<Run> warm(options.warm_starts.size());
  for (std::size_t i = 0; i < warm.size(); ++i) warm[i] = make_run(Phase::kWarmStart, static_cast<int>(i));
  engine::RethrowFirstFailure(engine::RunBatch(
      static_cast<long>(warm.size()),
      [&](long i) { EvaluateAt(warm[i], clamp(options.warm_starts[i])); }, batch));
  bool stopped = false;
  for (const Evaluation& e : options.prior) {
    result.history.push_back(e);
    result.history.back().phase = Phase::kWarmStart;
  }
  for (Run& r : warm) {
    for (Evaluation& e : r.evaluations) result.history.push_back(std::move(e));
    if (r.stop_requested) {
      stopped = true;
      reasons.push_back("warm start: stopped by the objective: " + r.stop_message);
    }
  }

  // Screening: a shifted Sobol sample, in parallel, combined in index order. `project` (or
  // null): point i is mapped by the first projection, from i mod P on, that returns one (the
  // derived screening); points no projection maps are skipped.
  // Derived evaluations: (history index, projection that made it).
  std::vector<std::pair<std::size_t, std::size_t>> derived_by;
  auto screen = [&](Phase phase, bool project, const std::string& name) {
    std::vector<Run> runs(static_cast<std::size_t>(s.screening));
    for (Run& r : runs) r = make_run(phase, 0);
    std::vector<std::size_t> used(runs.size(), 0);  // projection of each derived point
    // The first point (in index order) whose evaluation asks to stop: points after it are
    // skipped, or dropped if a thread had already taken them, so the phase keeps exactly the
    // points a one-thread run evaluates.
    std::atomic<long> first_stop{s.screening};
    const std::vector<engine::EvaluationStatus> statuses = engine::RunBatch(s.screening, [&](long i) {
        if (i > first_stop.load()) return;
        const std::vector<double> u =
            analysis::ShiftedSobolPoint(options.seed, kScreeningStream, i, static_cast<int>(n));
        std::vector<double> x(n);
        for (std::size_t k = 0; k < n; ++k) x[k] = box.lower[k] + u[k] * (box.upper[k] - box.lower[k]);
        if (project) {
          const std::size_t P = options.projections.size();
          std::optional<std::vector<double>> y;
          for (std::size_t k = 0; k < P && !y; ++k) {
            used[static_cast<std::size_t>(i)] = (static_cast<std::size_t>(i) + k) % P;
            y = options.projections[used[static_cast<std::size_t>(i)]](x);
          }
          if (!y || y->size() != n) return;
          x = clamp(*y);
        }
        EvaluateAt(runs[i], x);
        if (runs[i].stop_requested) {
          long seen = first_stop.load();
          while (i < seen && !first_stop.compare_exchange_weak(seen, i)) {
          }
        }
      }, batch);
    const long kept = std::min(first_stop.load() + 1, s.screening);
    engine::RethrowFirstFailure(statuses, kept);
    long evaluated = 0;
    for (long i = 0; i < kept; ++i) {
      for (Evaluation& e : runs[i].evaluations) {
        if (project) derived_by.push_back({result.history.size(), used[static_cast<std::size_t>(i)]});
        result.history.push_back(std::move(e));
        ++evaluated;
      }
    }
    if (first_stop.load() < s.screening) {
      stopped = true;
      reasons.push_back(name + ": stopped at point " + std::to_string(kept - 1) +
                        " by the objective: " + runs[kept - 1].stop_message);
    }
    // A derived screening that mapped nothing (a spherical debris has no principal axes to
    // project on) leaves no trace.
    if (!stopped && (evaluated > 0 || !project)) {
      reasons.push_back(name + ": " + std::to_string(evaluated) + " shifted-Sobol points");
    }
  };
  if (!stopped && s.screening > 0) screen(Phase::kScreening, false, "screening");
  // The same sample on the projections' sets (a set of measure zero the sample never hits).
  if (!stopped && s.screening > 0 && !options.projections.empty()) {
    screen(Phase::kDerived, true, "derived screening");
  }

  // Global phase: NLopt's algorithms are sequential; seeded for the stochastic ones.
  if (!stopped && s.max_evaluations > 0) {
    nlopt::srand(options.seed);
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
    if (!options.initial_x.empty()) x0 = clamp(options.initial_x);
    Run run = make_run(Phase::kGlobal, 0);
    reasons.push_back("global " + s.algorithm + ": " + RunNlopt(opt, run, x0));
    stopped = run.stop_requested;
    for (Evaluation& e : run.evaluations) result.history.push_back(std::move(e));
  }

  // One local polish (settings' local algorithm and budget) of `run` from x0; its stop reason.
  auto run_polish = [&](Run& run, const std::vector<double>& x0) {
    nlopt::opt local(LocalAlgorithm(s.local_algorithm, static_cast<unsigned>(n)),
                     static_cast<unsigned>(n));
    Configure(local, box, s, s.local_evaluations);
    std::vector<double> step(n);
    for (std::size_t k = 0; k < n; ++k) step[k] = kPolishStep * (box.upper[k] - box.lower[k]);
    local.set_initial_step(step);
    return RunNlopt(local, run, x0);
  };

  // The best `count` distinct points of the history (not failed), best first.
  auto best_distinct = [&](int count) {
    std::vector<const Evaluation*> order;
    for (const Evaluation& e : result.history) order.push_back(&e);
    std::stable_sort(order.begin(), order.end(), [&](const Evaluation* a, const Evaluation* b) {
      return Better(a->value, b->value, options.maximise);
    });
    std::vector<std::vector<double>> best;
    for (const Evaluation* e : order) {
      if (static_cast<int>(best.size()) >= count) break;
      if (e->failed) continue;
      bool distinct = true;
      for (const std::vector<double>& x : best) {
        distinct = distinct && NormalisedDistance(x, e->x, box) > kDistinctStart;
      }
      if (distinct) best.push_back(e->x);
    }
    return best;
  };

  // Derived points of the best so far (sequential, in (point, projection) order: there are few).
  if (!options.projections.empty() && !stopped && !result.history.empty()) {
    long made = 0;
    for (const std::vector<double>& x : best_distinct(std::max(1, s.local_starts))) {
      for (std::size_t k = 0; k < options.projections.size() && !stopped; ++k) {
        const std::optional<std::vector<double>> y = options.projections[k](x);
        if (!y || y->size() != n || NormalisedDistance(*y, x, box) <= kDistinctStart) continue;
        Run run = make_run(Phase::kDerived, 0);
        EvaluateAt(run, clamp(*y));
        ++made;
        for (Evaluation& e : run.evaluations) {
          derived_by.push_back({result.history.size(), k});
          result.history.push_back(std::move(e));
        }
        if (run.stop_requested) {
          stopped = true;
          reasons.push_back("derived: stopped by the objective: " + run.stop_message);
        }
      }
    }
    if (!stopped && made > 0) reasons.push_back("derived: " + std::to_string(made) + " points");
  }
  // A polish of f∘projection from the best derived point, with the projection that made it: it
  // searches along the projection's set (the coordinates the projection overrides are flat for
  // it), which a polish of f leaves at once.
  if (polish && !stopped && !derived_by.empty()) {
    const std::pair<std::size_t, std::size_t>* best = nullptr;
    for (const auto& d : derived_by) {
      const Evaluation& e = result.history[d.first];
      if (!e.failed && (best == nullptr || Better(e.value, result.history[best->first].value, options.maximise))) {
        best = &d;
      }
    }
    if (best != nullptr) {
      Run run = make_run(Phase::kDerived, 1);
      run.projection = &options.projections[best->second];
      const std::vector<double> x0 = result.history[best->first].x;
      reasons.push_back("derived polish " + s.local_algorithm + ": " + run_polish(run, x0));
      stopped = run.stop_requested;
      for (Evaluation& e : run.evaluations) result.history.push_back(std::move(e));
    }
  }

  // Local polish from the best distinct points so far, in parallel, combined in start order.
  if (polish && !stopped) {
    const std::vector<std::vector<double>> starts = best_distinct(s.local_starts);
    std::vector<Run> runs(starts.size());
    for (std::size_t i = 0; i < runs.size(); ++i) runs[i] = make_run(Phase::kLocal, static_cast<int>(i));
    std::vector<std::string> local_reasons(starts.size());
    // One start runs inline (engine/batch.h), so an objective that parallelises itself (design's
    // inner search) keeps the threads.
    engine::RethrowFirstFailure(engine::RunBatch(
        static_cast<long>(starts.size()),
        [&](long i) { local_reasons[i] = run_polish(runs[i], starts[i]); }, batch));
    for (std::size_t i = 0; i < runs.size(); ++i) {
      reasons.push_back("polish " + std::to_string(i) + " " + s.local_algorithm + ": " +
                        local_reasons[i]);
      for (Evaluation& e : runs[i].evaluations) result.history.push_back(std::move(e));
    }
  }

  for (std::size_t i = 0; i < result.history.size(); ++i) {
    Evaluation& e = result.history[i];
    e.index = static_cast<long>(i);
    if (e.failed) ++result.failed;
    if (i == 0 || Better(e.value, result.value, options.maximise)) {
      result.value = e.value;
      result.x = e.x;
    }
  }
  result.evaluations = static_cast<long>(result.history.size());
  for (const std::string& r : reasons) {
    result.stop_reason += (result.stop_reason.empty() ? "" : "; ") + r;
  }

  // Random sampling with the same budget: u ~ Philox(seed, index, dimension), in parallel.
  if (s.random_comparison) {
    const long budget = result.evaluations;
    std::vector<Run> runs(static_cast<std::size_t>(budget));
    for (Run& r : runs) r = make_run(Phase::kRandom, 0);
    engine::RethrowFirstFailure(engine::RunBatch(budget, [&](long i) {
        std::vector<double> x(n);
        for (std::size_t k = 0; k < n; ++k) {
          const double u = analysis::PhiloxUniform(options.seed, static_cast<std::uint64_t>(i),
                                                   static_cast<std::uint32_t>(k), kRandomStream);
          x[k] = box.lower[k] + u * (box.upper[k] - box.lower[k]);
        }
        EvaluateAt(runs[i], x);
      }, batch));
    for (long i = 0; i < budget; ++i) {
      Evaluation e = runs[i].evaluations.front();
      e.index = i;
      if (i == 0 || Better(e.value, result.random_best_value, options.maximise)) {
        result.random_best_value = e.value;
        result.random_best_x = e.x;
      }
      result.random.push_back(std::move(e));
    }
  }
  result.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace tumbledock::search
