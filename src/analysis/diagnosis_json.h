#pragma once
/// JSON of a run's NonCaptureDiagnosis (sim/run_diagnosis.h), shared by report.json of a
/// simulation (the full object), the campaign journal's case lines (the compact one) and the
/// feasibility evidence that reads them back. Units in the keys: fractions of the approach's
/// control steps in [0, 1], N·m and N for the demanded peaks, errors as in `final_errors`
/// (m, m/s, deg, deg/s).
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/run_diagnosis.h"

namespace tumbledock::analysis {

/// {reason, message, control_steps, limit_active_fraction {wheel_torque, thrust, wheel_momentum},
///  peak_demanded_wheel_torque, peak_demanded_thrust, available {wheel_torque, thrust_per_axis,
///  wheel_momentum} (null: no limit), errors {distance_m, speed_m_s, attitude_deg, rate_deg_s:
///  {final, tolerance, converged, trend, last_window_max, previous_window_max}}}.
nlohmann::json DiagnosisJson(const sim::NonCaptureDiagnosis& diagnosis);

/// The case-line form: {reason, message, limit_active_fraction, peak_demanded_wheel_torque,
/// peak_demanded_thrust}.
nlohmann::json CompactDiagnosisJson(const sim::NonCaptureDiagnosis& diagnosis);

/// The reason a JSON record states: metrics.diagnosis.reason of a run's metrics object, or ""
/// when it has none (a journal written before the diagnosis existed).
std::string DiagnosisReasonOf(const nlohmann::json& metrics);

/// The share of each reason among the non-capturing cases, largest first (ties by name):
/// "wheel torque limit: 87 % of non-capturing cases (13 of 15); time limit (errors still
/// shrinking): 13 % (2 of 15)"; "" when there are none. Keys are stable reason names (described
/// with DescribeReason), or "error" / "unknown".
std::string ReasonShareText(const std::map<std::string, long>& counts);

/// {reason: {cases, fraction_of_not_captured}} of the same counts.
nlohmann::json ReasonCountsJson(const std::map<std::string, long>& counts);

/// A reason's readable name from its stable one ("wheel_torque_limit" → "wheel torque limit");
/// unknown names are returned as they are.
std::string DescribeReason(const std::string& reason);

}  // namespace tumbledock::analysis
