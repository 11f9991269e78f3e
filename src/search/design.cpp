#include "search/design.h"

#include <chrono>
#include <cmath>

namespace tumbledock::search {
namespace {

UncertainSet WithR(const UncertainSet& set, double R_wheel, double R_thrust) {
  UncertainSet s = set;
  s.Fix("R_wheel", {R_wheel});
  s.Fix("R_thrust", {R_thrust});
  return s;
}

}  // namespace

DesignResult OptimiseDesign(const scenario::SimulationSpec& base, const UncertainSet& set,
                            const search::DesignSpec& design, const WorstCaseSettings& inner,
                            std::uint64_t seed, int threads, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignResult result;
  std::vector<double> last_worst;  // warm start of the next inner search
  auto evaluate = [&](double R_wheel, double R_thrust) {
    WorstCaseSettings s = inner;
    s.optimiser.random_comparison = false;  // the design compares R, not search methods
    if (!last_worst.empty()) s.warm_starts = {last_worst};
    const Progress tagged = [&](const Evaluation& e) {
      if (!progress) return;
      Evaluation copy = e;
      copy.detail["design"] = {{"R_wheel", R_wheel}, {"R_thrust", R_thrust}};
      progress(copy);
    };
    DesignPoint p;
    p.R_wheel = R_wheel;
    p.R_thrust = R_thrust;
    // Common random numbers: every design point's inner search uses the same seed.
    p.worst = FindWorstCase(base, WithR(set, R_wheel, R_thrust), s, seed, threads, tagged);
    p.captured_in_time =
        p.worst.worst.captured && p.worst.worst.capture_time <= design.capture_time_limit;
    p.objective = p.worst.peak_demanded_wheel_momentum +
                  (p.captured_in_time ? 0.0 : design.capture_penalty);
    last_worst = p.worst.x;
    result.simulations += p.worst.evaluations;
    return p;
  };
  const double lw0 = std::log10(design.R_wheel_min), lw1 = std::log10(design.R_wheel_max);
  const double lf0 = std::log10(design.R_thrust_min), lf1 = std::log10(design.R_thrust_max);
  const double R_thrust_mid = std::pow(10.0, 0.5 * (lf0 + lf1));

  // (1) The design curve on a log grid of R̃.
  for (int i = 0; i < design.curve_points; ++i) {
    const double t = design.curve_points == 1 ? 0.5 : static_cast<double>(i) / (design.curve_points - 1);
    result.curve.push_back(evaluate(std::pow(10.0, lw0 + t * (lw1 - lw0)), R_thrust_mid));
  }
  std::size_t best_curve = 0;
  for (std::size_t i = 1; i < result.curve.size(); ++i) {
    if (result.curve[i].objective < result.curve[best_curve].objective) best_curve = i;
  }
  result.best = result.curve[best_curve];

  // (2) Local polish over (log10 R̃[, log10 R_F]).
  const bool vary_thrust = lf1 > lf0;
  if (design.outer_evaluations > 0 && lw1 > lw0) {
    Box box;
    box.lower = {lw0};
    box.upper = {lw1};
    if (vary_thrust) {
      box.lower.push_back(lf0);
      box.upper.push_back(lf1);
    }
    last_worst = result.best.worst.x;
    const Objective outer = [&](const std::vector<double>& y) {
      const double R_wheel = std::pow(10.0, y[0]);
      const double R_thrust = vary_thrust ? std::pow(10.0, y[1]) : R_thrust_mid;
      DesignPoint p = evaluate(R_wheel, R_thrust);
      ObjectiveValue v;
      v.value = p.objective;
      v.detail = {{"R_wheel", R_wheel}, {"R_thrust", R_thrust}};
      result.outer.push_back(std::move(p));
      return v;
    };
    OptimiseOptions o;
    o.settings = inner.optimiser;
    o.settings.max_evaluations = 0;  // the curve was the global phase
    o.settings.local_algorithm = vary_thrust ? "BOBYQA" : "COBYLA";
    o.settings.local_starts = 1;
    o.settings.local_evaluations = design.outer_evaluations;
    o.settings.random_comparison = false;
    o.maximise = false;
    o.seed = seed;
    o.threads = 1;  // one start: the inner searches keep the threads
    o.failure_value = 1e300;
    Evaluation prior;
    prior.x = {std::log10(result.best.R_wheel)};
    if (vary_thrust) prior.x.push_back(std::log10(result.best.R_thrust));
    prior.value = result.best.objective;
    o.prior = {prior};
    const OptimiseResult polished = Optimise(outer, box, o);
    result.stop_reason = polished.stop_reason;
    for (const DesignPoint& p : result.outer) {
      if (p.objective < result.best.objective) result.best = p;
    }
  } else {
    result.stop_reason = "design curve only (outer_evaluations = 0)";
  }
  result.best_R_wheel = result.best.R_wheel;
  result.best_R_thrust = result.best.R_thrust;
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tumbledock::search
