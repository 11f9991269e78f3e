#include "dynamics/rigid_body.h"

namespace tumbledock::dynamics {

Vector3d BodyRateDerivative(const Matrix3d& I, const Matrix3d& I_inv, const Vector3d& w,
                            const Vector3d& h_w, const Vector3d& tau_w, const Vector3d& torque) {
  const Vector3d H = I * w + h_w;
  return I_inv * (torque - tau_w - w.cross(H));
}

}  // namespace tumbledock::dynamics
