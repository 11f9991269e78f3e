#include "dynamics/actuators.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tumbledock::dynamics {
namespace {

// A momentum within this relative distance of H_max counts as on the envelope (round-off of the
// projection and of the integrator's clamp must not flip the saturated state).
constexpr double kOnEnvelopeRelTol = 1e-12;

double Clip(double value, double limit) { return std::clamp(value, -limit, limit); }

}  // namespace

ActuatorCommand ApplyCommandLimits(const ActuatorCommand& command, const ActuatorLimits& limits) {
  ActuatorCommand out = command;
  if (limits.wheel_torque) {
    for (int i = 0; i < 3; ++i) out.tau_w_C(i) = Clip(command.tau_w_C(i), *limits.wheel_torque);
  }
  if (limits.thrust_per_axis) {
    for (int i = 0; i < 3; ++i) out.F_C(i) = Clip(command.F_C(i), *limits.thrust_per_axis);
  }
  return out;
}

Vector3d EffectiveWheelTorque(const Vector3d& h_w_C, const Vector3d& tau_w_C,
                              const ActuatorLimits& limits) {
  if (!limits.wheel_momentum) return tau_w_C;
  const double H = *limits.wheel_momentum;
  const double on = H * (1.0 - kOnEnvelopeRelTol);
  if (limits.envelope == WheelEnvelope::kBall) {
    const double h2 = h_w_C.squaredNorm();
    const double outward = tau_w_C.dot(h_w_C);
    if (h2 >= on * on && outward > 0.0) {
      return tau_w_C - (outward / h2) * h_w_C;  // keep the tangential part only
    }
    return tau_w_C;
  }
  Vector3d tau = tau_w_C;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(h_w_C(i)) >= on && tau(i) * h_w_C(i) > 0.0) tau(i) = 0.0;
  }
  return tau;
}

bool ClampToEnvelope(Vector3d* h_w_C, const ActuatorLimits& limits) {
  if (!limits.wheel_momentum) return false;
  const double H = *limits.wheel_momentum;
  const double on = H * (1.0 - kOnEnvelopeRelTol);
  if (limits.envelope == WheelEnvelope::kBall) {
    const double n = h_w_C->norm();
    if (n > H) {
      *h_w_C *= H / n;
      // The scaled norm can round one ulp above H; step it inside so |h_w| ≤ H_max holds exactly.
      while (h_w_C->norm() > H) *h_w_C *= 1.0 - std::numeric_limits<double>::epsilon();
    }
    return n >= on;
  }
  bool saturated = false;
  for (int i = 0; i < 3; ++i) {
    double& hi = (*h_w_C)(i);
    if (std::abs(hi) >= on) saturated = true;
    hi = Clip(hi, H);
  }
  return saturated;
}

}  // namespace tumbledock::dynamics
