#include "feasibility/wheel_verification.h"

#include "analysis/json_values.h"
#include "scenario/case_parameters.h"

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;

scenario::CaseParameters NamedParameters(const json& parameters) {
  scenario::CaseParameters c;
  if (!parameters.is_object()) return c;
  for (const auto& [name, value] : parameters.items()) {
    if (value.is_number()) {
      c.values.push_back({name, {value.get<double>()}});
    } else if (value.is_array()) {
      c.values.push_back({name, value.get<std::vector<double>>()});
    }
    // "base" (a search point's degenerate direction): the base spec's value is kept.
  }
  return c;
}

}  // namespace

json WheelVerification::ToJson() const {
  return json{{"verified", verified},
              {"status", status},
              {"captured", captured},
              {"capture_time_s", analysis::ValueOrNull(capture_time)},
              {"saturated", saturated},
              {"peak_wheel_momentum_Nms", peak_wheel_momentum},
              {"peak_wheel_torque_Nm", peak_wheel_torque},
              {"peak_thrust_N", peak_thrust},
              {"why_not", why_not}};
}

WheelVerification VerifyWheel(const scenario::SimulationSpec& base, const json& parameters,
                              double wheel_momentum, std::optional<double> wheel_torque,
                              bool assumed_misalignment_follows_true) {
  scenario::SimulationSpec spec = scenario::ApplyCaseParameters(base, NamedParameters(parameters),
                                                          assumed_misalignment_follows_true);
  spec.plant.limits.wheel_momentum = wheel_momentum;
  if (wheel_torque) spec.plant.limits.wheel_torque = *wheel_torque;
  const sim::RunMetrics m = scenario::RunCase(spec).metrics;
  WheelVerification v;
  v.status = sim::ToString(m.status);
  v.captured = m.captured;
  if (m.captured) v.capture_time = m.capture_time;
  v.saturated = m.saturated;
  const bool box = spec.plant.limits.envelope == dynamics::WheelEnvelope::kBox;
  v.peak_wheel_momentum = box ? m.peak_wheel_momentum_per_wheel : m.peak_wheel_momentum;
  v.peak_wheel_torque = m.peak_wheel_torque;
  v.peak_thrust = m.peak_thrust;
  const bool failure =
      m.status == sim::RunStatus::kRiccatiFailure || m.status == sim::RunStatus::kDiverged;
  v.verified = m.captured && !m.saturated && !failure;
  if (failure) v.why_not = "numerical failure (" + v.status + ")";
  else if (m.saturated) v.why_not = "saturates the recommended wheel";
  else if (!m.captured) v.why_not = "does not capture with the limits kept (" + v.status + ")";
  return v;
}

}  // namespace tumbledock::feasibility
