// The sampled phases of search::Optimise before the global algorithm: the warm starts (and the
// prior evaluations), the shifted-Sobol screening and the derived screening (the same sample
// mapped by the caller's projections).
#include <algorithm>
#include <atomic>
#include <optional>

#include "analysis/sampling.h"
#include "search/optimiser_internal.h"

namespace tumbledock::search::internal {

// Warm starts (a previous worst point): evaluated first, in parallel, in their order.
void RunWarmStarts(Search& search) {
  const OptimiseOptions& options = search.options;
  std::vector<Run> warm(options.warm_starts.size());
  for (std::size_t i = 0; i < warm.size(); ++i) {
    warm[i] = search.MakeRun(Phase::kWarmStart, static_cast<int>(i));
  }
  const engine::BatchCodec codec = RunCodec(warm);
  engine::RethrowFirstFailure(engine::RunBatch(
      static_cast<long>(warm.size()),
      [&](long i) { EvaluateAt(warm[i], search.Clamp(options.warm_starts[i])); },
      search.SpreadBatch(codec)));
  for (const Evaluation& e : options.prior) {
    search.result.history.push_back(e);
    search.result.history.back().phase = Phase::kWarmStart;
  }
  for (Run& r : warm) {
    for (Evaluation& e : r.evaluations) search.result.history.push_back(std::move(e));
    if (r.stop_requested) {
      search.stopped = true;
      search.reasons.push_back("warm start: stopped by the objective: " + r.stop_message);
    }
  }
}

void RunScreening(Search& search, Phase phase, bool project, const std::string& name) {
  const OptimiserSettings& s = search.settings;
  const OptimiseOptions& options = search.options;
  const Box& box = search.box;
  const std::size_t n = search.n;
  std::vector<Run> runs(static_cast<std::size_t>(s.screening));
  for (Run& r : runs) r = search.MakeRun(phase, 0);
  std::vector<std::size_t> used(runs.size(), 0);  // projection of each derived point
  // The first point (in index order) whose evaluation asks to stop: points after it are
  // skipped, or dropped if a thread (or another MPI rank, which sees only its own stops) had
  // already taken them, so the phase keeps exactly the points a one-thread run evaluates.
  std::atomic<long> first_stop{s.screening};
  const engine::BatchCodec codec = RunCodec(
      runs, {[&](long i) { return nlohmann::json(used[static_cast<std::size_t>(i)]); },
             [&](long i, const nlohmann::json& j) { used[static_cast<std::size_t>(i)] = j.get<std::size_t>(); }});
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
        x = search.Clamp(*y);
      }
      EvaluateAt(runs[i], x);
      if (runs[i].stop_requested) {
        long seen = first_stop.load();
        while (i < seen && !first_stop.compare_exchange_weak(seen, i)) {
        }
      }
    }, search.SpreadBatch(codec));
  // Every point before the first stop ran on some rank; the stop is the first in index order.
  for (long i = 0; i < s.screening; ++i) {
    if (runs[static_cast<std::size_t>(i)].stop_requested) {
      first_stop.store(i);
      break;
    }
  }
  const long kept = std::min(first_stop.load() + 1, s.screening);
  engine::RethrowFirstFailure(statuses, kept);
  long evaluated = 0;
  for (long i = 0; i < kept; ++i) {
    for (Evaluation& e : runs[i].evaluations) {
      if (project) {
        search.derived_by.push_back({search.result.history.size(), used[static_cast<std::size_t>(i)]});
      }
      search.result.history.push_back(std::move(e));
      ++evaluated;
    }
  }
  if (first_stop.load() < s.screening) {
    search.stopped = true;
    search.reasons.push_back(name + ": stopped at point " + std::to_string(kept - 1) +
                             " by the objective: " + runs[kept - 1].stop_message);
  }
  // A derived screening that mapped nothing (a spherical debris has no principal axes to
  // project on) leaves no trace.
  if (!search.stopped && (evaluated > 0 || !project)) {
    search.reasons.push_back(name + ": " + std::to_string(evaluated) + " shifted-Sobol points");
  }
}

}  // namespace tumbledock::search::internal
