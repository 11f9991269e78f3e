#pragma once
/// A thin NLopt wrapper: maximise (or minimise) f(x) over a box lower ≤ x ≤ upper.
///
/// Phases: warm starts; a screening sample (settings.screening points of a Sobol sequence shifted
/// by the seed, evaluated in parallel); a global algorithm over the whole box (by name: DIRECT,
/// DIRECT_L, CRS2, MLSL, ISRES, ESCH; skipped when max_evaluations is 0); the caller's derived
/// points of the best so far (OptimiseOptions::projections); then a local polish
/// (BOBYQA, COBYLA, NELDERMEAD, SBPLX or none) from the best `local_starts` distinct points of
/// all earlier phases, so the result is never worse than its own screening sample or warm starts. NLopt's global algorithms
/// are sequential, so the polish starts run in parallel (OpenMP), each its own nlopt::opt, and
/// are combined in start order: the result does not depend on the thread count. The optional
/// random-sampling comparison (same budget, Philox points keyed by (seed, index)) also runs in
/// parallel and in index order.
///
/// Guards (LIBRARIES.md): NLopt never sees NaN/inf — a non-finite value is replaced by
/// `failure_value` (documented by the caller) and the evaluation is marked failed; an exception
/// thrown by the objective stops the search (nlopt::forced_stop) and is rethrown to the caller
/// with its own message. Stochastic algorithms are seeded with nlopt::srand(seed).
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "search/evaluation_cache.h"
#include "search/search_settings.h"

namespace tumbledock::search {


/// What one objective evaluation returns. `value` is what is optimised; `detail` is copied into
/// the evaluation's history record (status, metrics, parameters: anything the caller wants).
struct ObjectiveValue {
  double value = 0.0;
  bool failed = false;         ///< a numerical failure (value is then a documented stand-in)
  nlohmann::json detail = nlohmann::json::object();
  bool stop = false;           ///< ask the search to stop (e.g. "a saturating case was found")
};
/// Evaluated concurrently from several threads in the parallel phases: no shared mutable state.
using Objective = std::function<ObjectiveValue(const std::vector<double>& x)>;

enum class Phase { kWarmStart, kScreening, kGlobal, kDerived, kLocal, kRandom };
const char* ToString(Phase phase);

struct Evaluation {
  long index = 0;              ///< position in the history (phase order, then start/sample order)
  Phase phase = Phase::kGlobal;
  int start = 0;               ///< local polish start (0 otherwise)
  std::vector<double> x;
  double value = 0.0;          ///< as NLopt saw it (finite)
  bool failed = false;
  bool stop = false;           ///< the objective asked the search to stop here
  nlohmann::json detail;
  nlohmann::json ToJson() const;
};
/// Called for every evaluation as it finishes (under a lock, in completion order).
using EvaluationObserver = std::function<void(const Evaluation&)>;

struct Box {
  std::vector<double> lower, upper;  ///< same size, lower ≤ upper
};

struct OptimiseOptions {
  OptimiserSettings settings;
  bool maximise = true;
  std::uint64_t seed = 1;
  int threads = 1;
  /// Substituted for a non-finite objective value (and recorded as failed).
  double failure_value = 0.0;
  std::vector<std::vector<double>> warm_starts;  ///< evaluated first; also polish candidates
  /// Points evaluated before this call (not re-run): in the history as warm starts and polish
  /// candidates. With settings.max_evaluations = 0 the global phase is skipped (polish only).
  std::vector<Evaluation> prior;
  std::vector<double> initial_x;  ///< x0 for the global phase (default: the box centre)
  /// Derived points (phase kDerived, "derived"): after the screening, the same shifted-Sobol
  /// points mapped by the projections (point i by the first, from i mod P on, that maps it);
  /// after the global phase, each of the best
  /// `local_starts` distinct points so far is mapped by each of `projections`; a point one
  /// returns (same size) is evaluated, in (point, projection) order, and is a polish candidate
  /// like any other; then one polish (the local algorithm, local_evaluations) of f∘projection
  /// from the best derived point, with the projection that made it (start 1 of the phase),
  /// searches along that projection's set. For a structure the caller knows and neither a
  /// space-filling sample nor a polish of f can follow (the worst-case search: spins about a
  /// principal axis, search/principal_spin.h). Empty, or no projection returns a point: no phase.
  using Projection = std::function<std::optional<std::vector<double>>(const std::vector<double>&)>;
  std::vector<Projection> projections;
  /// Optional: answers already made (a resumed run's journal) and where new ones go; `identity`
  /// names the objective among the caches' others (search/evaluation_cache.h).
  EvaluationCache* cache = nullptr;
  std::string identity;
};

struct OptimiseResult {
  std::vector<double> x;         ///< best point of all phases (random comparison excluded)
  double value = 0.0;
  long evaluations = 0;          ///< search evaluations (warm + global + local)
  std::string stop_reason;       ///< human-readable, per phase
  std::vector<Evaluation> history;  ///< search phases, in index order
  /// Random sampling with the search's budget (empty when disabled).
  std::vector<Evaluation> random;
  std::vector<double> random_best_x;
  double random_best_value = 0.0;
  double wall_time = 0.0;        ///< [s]
  long failed = 0;               ///< evaluations marked failed
};

/// Runs the phases of `options.settings`. Throws std::invalid_argument for an unknown algorithm
/// or a bad box; rethrows an exception raised by the objective.
OptimiseResult Optimise(const Objective& objective, const Box& box, const OptimiseOptions& options,
                        const EvaluationObserver& observer = {});

/// The most objective evaluations Optimise makes with `settings`, `warm_starts` warm starts and
/// `projections` projections, phase by phase (a phase may stop earlier, never later): the warm
/// starts, the screening, its derived twin, the global budget, each polish start's derived
/// points, the derived polish, the polishes; then the random comparison, as many again.
long EvaluationCeiling(const OptimiserSettings& settings, long warm_starts, long projections);

/// The algorithm names Optimise accepts (global, local).
const std::vector<std::string>& GlobalAlgorithmNames();
const std::vector<std::string>& LocalAlgorithmNames();

/// The best-so-far curve of a history (value after each evaluation, in index order).
std::vector<double> BestSoFar(const std::vector<Evaluation>& history, bool maximise);

}  // namespace tumbledock::search
