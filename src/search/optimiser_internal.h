#pragma once
/// Private to search::Optimise (not installed): what its phases share.
///  * optimiser.cpp — the public functions and the order of the phases;
///  * optimiser_nlopt.cpp — the NLopt driver: algorithm names, one run's bookkeeping
///    (EvaluateAt, the guards of optimiser.h), the global phase and one local polish;
///  * optimiser_screening.cpp — warm starts, the shifted-Sobol screening and its derived twin;
///  * optimiser_polish.cpp — the derived points of the best so far, the derived polish and the
///    local polish starts;
///  * optimiser_random_comparison.cpp — random sampling with the search's budget;
///  * optimiser_codec.cpp — how the parallel phases' runs cross MPI ranks.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <functional>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/batch.h"
#include "search/optimiser.h"

namespace tumbledock::search::internal {

/// Philox stream of the random comparison (a word no other sampler of the project uses).
inline constexpr std::uint32_t kRandomStream = 0x5EA4C0u;
/// Philox stream of the screening sample's Sobol shift.
inline constexpr std::uint32_t kScreeningStream = 0x5C4EE7u;
/// Two polish starts closer than this (in box-normalised coordinates, Euclidean) are one start.
inline constexpr double kDistinctStart = 0.05;
/// First trust-region radius of a polish as a fraction of each box side: a polish refines the
/// global phase's basin, it does not search the box again.
inline constexpr double kPolishStep = 0.05;

/// The NLopt algorithm of a name of GlobalAlgorithmNames() / LocalAlgorithmNames() (not
/// "none"); throws std::invalid_argument for any other. BOBYQA needs n ≥ 2: COBYLA below.
nlopt::algorithm GlobalAlgorithm(const std::string& name);
nlopt::algorithm LocalAlgorithm(const std::string& name, unsigned n);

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
  /// An NLopt phase's evaluations at most (its maxeval; 0: none), enforced here because NLopt's
  /// CRS2 checks maxeval only after a failed trial and so can overrun it (a 50-evaluation global
  /// phase made 53): a budget is a promise the run estimate (app/run_estimate.h) relies on.
  long budget = 0;
  bool budget_spent = false;
};

/// Evaluates the objective at x_asked (mapped by run.projection, if any), applies the guards
/// (a non-finite value becomes failure_value, marked failed), records the evaluation in `run`,
/// tells the observer and returns it.
Evaluation EvaluateAt(Run& run, const std::vector<double>& x_asked);

/// Runs `opt` from x and returns its stop reason; the objective's own exception is rethrown.
std::string RunNlopt(nlopt::opt& opt, Run& run, std::vector<double> x);

/// A phase's own per-point result beside its runs (the screening's projection, a polish's stop
/// reason), carried across MPI ranks with them; both empty when there is none.
struct ExtraSlot {
  std::function<nlohmann::json(long index)> save;
  std::function<void(long index, const nlohmann::json& value)> load;
};

/// The codec of a batch whose slot i is runs[i] (and extra's slot i): the runs' evaluations, stop
/// requests and stop messages, bit for bit (optimiser_codec.cpp). Loading a run also tells its
/// observer of each evaluation, so rank 0's journal and progress see every rank's work.
engine::BatchCodec RunCodec(std::vector<Run>& runs, ExtraSlot extra = {});

/// Bounds, evaluation budget (at least 1) and the settings' tolerances and time limit.
void Configure(nlopt::opt& opt, const Box& box, const OptimiserSettings& s, long budget);

inline bool Better(double a, double b, bool maximise) { return maximise ? a > b : a < b; }

/// Euclidean distance of a and b in box-normalised coordinates.
double NormalisedDistance(const std::vector<double>& a, const std::vector<double>& b,
                          const Box& box);

/// One Optimise call: its inputs, and the history, stop reasons and stop flag the phases build
/// in order (each phase appends to `result.history` and `reasons`; a phase runs only while
/// `stopped` is false).
struct Search {
  Search(const Objective& objective, const Box& box, const OptimiseOptions& options,
         const EvaluationObserver& observer);

  const Objective& objective;
  const Box& box;
  const OptimiseOptions& options;
  const EvaluationObserver& observer;
  const OptimiserSettings& settings;  ///< options.settings
  const std::size_t n;  ///< coordinates
  /// The local polish runs: a local algorithm, a budget and at least one start.
  const bool polish;
  engine::BatchOptions batch;  ///< threads; no codec
  std::mutex observer_mutex;

  OptimiseResult result;
  std::vector<std::string> reasons;
  bool stopped = false;
  /// Derived evaluations: (history index, projection that made it).
  std::vector<std::pair<std::size_t, std::size_t>> derived_by;

  Run MakeRun(Phase phase, int start);
  /// `batch` with `codec`: a batch that spreads over MPI ranks (codec outlives the batch).
  engine::BatchOptions SpreadBatch(const engine::BatchCodec& codec) const;
  /// x clamped into the box.
  std::vector<double> Clamp(std::vector<double> x) const;
  /// The best `count` distinct points of the history (not failed), best first.
  std::vector<std::vector<double>> BestDistinct(int count) const;
  /// One local polish (settings' local algorithm and budget) of `run` from x0; its stop reason.
  std::string RunPolish(Run& run, const std::vector<double>& x0) const;
};

// The phases, in the order Optimise runs them.
void RunWarmStarts(Search& search);
/// A shifted Sobol sample, in parallel, combined in index order. `project`: point i is mapped by
/// the first projection, from i mod P on, that returns one (the derived screening); points no
/// projection maps are skipped.
void RunScreening(Search& search, Phase phase, bool project, const std::string& name);
void RunGlobal(Search& search, nlopt::algorithm global);
void RunDerivedPoints(Search& search);
void RunDerivedPolish(Search& search);
void RunLocalPolish(Search& search);
/// After the search phases (result.evaluations set): result.random and its best.
void RunRandomComparison(Search& search);

}  // namespace tumbledock::search::internal
