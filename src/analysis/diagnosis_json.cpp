#include "analysis/diagnosis_json.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "analysis/json_values.h"
#include "core/constants.h"

namespace tumbledock::analysis {
namespace {

using nlohmann::json;

json Fractions(const sim::NonCaptureDiagnosis& d) {
  return json{{"wheel_torque", NumberOrNull(d.wheel_torque_fraction)},
              {"thrust", NumberOrNull(d.thrust_fraction)},
              {"wheel_momentum", NumberOrNull(d.wheel_momentum_fraction)}};
}

json ErrorJson(const sim::ErrorDiagnosis& e, double scale) {
  return json{{"final", NumberOrNull(e.final_value * scale)},
              {"tolerance", NumberOrNull(e.tolerance * scale)},
              {"converged", e.Converged()},
              {"trend", sim::ToString(e.trend)},
              {"last_window_max", NumberOrNull(e.last_window_max * scale)},
              {"previous_window_max", NumberOrNull(e.previous_window_max * scale)}};
}

}  // namespace

json DiagnosisJson(const sim::NonCaptureDiagnosis& d) {
  return json{
      {"reason", sim::ToString(d.reason)},
      {"message", d.message},
      {"control_steps", d.steps},
      {"limit_active_fraction", Fractions(d)},
      {"peak_demanded_wheel_torque", NumberOrNull(d.peak_demanded_wheel_torque)},
      {"peak_demanded_thrust", NumberOrNull(d.peak_demanded_thrust)},
      {"available",
       {{"wheel_torque", ValueOrNull(d.wheel_torque_limit)},
        {"thrust_per_axis", ValueOrNull(d.thrust_limit)},
        {"wheel_momentum", ValueOrNull(d.wheel_momentum_limit)}}},
      {"errors",
       {{"distance_m", ErrorJson(d.distance, 1.0)},
        {"speed_m_s", ErrorJson(d.speed, 1.0)},
        {"attitude_deg", ErrorJson(d.attitude, kRadToDeg)},
        {"rate_deg_s", ErrorJson(d.rate, kRadToDeg)}}},
  };
}

json CompactDiagnosisJson(const sim::NonCaptureDiagnosis& d) {
  return json{{"reason", sim::ToString(d.reason)},
              {"message", d.message},
              {"limit_active_fraction", Fractions(d)},
              {"peak_demanded_wheel_torque", NumberOrNull(d.peak_demanded_wheel_torque)},
              {"peak_demanded_thrust", NumberOrNull(d.peak_demanded_thrust)}};
}

std::string DiagnosisReasonOf(const json& metrics) {
  if (!metrics.is_object() || !metrics.contains("diagnosis")) return "";
  const json& d = metrics["diagnosis"];
  if (!d.is_object() || !d.contains("reason") || !d["reason"].is_string()) return "";
  return d["reason"].get<std::string>();
}

std::string DescribeReason(const std::string& reason) {
  using sim::NonCaptureReason;
  constexpr std::array<NonCaptureReason, 10> kAll{
      NonCaptureReason::kNone,          NonCaptureReason::kUncontrolled,
      NonCaptureReason::kDiverged,      NonCaptureReason::kRiccatiFailure,
      NonCaptureReason::kStoppedAboveWheelMomentum, NonCaptureReason::kWheelMomentumSaturated,
      NonCaptureReason::kWheelTorqueLimit, NonCaptureReason::kThrustLimit,
      NonCaptureReason::kTimeLimitConverging, NonCaptureReason::kNotConverging};
  for (NonCaptureReason r : kAll) {
    if (reason == sim::ToString(r)) return sim::Describe(r);
  }
  return reason;
}

std::string ReasonShareText(const std::map<std::string, long>& counts) {
  long total = 0;
  for (const auto& [reason, n] : counts) total += n;
  if (total == 0) return "";
  std::vector<std::pair<std::string, long>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string text;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const auto& [reason, n] = sorted[i];
    const long percent = std::lround(100.0 * static_cast<double>(n) / static_cast<double>(total));
    text += (i ? "; " : "") + DescribeReason(reason) + ": " + std::to_string(percent) + " %" +
            (i ? "" : " of non-capturing cases") + " (" + std::to_string(n) + " of " +
            std::to_string(total) + ")";
  }
  return text;
}

json ReasonCountsJson(const std::map<std::string, long>& counts) {
  long total = 0;
  for (const auto& [reason, n] : counts) total += n;
  json out = json::object();
  for (const auto& [reason, n] : counts) {
    out[reason] = json{{"cases", n},
                       {"fraction_of_not_captured",
                        static_cast<double>(n) / static_cast<double>(std::max(total, 1L))}};
  }
  return out;
}

}  // namespace tumbledock::analysis
