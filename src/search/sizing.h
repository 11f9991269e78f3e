#pragma once
/// The `sizing` study: the smallest reaction wheel (momentum capacity H_max and torque) whose
/// worst case over the uncertain set captures without saturating.
///
/// By the equivalence of search/worst_case.h, a wheel of capacity H saturates at a point iff the
/// point's demanded peak (envelope lifted) exceeds H, so the required capacity is the worst-case
/// demanded peak, H_req = max_x peak(x), and the required torque is the peak wheel torque of that
/// worst case (with the chaser's own torque limit, if any, kept). Recommended = margin × required.
/// When the random comparison found a larger demand than the search, that point sets the
/// requirement (a wheel must cover every point seen). Verification: the worst point re-simulated with the recommended wheel (envelope ON) must
/// capture and not saturate. The table repeats the search with the largest debris spin set to
/// each value of spin_max_deg_s (warm-started from the previous row) beside the physical lower
/// bound λ_max(I_C)·ω_max (MODEL.md).
#include <vector>

#include "search/worst_case.h"

namespace tumbledock::search {

struct SizingRow {
  double spin_max_deg_s = 0.0;
  double required_wheel_momentum = 0.0;   ///< [N·m·s]
  double lower_bound = 0.0;               ///< λ_max(I_C)·ω_max [N·m·s]
  double required_wheel_torque = 0.0;     ///< [N·m]
  bool captured = false;                  ///< the row's worst point captured
  long evaluations = 0;
  nlohmann::json worst_parameters;
};

struct SizingResult {
  double required_wheel_momentum = 0.0;     ///< [N·m·s]
  double recommended_wheel_momentum = 0.0;  ///< margin × required [N·m·s]
  double required_wheel_torque = 0.0;       ///< [N·m]
  double recommended_wheel_torque = 0.0;    ///< [N·m]
  double lower_bound = 0.0;                 ///< at the set's largest spin [N·m·s]
  WorstCaseResult worst;
  /// The random comparison's largest demand exceeded the search's and set the requirement.
  bool set_by_random_sample = false;
  sim::RunMetrics verification;             ///< the worst point with the recommended wheel
  bool verified = false;                    ///< re-simulated without saturation or failure
  bool worst_case_captures = false;         ///< the worst point captures (envelope lifted)
  std::vector<SizingRow> table;
  long simulations = 0;                     ///< searches + verification
  double wall_time = 0.0;                   ///< [s]
};

/// The most simulations SizeWheel makes: the search, the recommended wheel's verification run,
/// and a search per row of the spin table (warm-started from the previous row, no random
/// comparison).
long SizingSimulationCeiling(const scenario::SimulationSpec& base, const UncertainSet& set,
                             const SizingSpec& sizing, const WorstCaseSettings& settings);

SizingResult SizeWheel(const scenario::SimulationSpec& base, const UncertainSet& set,
                       const search::SizingSpec& sizing, const WorstCaseSettings& settings,
                       std::uint64_t seed, int threads, const Progress& progress = {});

/// Re-simulates x with the wheel (H_max, torque) and the envelope on.
sim::RunMetrics SimulateWithWheel(const scenario::SimulationSpec& base, const UncertainSet& set,
                                  const std::vector<double>& x, double wheel_momentum,
                                  double wheel_torque, bool assumed_misalignment_follows_true);

}  // namespace tumbledock::search
