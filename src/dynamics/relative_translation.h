#pragma once
/// Full nonlinear relative translational motion of the chaser centre of mass with respect to the
/// debris centre of mass, in the debris' LVLH frame O (not Clohessy–Wiltshire; paper eq. 1 is
/// its linearisation). With r = r_CD_O, v = v_CD_O (rate of the O components),
/// Ω = w_OI_O, Ω̇ = dw_OI_O, R = [|r_D|, 0, 0]:
///   dv/dt = −2·Ω×v − Ω̇×r − Ω×(Ω×r) + μ·R/|R|³ − μ·(R + r)/|R + r|³ + F_O/m.
#include "core/eigen_types.h"
#include "dynamics/kepler_orbit.h"

namespace tumbledock::dynamics {

/// Acceleration of the O components of r_CD_O [m/s²] for a force F_O [N] on mass m [kg].
Vector3d RelativeAcceleration_O(const OrbitState& debris_orbit, const Vector3d& r_CD_O,
                                const Vector3d& v_CD_O, const Vector3d& force_O, double mass,
                                double mu);

}  // namespace tumbledock::dynamics
