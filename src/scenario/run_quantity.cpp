#include "scenario/run_quantity.h"

#include <limits>

#include "core/error.h"

namespace tumbledock::scenario {

const std::vector<RunQuantityInfo>& RunQuantities() {
  static const std::vector<RunQuantityInfo> q = {
      {RunQuantity::kPeakWheelMomentum, "peak_wheel_momentum_Nms",
       "peak demanded wheel momentum (the envelope's measure) [N·m·s]"},
      {RunQuantity::kPeakWheelTorque, "peak_wheel_torque_Nm", "peak wheel torque per wheel [N·m]"},
      {RunQuantity::kPeakThrust, "peak_thrust_N", "peak thrust per chaser axis [N]"},
      {RunQuantity::kDeltaV, "delta_v_m_s", "delta-v, the integral of |F|/m [m/s]"},
      {RunQuantity::kCaptureTime, "capture_time_s",
       "capture time; the run's duration when it does not capture [s]"},
  };
  return q;
}

const char* ToString(RunQuantity quantity) {
  return RunQuantities()[static_cast<std::size_t>(quantity)].name;
}

std::optional<RunQuantity> RunQuantityNamed(const std::string& name) {
  for (const RunQuantityInfo& q : RunQuantities()) {
    if (name == q.name) return q.quantity;
  }
  return std::nullopt;
}

std::vector<std::string> RunQuantityNames() {
  std::vector<std::string> names;
  for (const RunQuantityInfo& q : RunQuantities()) names.push_back(q.name);
  return names;
}

double QuantityOf(const sim::RunMetrics& m, RunQuantity quantity, const SimulationSpec& spec) {
  if (m.status == sim::RunStatus::kRiccatiFailure || m.status == sim::RunStatus::kDiverged) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  switch (quantity) {
    case RunQuantity::kPeakWheelMomentum:
      return spec.plant.limits.envelope == dynamics::WheelEnvelope::kBox
                 ? m.peak_wheel_momentum_per_wheel
                 : m.peak_wheel_momentum;
    case RunQuantity::kPeakWheelTorque: return m.peak_wheel_torque;
    case RunQuantity::kPeakThrust: return m.peak_thrust;
    case RunQuantity::kDeltaV: return m.delta_v;
    case RunQuantity::kCaptureTime: return m.captured ? m.capture_time : spec.settings.duration;
  }
  throw InternalError("QuantityOf: unknown quantity");
}

std::optional<double> CapacityOf(const SimulationSpec& spec, RunQuantity quantity) {
  switch (quantity) {
    case RunQuantity::kPeakWheelMomentum: return spec.plant.limits.wheel_momentum;
    case RunQuantity::kPeakWheelTorque: return spec.plant.limits.wheel_torque;
    case RunQuantity::kPeakThrust: return spec.plant.limits.thrust_per_axis;
    case RunQuantity::kDeltaV: return std::nullopt;
    case RunQuantity::kCaptureTime: return spec.settings.duration;
  }
  return std::nullopt;
}

SimulationSpec WithLimitsLifted(SimulationSpec spec) {
  spec.plant.limits.wheel_momentum.reset();
  if (!ControllerScalesIntoLimits(spec.control)) {
    spec.plant.limits.wheel_torque.reset();
    spec.plant.limits.thrust_per_axis.reset();
  }
  return spec;
}

}  // namespace tumbledock::scenario
