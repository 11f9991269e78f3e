#pragma once
/// The independent check of a worst case (issue 12): a second search over the same set that
/// shares no starting point with the first — a Sobol sample shifted by its own seed, then BOBYQA
/// polishes from its best points — with no global algorithm (DIRECT's fixed first samples, the
/// centre and the axis points, are what the first search already tried). A point it finds with a
/// larger objective is a counterexample: the reported worst case was not the worst, and the caller
/// adopts the larger one (a worst case is a lower bound of the true maximum; two searches give a
/// better lower bound than one).
#include <cstdint>

#include "search/worst_case.h"

namespace tumbledock::search {

/// Budget of the check per searched coordinate: screening points and each polish's evaluations.
inline constexpr long kCheckSamplesPerCoordinate = 16;
inline constexpr long kCheckPolishEvaluationsPerCoordinate = 10;
inline constexpr int kCheckPolishes = 2;

struct WorstCaseCheck {
  WorstCaseResult search;        ///< the check's own search (its history and worst point)
  double found_objective = 0.0;  ///< the checked search's best objective [N·m·s]
  bool counterexample = false;   ///< the check found a larger objective
  nlohmann::json ToJson() const; ///< summary for report.json (no history)
};

/// A worst-case study's outcome: the search and its independent check.
struct CheckedWorstCase {
  WorstCaseResult found;
  WorstCaseCheck check;
  /// A larger point found by the check is the better lower bound of the worst case: reported.
  const WorstCaseResult& Reported() const { return check.counterexample ? check.search : found; }
};

/// The settings of the check of a search with `settings` over `set` (what CheckWorstCase runs).
WorstCaseSettings CheckSettings(const UncertainSet& set, const WorstCaseSettings& settings);

/// The most simulations of a search with `settings` and its check.
long CheckedWorstCaseCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const WorstCaseSettings& settings);

/// Runs the check of `found` (a FindWorstCase result over `set` with `settings`); seeded from
/// `seed` through a stream of its own. Deterministic for any thread count.
WorstCaseCheck CheckWorstCase(const scenario::SimulationSpec& base, const UncertainSet& set,
                              const WorstCaseSettings& settings, const WorstCaseResult& found,
                              std::uint64_t seed, int threads);

}  // namespace tumbledock::search
