#pragma once
/// "What would make it feasible": the remedies table of a feasibility study, each row found from
/// the evidence or the boundary and checked by re-simulation where a run can check it. Rows, in
/// this order (a row that cannot be computed stays, with value null and its reason):
///
///   wheel_momentum   the smallest H_max with which every capturing case fits = the largest
///                    captured demand (feasibility/requirement_table.h) [N·m·s]
///   wheel_torque     the same for the per-wheel torque limit [N·m]
///       (one wheel: both rows are checked by re-simulating the case that sets each with the
///       wheel at kExactWheelFactor × (H, τ) and the study's thrust limit, wheel_verification.h)
///   debris_spin_max  at the study's wheel, the largest spin that stays below the boundary for
///                    every misalignment up to the study's largest: min ω_crit over the boundary
///                    points with misalignment_mm ≤ that largest (every point when the
///                    misalignment is not a coordinate) [deg/s]; checked = the boundary's own
///                    independent check of the point that sets it
///   misalignment_max the largest misalignment m such that every boundary point with
///                    misalignment ≤ m has ω_crit ≥ the study's largest spin [mm]; checked = the
///                    independent checks of those points
///   thrust_per_axis  the largest captured thrust demand [N] (not re-simulated: with the limit
///                    lifted a run with the limit at the demand is the same run; a controller that
///                    scales into the limit keeps its peak at most the limit)
///   delta_v          the largest captured Δv [m/s] (a budget, not a limit of the run)
///
/// value_with_margin (capacity rows) = value / (1 − margin_required): the capacity at which the
/// row's margin (available − required)/available is exactly margin_required.
/// relative_change: capacity rows (value_with_margin − current)/current; restriction rows
/// (current − value)/current (how much of the range is given up). ≤ 0: no change needed.
/// feasible_after: with this change alone (capacity rows at value_with_margin, restrictions at
/// value, the boundary speaking for the wheel momentum only) no requirement stays not_met and
/// every case captures, and its check (when one ran) passed; null when the value is unknown.
/// Cheapest remedy (kCheapestRule): among rows with feasible_after true, verified not false and
/// relative_change > 0, the smallest relative change; the wheel's two rows are one remedy whose
/// change is the larger of theirs.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "feasibility/boundary_summary.h"
#include "feasibility/mission_range.h"
#include "feasibility/requirement_table.h"
#include "feasibility/wheel_recommendation.h"
#include "feasibility/wheel_verification.h"

namespace tumbledock::feasibility {

/// The smallest wheel is the largest demand itself, reached at the worst case's peak: its check
/// runs with 0.1 % above it so that touching the envelope exactly at the peak is not a failure.
inline constexpr double kExactWheelFactor = 1.001;

std::string CheapestRule();

struct Remedy {
  std::string remedy;  ///< row name (above)
  std::string description;
  std::string unit;
  std::optional<double> value;              ///< none: could not be computed (reason)
  std::optional<double> value_with_margin;  ///< capacity rows
  std::optional<double> current;            ///< the study's capacity or largest value
  std::string found_by;
  std::optional<bool> verified;  ///< none: no run checks it (verification says why)
  std::string verification;
  std::optional<bool> feasible_after;
  std::vector<std::string> addresses;  ///< requirement rows the change would satisfy
  std::string reason;                  ///< why value is none ("" otherwise)
  bool restriction = false;            ///< narrows the mission instead of adding capacity
  std::optional<double> RelativeChange() const;
  nlohmann::json ToJson() const;
};

struct Remedies {
  std::vector<Remedy> rows;
  std::optional<std::size_t> cheapest;  ///< index into rows
  std::string cheapest_text;  ///< "a 0.13 N·m·s, 0.012 N·m wheel (now 0.1, 0.01)" or why none
  nlohmann::json ToJson() const;
};

/// What the remedies are computed from (computed elsewhere: the runs, the boundary part).
struct RemedyInputs {
  const RequirementTable* table = nullptr;
  double margin_required = 0.1;
  Capacities current;
  const WheelRecommendation* wheel = nullptr;
  /// The exact wheel's checks: the case of the largest captured momentum, and the case of the
  /// largest captured torque when it is another case (none: not run, e.g. nothing captured).
  std::optional<WheelVerification> exact_wheel_momentum_case;
  std::optional<WheelVerification> exact_wheel_torque_case;
  const BoundarySummary* boundary = nullptr;  ///< none: the boundary part did not run
  std::string boundary_missing;               ///< why (when boundary is null)
  /// The parts ran with the thrust limit lifted (a clipped command); false: the controller
  /// scales its command into the limit, so the thrust peaks are at most the current limit.
  bool thrust_lifted = true;
  MissionMaximum spin_max_deg_s;
  MissionMaximum misalignment_max_mm;
};

Remedies FindRemedies(const RemedyInputs& in);

}  // namespace tumbledock::feasibility
