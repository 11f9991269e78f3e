#pragma once
/// Probability of success of a feasibility study: over the Monte Carlo part's cases (the
/// campaign's distributions, not the worst-case set), the fraction that capture within the
/// mission's constraints, with its Clopper–Pearson 95 % interval (analysis/statistics.h).
///
/// The parts run with the actuator limits lifted, so a record's peaks are demands
/// (feasibility/feasibility_settings.h). A case succeeds when
///   captured  and  t_capture ≤ capture_time_max
///   and  peak wheel momentum ≤ H_max (the envelope's measure)  and  peak wheel torque ≤ τ_max
///   and  peak thrust ≤ F_max per axis  and  Δv ≤ Δv_max (when a budget is given)
/// (each comparison with kCapacityTolerance). Every other case is a failure — an error record
/// or a numerical failure included, never dropped — and is counted under each cause it has
/// (a case that exceeds two capacities counts under both), so the causes may sum to more than
/// the failures.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "feasibility/evidence.h"
#include "feasibility/requirement_table.h"

namespace tumbledock::feasibility {

/// A command scaled into its limit (docs/sdre.md §12) lands on the limit up to rounding: a
/// demand that far above a capacity is at it, not beyond it [relative].
inline constexpr double kCapacityTolerance = 1e-9;

/// Failure causes, as failures_by_cause names them.
inline constexpr const char* kCauseError = "error";
inline constexpr const char* kCauseNumerical = "numerical_failure";
inline constexpr const char* kCauseNotCaptured = "not_captured";
inline constexpr const char* kCauseCaptureTime = "capture_time";
inline constexpr const char* kCauseUnknownDemand = "demand_unknown";

struct SuccessProbability {
  bool available = false;
  std::string reason;                 ///< why not available ("" when available)
  std::string source = "montecarlo";  ///< the part whose cases it is over
  long cases = 0;
  long successes = 0;
  double estimate = 0.0;  ///< successes / cases [-]
  double lower_95 = 0.0;  ///< Clopper–Pearson [-]
  double upper_95 = 1.0;
  std::map<std::string, long> failures_by_cause;  ///< cause → failing cases with it
  long Failures() const { return cases - successes; }
  /// {estimate, lower_95, upper_95, successes, cases, failures, confidence, method, source,
  /// definition, failures_by_cause}; the numbers null and a reason when not available.
  nlohmann::json ToJson() const;
};

/// The causes (above and the capacity names wheel_momentum, wheel_torque, thrust_per_axis,
/// delta_v) for which one record is not a success; empty for a success.
std::vector<std::string> FailureCauses(const EvidenceRecord& r, const Capacities& capacities);

/// Over the records of `source` (the Monte Carlo part). `part_ran` false (skipped or failed):
/// not available, with `why_not` as the reason.
SuccessProbability EstimateSuccessProbability(const std::vector<EvidenceRecord>& evidence,
                                              const std::string& source,
                                              const Capacities& capacities, bool part_ran,
                                              const std::string& why_not);

/// "P(success) = 0.42 [0.26, 0.59] over 24 Monte Carlo cases" or why there is none.
std::string SuccessProbabilityText(const SuccessProbability& p);

}  // namespace tumbledock::feasibility
