#pragma once
/// Graceful saturation: an SDRE command scaled into the per-wheel torque and per-axis thrust
/// limits the controller knows, by priority, so that a saturated loop keeps doing what matters
/// instead of running away (docs/sdre.md, "Actuator limits in the loop").
///
/// The command u = [τ', F_O] is the sum of three parts: the feedforward (turning with the debris,
/// holding the grip point), the attitude feedback (τ'_fb with the thrust that cancels its push on
/// the grip point) and the translation feedback (F_fb). Realised in C as F_C = R_COᵀ·F_O and
/// τ_w = τ' + d̂_C × F_C, each part is affine in its scale, so the largest scale that keeps
/// every component within its limit has a closed form. In priority order:
///   1. the feedforward (what turning with the debris and holding the grip point need anyway);
///   2. the attitude feedback, with what the feedforward leaves: the grip point is on the chaser,
///      so an attitude error is also a position error, and the attitude must come first;
///   3. the translation feedback, with what is left.
/// When the feedforward alone exceeds a limit the grip point cannot be held and the capture is
/// physically out of reach (the weight rule names it); the feedback then goes first (attitude,
/// translation) and the feedforward gets what is left, because only the feedback keeps the chaser
/// near the debris — a scaled feedforward, a force turning with the debris, does not.
/// Scaling keeps each part's direction (per-axis clipping would turn the command). The SDRE has no
/// integrator, so there is no integral state to wind up; the state-dependent gain is recomputed
/// from the measured state at every step, and an approach held back by a limit simply goes on
/// from where the state is.
#include "core/eigen_types.h"
#include "dynamics/actuators.h"

namespace tumbledock::control {

/// The parts of one command (all at one instant; τ in C [N·m], F in O [N]).
struct CommandParts {
  Vector6d u_ff = Vector6d::Zero();             ///< feedforward [τ'_ff, F_O,ff]
  Vector3d tau_feedback_C = Vector3d::Zero();   ///< attitude feedback τ'_fb
  Vector3d F_coupling_O = Vector3d::Zero();     ///< thrust cancelling τ'_fb's push on the grip point
  Vector3d F_feedback_O = Vector3d::Zero();     ///< translation feedback
};

struct LimitedInput {
  Vector6d u = Vector6d::Zero();  ///< [τ', F_O] within the limits
  double feedforward_scale = 1.0;
  double attitude_scale = 1.0;
  double translation_scale = 1.0;
};

/// The actuator command of an input as the thrusters and wheels realise it:
/// F_C = R_OCᵀ·F_O, τ_w = τ' + d̂_C × F_C (d̂ the misalignment the controller compensates).
dynamics::ActuatorCommand RealiseInput(const Vector3d& tau_C, const Vector3d& F_O,
                                       const Matrix3d& R_OC, const Vector3d& thrust_offset_C);

/// True when the limits bound the command at all (a wheel-torque or a thrust limit is set).
bool HasCommandLimits(const dynamics::ActuatorLimits& limits);

/// Scales the parts into the limits (file comment). R_OC is the attitude the thrust is realised
/// with; d̂_C the misalignment the controller compensates.
LimitedInput ScaleIntoLimits(const CommandParts& parts, const Matrix3d& R_OC,
                             const Vector3d& thrust_offset_C, const dynamics::ActuatorLimits& limits);

}  // namespace tumbledock::control
