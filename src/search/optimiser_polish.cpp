// The phases of search::Optimise after the global algorithm: the caller's derived points of the
// best so far, a polish of f∘projection from the best derived point, and the local polish from
// the best distinct points of all earlier phases.
#include <algorithm>
#include <optional>

#include "search/optimiser_internal.h"

namespace tumbledock::search::internal {

std::vector<std::vector<double>> Search::BestDistinct(int count) const {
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
}

// Derived points of the best so far (sequential, in (point, projection) order: there are few).
void RunDerivedPoints(Search& search) {
  const OptimiseOptions& options = search.options;
  long made = 0;
  for (const std::vector<double>& x : search.BestDistinct(std::max(1, search.settings.local_starts))) {
    for (std::size_t k = 0; k < options.projections.size() && !search.stopped; ++k) {
      const std::optional<std::vector<double>> y = options.projections[k](x);
      if (!y || y->size() != search.n || NormalisedDistance(*y, x, search.box) <= kDistinctStart) {
        continue;
      }
      Run run = search.MakeRun(Phase::kDerived, 0);
      EvaluateAt(run, search.Clamp(*y));
      ++made;
      for (Evaluation& e : run.evaluations) {
        search.derived_by.push_back({search.result.history.size(), k});
        search.result.history.push_back(std::move(e));
      }
      if (run.stop_requested) {
        search.stopped = true;
        search.reasons.push_back("derived: stopped by the objective: " + run.stop_message);
      }
    }
  }
  if (!search.stopped && made > 0) search.reasons.push_back("derived: " + std::to_string(made) + " points");
}

// A polish of f∘projection from the best derived point, with the projection that made it: it
// searches along the projection's set (the coordinates the projection overrides are flat for
// it), which a polish of f leaves at once.
void RunDerivedPolish(Search& search) {
  const std::vector<Evaluation>& history = search.result.history;
  const std::pair<std::size_t, std::size_t>* best = nullptr;
  for (const auto& d : search.derived_by) {
    const Evaluation& e = history[d.first];
    if (!e.failed && (best == nullptr || Better(e.value, history[best->first].value, search.options.maximise))) {
      best = &d;
    }
  }
  if (best == nullptr) return;
  Run run = search.MakeRun(Phase::kDerived, 1);
  run.projection = &search.options.projections[best->second];
  const std::vector<double> x0 = history[best->first].x;
  search.reasons.push_back("derived polish " + search.settings.local_algorithm + ": " +
                           search.RunPolish(run, x0));
  search.stopped = run.stop_requested;
  for (Evaluation& e : run.evaluations) search.result.history.push_back(std::move(e));
}

// Local polish from the best distinct points so far, in parallel, combined in start order.
void RunLocalPolish(Search& search) {
  const std::vector<std::vector<double>> starts = search.BestDistinct(search.settings.local_starts);
  std::vector<Run> runs(starts.size());
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i] = search.MakeRun(Phase::kLocal, static_cast<int>(i));
  std::vector<std::string> local_reasons(starts.size());
  // One start runs inline (engine/batch.h), so an objective that parallelises itself (design's
  // inner search) keeps the threads.
  const engine::BatchCodec codec = RunCodec(
      runs, {[&](long i) { return nlohmann::json(local_reasons[static_cast<std::size_t>(i)]); },
             [&](long i, const nlohmann::json& j) {
               local_reasons[static_cast<std::size_t>(i)] = j.get<std::string>();
             }});
  engine::RethrowFirstFailure(engine::RunBatch(
      static_cast<long>(starts.size()),
      [&](long i) { local_reasons[i] = search.RunPolish(runs[i], starts[i]); },
      search.SpreadBatch(codec)));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    search.reasons.push_back("polish " + std::to_string(i) + " " + search.settings.local_algorithm +
                             ": " + local_reasons[i]);
    for (Evaluation& e : runs[i].evaluations) search.result.history.push_back(std::move(e));
  }
}

}  // namespace tumbledock::search::internal
