#pragma once
/// Verification of the feasibility study's recommended wheel (feasibility/wheel_recommendation.h):
/// the worst captured case (its named parameters applied to the study's simulation with
/// scenario::ApplyCaseParameters, as its part applied them) re-simulated with the recommended wheel
/// — H_max = H_rec (the study's envelope shape), wheel torque limit = τ_rec — and the study's
/// other limits kept (thrust per axis). Verified = captures, never touches the envelope, and no
/// numerical failure.
#include <nlohmann/json.hpp>
#include <optional>

#include "scenario/simulation_spec.h"

namespace tumbledock::feasibility {

struct WheelVerification {
  bool verified = false;
  std::string status;                  ///< sim::RunStatus name
  bool captured = false;
  std::optional<double> capture_time;  ///< [s]
  bool saturated = false;
  double peak_wheel_momentum = 0.0;    ///< envelope measure [N·m·s]
  double peak_wheel_torque = 0.0;      ///< [N·m]
  double peak_thrust = 0.0;            ///< [N]
  std::string why_not;                 ///< "" when verified
  nlohmann::json ToJson() const;
};

/// `parameters` as a campaign record or search point names them ("base": the base value).
WheelVerification VerifyWheel(const scenario::SimulationSpec& base, const nlohmann::json& parameters,
                              double wheel_momentum, std::optional<double> wheel_torque,
                              bool assumed_misalignment_follows_true);

}  // namespace tumbledock::feasibility
