#include "search/worst_case_check.h"

namespace tumbledock::search {
namespace {

/// Mixed into the study seed so that the check's Sobol shift is not the search's.
constexpr std::uint64_t kCheckSeedSalt = 0xC0FFEE5EEDull;

}  // namespace

nlohmann::json WorstCaseCheck::ToJson() const {
  return {{"definition",
           "a second search over the same set sharing no starting point with the first "
           "(shifted Sobol sample under its own seed, BOBYQA polishes from its best); a larger "
           "objective found is a counterexample, and the larger point is reported as the worst"},
          {"evaluations", search.evaluations},
          {"objective", search.search.value},
          {"checked_objective", found_objective},
          {"counterexample", counterexample},
          {"worst", search.worst.ToJson()},
          {"stop_reason", search.stop_reason}};
}

WorstCaseSettings CheckSettings(const UncertainSet& set, const WorstCaseSettings& settings) {
  const long dims = set.Dimensions();
  WorstCaseSettings s = settings;
  s.warm_starts.clear();
  s.stop_at_first_saturation = false;
  s.optimiser.max_evaluations = 0;
  s.optimiser.screening = kCheckSamplesPerCoordinate * dims;
  s.optimiser.local_algorithm = "BOBYQA";
  s.optimiser.local_starts = kCheckPolishes;
  s.optimiser.local_evaluations = kCheckPolishEvaluationsPerCoordinate * dims;
  s.optimiser.random_comparison = false;
  return s;
}

long CheckedWorstCaseCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const WorstCaseSettings& settings) {
  return WorstCaseCeiling(base, set, settings) +
         WorstCaseCeiling(base, set, CheckSettings(set, settings));
}

WorstCaseCheck CheckWorstCase(const scenario::SimulationSpec& base, const UncertainSet& set,
                              const WorstCaseSettings& settings, const WorstCaseResult& found,
                              std::uint64_t seed, int threads) {
  WorstCaseCheck c;
  c.search = FindWorstCase(base, set, CheckSettings(set, settings), seed ^ kCheckSeedSalt, threads);
  c.found_objective = found.search.value;
  c.counterexample = c.search.search.value > found.search.value;
  return c;
}

}  // namespace tumbledock::search
