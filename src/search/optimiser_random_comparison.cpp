// The random-sampling comparison of search::Optimise: as many uniform points of the box as the
// search evaluated, u ~ Philox(seed, index, dimension), evaluated in parallel and kept in index
// order (not part of the search's history or its best point).
#include "analysis/sampling.h"
#include "search/optimiser_internal.h"

namespace tumbledock::search::internal {

void RunRandomComparison(Search& search) {
  OptimiseResult& result = search.result;
  const Box& box = search.box;
  const std::size_t n = search.n;
  const long budget = result.evaluations;
  std::vector<Run> runs(static_cast<std::size_t>(budget));
  for (Run& r : runs) r = search.MakeRun(Phase::kRandom, 0);
  const engine::BatchCodec codec = RunCodec(runs);
  engine::RethrowFirstFailure(engine::RunBatch(budget, [&](long i) {
      std::vector<double> x(n);
      for (std::size_t k = 0; k < n; ++k) {
        const double u = analysis::PhiloxUniform(search.options.seed, static_cast<std::uint64_t>(i),
                                                 static_cast<std::uint32_t>(k), kRandomStream);
        x[k] = box.lower[k] + u * (box.upper[k] - box.lower[k]);
      }
      EvaluateAt(runs[i], x);
    }, search.SpreadBatch(codec)));
  for (long i = 0; i < budget; ++i) {
    Evaluation e = runs[i].evaluations.front();
    e.index = i;
    if (i == 0 || Better(e.value, result.random_best_value, search.options.maximise)) {
      result.random_best_value = e.value;
      result.random_best_x = e.x;
    }
    result.random.push_back(std::move(e));
  }
}

}  // namespace tumbledock::search::internal
