#include "control/command_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/relative_state.h"

namespace tumbledock::control {
namespace {

using Realised = dynamics::ActuatorCommand;  // a command as the actuators see it, in C

/// Largest s in [0, 1] with |base_i + s·step_i| ≤ limit for every i (base within the limit).
double LargestScale(const Vector3d& base, const Vector3d& step, double limit) {
  double s = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (step(i) > 0.0) {
      s = std::min(s, (limit - base(i)) / step(i));
    } else if (step(i) < 0.0) {
      s = std::min(s, (limit + base(i)) / -step(i));
    }
  }
  return std::clamp(s, 0.0, 1.0);
}

double LargestScale(const Realised& base, const Realised& step,
                    const dynamics::ActuatorLimits& limits) {
  double s = 1.0;
  if (limits.wheel_torque) s = std::min(s, LargestScale(base.tau_w_C, step.tau_w_C, *limits.wheel_torque));
  if (limits.thrust_per_axis) s = std::min(s, LargestScale(base.F_C, step.F_C, *limits.thrust_per_axis));
  return s;
}

Realised Add(const Realised& a, double s, const Realised& b) {
  return Realised{a.tau_w_C + s * b.tau_w_C, a.F_C + s * b.F_C};
}

}  // namespace

dynamics::ActuatorCommand RealiseInput(const Vector3d& tau_C, const Vector3d& F_O,
                                       const Matrix3d& R_OC, const Vector3d& thrust_offset_C) {
  dynamics::ActuatorCommand c;
  c.F_C.noalias() = R_OC.transpose() * F_O;
  c.tau_w_C = tau_C + thrust_offset_C.cross(c.F_C);
  return c;
}

bool HasCommandLimits(const dynamics::ActuatorLimits& limits) {
  return limits.wheel_torque.has_value() || limits.thrust_per_axis.has_value();
}

LimitedInput ScaleIntoLimits(const CommandParts& parts, const Matrix3d& R_OC,
                             const Vector3d& thrust_offset_C,
                             const dynamics::ActuatorLimits& limits) {
  LimitedInput out;
  const Vector3d tau_ff = parts.u_ff.segment<3>(kInputTorque);
  const Vector3d F_ff = parts.u_ff.segment<3>(kInputForce);
  const Realised feedforward = RealiseInput(tau_ff, F_ff, R_OC, thrust_offset_C);
  const Realised attitude =
      RealiseInput(parts.tau_feedback_C, parts.F_coupling_O, R_OC, thrust_offset_C);
  const Realised translation =
      RealiseInput(Vector3d::Zero(), parts.F_feedback_O, R_OC, thrust_offset_C);

  out.feedforward_scale = LargestScale(Realised{}, feedforward, limits);
  if (out.feedforward_scale < 1.0) {
    // The feedforward alone exceeds a limit: the grip point cannot be held and the capture is out
    // of reach. What is left to do is to stay near, which the feedforward (mostly a force that
    // turns with the debris) does not do: the feedback goes first, then the feedforward that fits.
    out.attitude_scale = LargestScale(Realised{}, attitude, limits);
    Realised held = Add(Realised{}, out.attitude_scale, attitude);
    out.translation_scale = LargestScale(held, translation, limits);
    held = Add(held, out.translation_scale, translation);
    out.feedforward_scale = LargestScale(held, feedforward, limits);
  } else {
    Realised held = feedforward;
    out.attitude_scale = LargestScale(held, attitude, limits);
    held = Add(held, out.attitude_scale, attitude);
    out.translation_scale = LargestScale(held, translation, limits);
  }
  out.u.segment<3>(kInputTorque) =
      out.feedforward_scale * tau_ff + out.attitude_scale * parts.tau_feedback_C;
  out.u.segment<3>(kInputForce) = out.feedforward_scale * F_ff +
                                  out.attitude_scale * parts.F_coupling_O +
                                  out.translation_scale * parts.F_feedback_O;
  return out;
}

}  // namespace tumbledock::control
