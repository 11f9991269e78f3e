#include "report/controller_weights_output.h"

#include "core/diagonal_values.h"

namespace tumbledock::report {

nlohmann::json ControllerWeightsJson(const scenario::ControlSpec& control) {
  if (control.mode != scenario::ControlMode::kSdre) return nullptr;
  nlohmann::json j{{"source", control.auto_weights ? "auto" : "given"},
                   {"Q_diagonal", DiagonalValues(control.sdre.Q)},
                   {"R_diagonal", DiagonalValues(control.sdre.R)},
                   {"scale_into_limits", control.sdre.scale_into_limits}};
  if (control.auto_weights) {
    const control::WeightDesign& d = *control.auto_weights;
    j["rule"] = {{"attitude_bandwidth_rad_s", d.attitude_bandwidth},
                 {"translation_bandwidth_rad_s", d.translation_bandwidth},
                 {"damping", d.damping},
                 {"attitude_floor_rad_s", d.attitude_floor},
                 {"translation_floor_rad_s", d.translation_floor},
                 {"holding_thrust_N", d.holding_thrust},
                 {"tracking_torque_Nm", d.tracking_torque},
                 {"predicted_peak_wheel_torque_Nm", d.predicted_peak_wheel_torque},
                 {"predicted_peak_thrust_N", d.predicted_peak_thrust},
                 {"torque_capacity_binds", d.torque_capacity_binds},
                 {"thrust_capacity_binds", d.thrust_capacity_binds},
                 {"notes", d.notes}};
  }
  return j;
}

}  // namespace tumbledock::report
