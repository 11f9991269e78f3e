#include "dynamics/relative_translation.h"

#include <cmath>

namespace tumbledock::dynamics {

Vector3d RelativeAcceleration_O(const OrbitState& debris_orbit, const Vector3d& r_CD_O,
                                const Vector3d& v_CD_O, const Vector3d& force_O, double mass,
                                double mu) {
  const Vector3d W = debris_orbit.w_OI_O();
  const Vector3d dW = debris_orbit.dw_OI_O();
  const double Rd = debris_orbit.radius;
  // Differential gravity μ·R/|R|³ − μ·ρ/|ρ|³ with ρ = R + r, R = [Rd, 0, 0], evaluated without
  // cancellation: with q = (|ρ|² − Rd²)/Rd² = (2·Rd·r_x + |r|²)/Rd² and f = (1 + q)^{3/2} − 1,
  // μR/R³ − μρ/|ρ|³ = μ/|ρ|³ · (f·R − r), |ρ|³ = Rd³·(1 + f).
  const double q = (2.0 * Rd * r_CD_O.x() + r_CD_O.squaredNorm()) / (Rd * Rd);
  const double f = std::expm1(1.5 * std::log1p(q));
  const double rho3 = Rd * Rd * Rd * (1.0 + f);
  const Vector3d gravity = (mu / rho3) * (Vector3d(f * Rd, 0.0, 0.0) - r_CD_O);
  return -2.0 * W.cross(v_CD_O) - dW.cross(r_CD_O) - W.cross(W.cross(r_CD_O)) + gravity +
         force_O / mass;
}

}  // namespace tumbledock::dynamics
