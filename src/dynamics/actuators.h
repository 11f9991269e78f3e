#pragma once
/// Actuator limits (each optional, MODEL.md) and how the plant enforces them.
#include <optional>

#include "core/eigen_types.h"

namespace tumbledock::dynamics {

enum class WheelEnvelope {
  kBall,  ///< |h_w| ≤ H_max (total momentum ball; the default)
  kBox,   ///< |h_w,i| ≤ H_max for each of three orthogonal wheels
};

struct ActuatorLimits {
  std::optional<double> wheel_momentum;  ///< H_max [N·m·s]; none = unlimited
  WheelEnvelope envelope = WheelEnvelope::kBall;
  std::optional<double> wheel_torque;    ///< per wheel [N·m]
  std::optional<double> thrust_per_axis;  ///< per C axis [N]
};

/// Commanded actuator input, held constant over a control period (zero-order hold).
struct ActuatorCommand {
  Vector3d tau_w_C = Vector3d::Zero();  ///< torque on the wheels, dh_w/dt [N·m], in C
  Vector3d F_C = Vector3d::Zero();      ///< thrust in the chaser body frame C [N]
};

/// Clips wheel torque and thrust per axis (the momentum envelope is enforced in the plant).
ActuatorCommand ApplyCommandLimits(const ActuatorCommand& command, const ActuatorLimits& limits);

/// The part of τ_w the wheels can absorb at momentum h_w: on the envelope, the component that
/// would push h_w outward is removed (for the body and the wheels alike: a saturated wheel
/// cannot exert it). Inside the envelope τ_w is returned unchanged.
Vector3d EffectiveWheelTorque(const Vector3d& h_w_C, const Vector3d& tau_w_C,
                              const ActuatorLimits& limits);

/// Radial projection of h_w onto the envelope (removes integration overshoot); returns true when
/// h_w was on or beyond the envelope (saturated).
bool ClampToEnvelope(Vector3d* h_w_C, const ActuatorLimits& limits);

}  // namespace tumbledock::dynamics
