#pragma once
/// Euler's equations of a rigid body carrying wheels (paper eqs. 8–12), in its body frame B:
///   I·dw/dt = −w × (I·w + h_w) − τ_w + N,     dh_w/dt = τ_w,
/// where w = w_BI_B [rad/s], h_w the wheels' momentum [N·m·s], τ_w the torque the motors
/// apply to the wheels [N·m] (the body feels −τ_w) and N the external torque [N·m].
/// A torque-free body without wheels is the case h_w = τ_w = N = 0.
#include "core/eigen_types.h"

namespace tumbledock::dynamics {

/// dw/dt [rad/s²]. I_inv must be the inverse of I (precomputed by the caller's model).
Vector3d BodyRateDerivative(const Matrix3d& I, const Matrix3d& I_inv, const Vector3d& w,
                            const Vector3d& h_w, const Vector3d& tau_w, const Vector3d& torque);

}  // namespace tumbledock::dynamics
