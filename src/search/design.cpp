#include "search/design.h"

#include <chrono>
#include <cmath>

namespace tumbledock::search {
namespace {

/// Adds the cases of an inner search (or its check) to p's capture constraint: those that did
/// not capture within the time limit (a runaway, a failure or an early stop never captures) are
/// misses, and p's objective is worst + penalty·(1 + the miss fraction) when there is any.
void CountCases(const std::vector<Evaluation>& history, const DesignSpec& design, DesignPoint* p) {
  for (const Evaluation& e : history) {
    const PointOutcome o = PointOutcome::FromJson(e.detail);
    if (!(o.captured && o.capture_time <= design.capture_time_limit)) ++p->missed;
  }
  p->cases += static_cast<long>(history.size());
  const double miss_fraction = p->cases > 0 ? static_cast<double>(p->missed) / p->cases : 1.0;
  p->objective = p->worst.search.value +
                 (p->missed > 0 ? design.capture_penalty * (1.0 + miss_fraction) : 0.0);
}

double GeometricMiddle(const DesignVariable& v) { return std::sqrt(v.min * v.max); }

}  // namespace

nlohmann::json DesignValuesJson(const std::vector<DesignVariable>& variables,
                                const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < variables.size(); ++i) j[variables[i].name] = values[i];
  return j;
}

UncertainSet SetAtDesign(const UncertainSet& set, const std::vector<DesignVariable>& variables,
                         const std::vector<double>& values) {
  UncertainSet s = set;
  for (std::size_t i = 0; i < variables.size(); ++i) s.Fix(variables[i].name, {values[i]});
  return s;
}

long DesignSimulationCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const DesignSpec& design, const WorstCaseSettings& inner) {
  WorstCaseSettings s = inner;
  s.optimiser.random_comparison = false;
  const long searches = design.curve_points + design.outer_evaluations + 1;
  return searches * WorstCaseCeiling(base, set, s, 1) +
         2 * WorstCaseCeiling(base, set, CheckSettings(set, inner));
}

DesignResult OptimiseDesign(const scenario::SimulationSpec& base, const UncertainSet& set,
                            const DesignSpec& design, const WorstCaseSettings& inner,
                            std::uint64_t seed, int threads, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignResult result;
  result.variables = design.variables;
  const std::vector<DesignVariable>& vars = design.variables;
  std::vector<double> last_worst;  // warm start of the next inner search
  // `apply` false: the study's own weights (the baseline), `values` only describing them.
  auto evaluate = [&](const std::vector<double>& values, bool apply = true) {
    WorstCaseSettings s = inner;
    s.optimiser.random_comparison = false;  // the design compares weights, not search methods
    if (!last_worst.empty()) s.warm_starts = {last_worst};
    const nlohmann::json tag = DesignValuesJson(vars, values);
    const Progress tagged = [&](const Evaluation& e) {
      if (!progress) return;
      Evaluation copy = e;
      copy.detail["design"] = tag;
      progress(copy);
    };
    DesignPoint p;
    p.values = values;
    // Common random numbers: every design point's inner search uses the same seed.
    p.worst = FindWorstCase(base, apply ? SetAtDesign(set, vars, values) : set, s, seed, threads,
                            tagged);
    CountCases(p.worst.search.history, design, &p);
    last_worst = p.worst.x;
    result.simulations += p.worst.evaluations;
    return p;
  };

  std::vector<int> varied;  // indices into vars
  for (std::size_t i = 0; i < vars.size(); ++i) {
    if (vars[i].Varied()) varied.push_back(static_cast<int>(i));
  }
  std::vector<double> middle;
  for (const DesignVariable& v : vars) middle.push_back(GeometricMiddle(v));

  // (1) The design curve on a log grid of the first varied variable.
  const int axis = varied.empty() ? -1 : varied.front();
  for (int i = 0; i < design.curve_points; ++i) {
    std::vector<double> values = middle;
    if (axis >= 0) {
      const double t = design.curve_points == 1 ? 0.5 : static_cast<double>(i) / (design.curve_points - 1);
      const double l0 = std::log10(vars[axis].min), l1 = std::log10(vars[axis].max);
      values[axis] = std::pow(10.0, l0 + t * (l1 - l0));
    }
    result.curve.push_back(evaluate(values));
  }
  std::size_t best_curve = 0;
  for (std::size_t i = 1; i < result.curve.size(); ++i) {
    if (result.curve[i].objective < result.curve[best_curve].objective) best_curve = i;
  }
  result.best = result.curve[best_curve];

  // (2) Local polish over the log10 of every varied variable.
  if (design.outer_evaluations > 0 && !varied.empty()) {
    Box box;
    Evaluation prior;
    for (int i : varied) {
      box.lower.push_back(std::log10(vars[i].min));
      box.upper.push_back(std::log10(vars[i].max));
      prior.x.push_back(std::log10(result.best.values[i]));
    }
    prior.value = result.best.objective;
    last_worst = result.best.worst.x;
    const Objective outer = [&](const std::vector<double>& y) {
      std::vector<double> values = middle;
      for (std::size_t k = 0; k < varied.size(); ++k) values[varied[k]] = std::pow(10.0, y[k]);
      DesignPoint p = evaluate(values);
      ObjectiveValue v;
      v.detail = DesignValuesJson(vars, values);
      v.value = p.objective;
      result.outer.push_back(std::move(p));
      return v;
    };
    OptimiseOptions o;
    o.settings = inner.optimiser;
    o.settings.max_evaluations = 0;  // the curve was the global phase
    o.settings.screening = 0;
    o.settings.local_algorithm = varied.size() > 1 ? "BOBYQA" : "COBYLA";
    o.settings.local_starts = 1;
    o.settings.local_evaluations = design.outer_evaluations;
    o.settings.random_comparison = false;
    o.maximise = false;
    o.seed = seed;
    o.threads = 1;  // one start: the inner searches keep the threads
    o.failure_value = 1e300;
    o.prior = {prior};
    const OptimiseResult polished = Optimise(outer, box, o);
    result.stop_reason = polished.stop_reason;
    for (const DesignPoint& p : result.outer) {
      if (p.objective < result.best.objective) result.best = p;
    }
  } else {
    result.stop_reason = "design curve only (outer_evaluations = 0)";
  }

  // (3) The independent check of a design's worst case; its cases count towards the constraint.
  auto check = [&](DesignPoint* p, const UncertainSet& at) {
    WorstCaseCheck c = CheckWorstCase(base, at, inner, p->worst, seed, threads);
    result.simulations += c.search.evaluations;
    if (c.counterexample) p->worst = c.search;
    CountCases(c.search.search.history, design, p);
    return c;
  };
  result.check = check(&result.best, SetAtDesign(set, vars, result.best.values));

  // (4) The baseline: the study's own weights, searched and checked the same way, so that the
  // design's gain is measured against what the study would fly without it.
  std::vector<double> own;
  for (const DesignVariable& v : vars) {
    const Matrix6d& R = base.control.sdre.R;
    own.push_back(v.name == "R_wheel" ? R(0, 0) : v.name == "R_thrust" ? R(3, 3) : 1.0);
  }
  result.baseline = evaluate(own, false);
  result.baseline_check = check(&*result.baseline, set);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tumbledock::search
