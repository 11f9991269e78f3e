#pragma once
/// The `design` study: choose the weight scales v (search/search_settings.h: the bandwidth scales
/// s_a, s_t, or R̃, R_F outright) that make the worst case least bad,
///   min over v in bounds of  F(v) = max over the uncertain set of peak demanded |h_w|
///                                   + penalty · (1 + f_miss)·[f_miss > 0],
/// with f_miss the fraction of the inner search's cases that do not capture within the time
/// limit (the actuator limits act inside every run: a design is only as good as the loop it
/// makes under them). So a design that lets any case miss ranks below every design that does
/// not (for a penalty above their spread of peaks), and among those that miss, fewer is better.
/// The inner problem is FindWorstCase (envelope lifted, search/worst_case.h).
/// Steps: (1) the design curve — the inner worst case on a log grid of the first varied variable
/// (the others at the geometric middle of their bounds), each inner search warm-started from the
/// previous grid point's worst point; (2) a local polish of every varied variable (log10) from
/// the best grid point (BOBYQA; COBYLA in 1-D), one start, so each inner search can be
/// warm-started from the last worst point and still be deterministic; (3) the independent check
/// of the best design's worst case (search/worst_case_check.h): a larger point it finds is
/// reported, and its cases count towards the best design's capture constraint; (4) the baseline,
/// the study's own weights, searched and checked the same way (the design's gain). The inner
/// searches use all threads (their polish starts run in parallel).
#include <functional>
#include <optional>
#include <vector>

#include "search/worst_case.h"
#include "search/worst_case_check.h"

namespace tumbledock::search {

struct DesignPoint {
  std::vector<double> values;     ///< of DesignSpec::variables, in their order
  double objective = 0.0;         ///< worst objective + penalty [N·m·s]
  long cases = 0;                 ///< inner evaluations the capture constraint was taken over
  long missed = 0;                ///< of them, not captured within the time limit
  WorstCaseResult worst;
  bool CapturedInTime() const { return missed == 0; }
};

struct DesignResult {
  std::vector<DesignVariable> variables;  ///< the spec's, in order
  DesignPoint best;                 ///< the best design (its worst: the checked one)
  std::optional<WorstCaseCheck> check;   ///< of the best design's worst case
  /// The study's own weights (scales 1, R̃ and R_F as given), searched and checked as the best
  /// design was; `values` describe them (R̃, R_F of the first axis).
  std::optional<DesignPoint> baseline;
  std::optional<WorstCaseCheck> baseline_check;
  std::vector<DesignPoint> curve;   ///< the grid over the first varied variable, in grid order
  std::vector<DesignPoint> outer;   ///< the polish's design points, in evaluation order
  long simulations = 0;             ///< every inner evaluation and the check's
  std::string stop_reason;          ///< of the outer polish
  double wall_time = 0.0;           ///< [s]
};

/// {name: value} of a design's values (progress details, the evaluations and report.json).
nlohmann::json DesignValuesJson(const std::vector<DesignVariable>& variables,
                                const std::vector<double>& values);

/// The uncertain set with the design's values fixed (what each inner search runs over).
UncertainSet SetAtDesign(const UncertainSet& set, const std::vector<DesignVariable>& variables,
                         const std::vector<double>& values);

/// The most simulations OptimiseDesign makes: an inner search (warm-started from the previous
/// one, no random comparison) per curve point, per outer evaluation and for the baseline, and the
/// independent checks of the best design and of the baseline.
long DesignSimulationCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const DesignSpec& design, const WorstCaseSettings& inner);

/// `progress` receives every inner evaluation with detail.design = {name: value}.
DesignResult OptimiseDesign(const scenario::SimulationSpec& base, const UncertainSet& set,
                            const DesignSpec& design, const WorstCaseSettings& inner,
                            std::uint64_t seed, int threads, const Progress& progress = {});

}  // namespace tumbledock::search
