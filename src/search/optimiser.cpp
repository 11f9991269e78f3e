// search::Optimise: the order of its phases (optimiser.h) and the public helpers. The phases live
// beside it (optimiser_internal.h lists them).
#include "search/optimiser.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "search/optimiser_internal.h"

namespace tumbledock::search {

namespace internal {

Search::Search(const Objective& objective, const Box& box, const OptimiseOptions& options,
               const EvaluationObserver& observer)
    : objective(objective),
      box(box),
      options(options),
      observer(observer),
      settings(options.settings),
      n(box.lower.size()),
      polish(settings.local_algorithm != "none" && settings.local_evaluations > 0 &&
             settings.local_starts > 0) {
  batch.threads = std::max(1, options.threads);
}

Run Search::MakeRun(Phase phase, int start) {
  Run r;
  r.objective = &objective;
  r.options = &options;
  r.observer = &observer;
  r.observer_mutex = &observer_mutex;
  r.phase = phase;
  r.start = start;
  return r;
}

engine::BatchOptions Search::SpreadBatch(const engine::BatchCodec& codec) const {
  engine::BatchOptions spread = batch;
  spread.codec = &codec;
  return spread;
}

std::vector<double> Search::Clamp(std::vector<double> x) const {
  for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], box.lower[i], box.upper[i]);
  return x;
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

}  // namespace internal

using internal::Better;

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

long EvaluationCeiling(const OptimiserSettings& s, long warm_starts, long projections) {
  const bool polish = s.local_algorithm != "none";
  long search = warm_starts + s.screening + s.max_evaluations;
  if (projections > 0) {
    search += s.screening + s.local_starts * projections + (polish ? s.local_evaluations : 0);
  }
  if (polish) search += s.local_starts * s.local_evaluations;
  return s.random_comparison ? 2 * search : search;
}

OptimiseResult Optimise(const Objective& objective, const Box& box, const OptimiseOptions& options,
                        const EvaluationObserver& observer) {
  using Clock = std::chrono::steady_clock;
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
  const nlopt::algorithm global = internal::GlobalAlgorithm(s.algorithm);
  internal::Search search(objective, box, options, observer);

  internal::RunWarmStarts(search);
  if (!search.stopped && s.screening > 0) {
    internal::RunScreening(search, Phase::kScreening, false, "screening");
  }
  // The same sample on the projections' sets (a set of measure zero the sample never hits).
  if (!search.stopped && s.screening > 0 && !options.projections.empty()) {
    internal::RunScreening(search, Phase::kDerived, true, "derived screening");
  }
  if (!search.stopped && s.max_evaluations > 0) internal::RunGlobal(search, global);
  if (!options.projections.empty() && !search.stopped && !search.result.history.empty()) {
    internal::RunDerivedPoints(search);
  }
  if (search.polish && !search.stopped && !search.derived_by.empty()) {
    internal::RunDerivedPolish(search);
  }
  if (search.polish && !search.stopped) internal::RunLocalPolish(search);

  OptimiseResult& result = search.result;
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
  for (const std::string& r : search.reasons) {
    result.stop_reason += (result.stop_reason.empty() ? "" : "; ") + r;
  }

  if (s.random_comparison) internal::RunRandomComparison(search);
  result.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  return std::move(result);
}

}  // namespace tumbledock::search
