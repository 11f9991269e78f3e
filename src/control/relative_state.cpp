#include "control/relative_state.h"

#include <algorithm>
#include <cmath>

#include "math/rotation.h"

namespace tumbledock::control {

RelativeKinematics ComputeRelativeKinematics(const dynamics::OrbitState& orbit,
                                             const dynamics::PlantState& state,
                                             const Vector3d& grip_C, const Vector3d& grip_D) {
  RelativeKinematics k;
  k.orbit = orbit;
  const Vector4d q_CI = state.q_CI.normalized();
  const Vector4d q_DI = state.q_DI.normalized();
  const Matrix3d R_CI = math::RotationFromQuaternion(q_CI);
  const Matrix3d R_DI = math::RotationFromQuaternion(q_DI);
  k.R_OC = orbit.R_OI * R_CI.transpose();
  k.R_OD = orbit.R_OI * R_DI.transpose();
  k.R_CD = R_CI * R_DI.transpose();

  Vector4d q_CD = math::QuaternionMultiply(q_CI, math::QuaternionInverse(q_DI));
  q_CD.normalize();
  if (q_CD(3) < 0.0) q_CD = -q_CD;  // same attitude, the short way round
  k.q_CD = q_CD;

  const Vector3d W = orbit.w_OI_O();
  k.w_CI_C = state.w_CI_C;
  k.w_DI_D = state.w_DI_D;
  k.w_DI_C = k.R_CD * state.w_DI_D;
  k.w_CD_C = state.w_CI_C - k.w_DI_C;
  k.w_CO_O = k.R_OC * state.w_CI_C - W;
  k.w_DO_O = k.R_OD * state.w_DI_D - W;
  k.p_C_O = k.R_OC * grip_C;
  k.p_D_O = k.R_OD * grip_D;
  k.dp_C_O = k.w_CO_O.cross(k.p_C_O);
  k.dp_D_O = k.w_DO_O.cross(k.p_D_O);
  k.r_CD_O = state.r_CD_O;
  k.v_CD_O = state.v_CD_O;
  k.r_pts_O = state.r_CD_O + k.p_C_O - k.p_D_O;
  k.v_pts_O = state.v_CD_O + k.dp_C_O - k.dp_D_O;
  return k;
}

Vector12d PackRelativeState(const RelativeKinematics& k) {
  Vector12d x;
  x.segment<3>(kStateQ) = k.q_CD.head<3>();
  x.segment<3>(kStateW) = k.w_CD_C;
  x.segment<3>(kStateR) = k.r_pts_O;
  x.segment<3>(kStateV) = k.v_pts_O;
  return x;
}

dynamics::PlantState PlantStateFromRelative(const dynamics::OrbitState& orbit,
                                            const Vector12d& x,
                                            const dynamics::PlantState& reference,
                                            const Vector3d& grip_C, const Vector3d& grip_D) {
  dynamics::PlantState s = reference;
  const Vector3d q_v = x.segment<3>(kStateQ);
  const double q4 = std::sqrt(std::max(0.0, 1.0 - q_v.squaredNorm()));
  const Vector4d q_CD(q_v.x(), q_v.y(), q_v.z(), q4);
  const Vector4d q_DI = reference.q_DI.normalized();
  s.q_DI = q_DI;
  s.q_CI = math::QuaternionMultiply(q_CD, q_DI);  // q_CI = q_CD ⊗ q_DI

  const Matrix3d R_CI = math::RotationFromQuaternion(s.q_CI);
  const Matrix3d R_DI = math::RotationFromQuaternion(q_DI);
  const Matrix3d R_OC = orbit.R_OI * R_CI.transpose();
  const Matrix3d R_OD = orbit.R_OI * R_DI.transpose();
  const Matrix3d R_CD = R_CI * R_DI.transpose();
  s.w_CI_C = x.segment<3>(kStateW) + R_CD * reference.w_DI_D;

  const Vector3d W = orbit.w_OI_O();
  const Vector3d p_C_O = R_OC * grip_C;
  const Vector3d p_D_O = R_OD * grip_D;
  const Vector3d dp_C_O = (R_OC * s.w_CI_C - W).cross(p_C_O);
  const Vector3d dp_D_O = (R_OD * reference.w_DI_D - W).cross(p_D_O);
  s.r_CD_O = x.segment<3>(kStateR) - p_C_O + p_D_O;
  s.v_CD_O = x.segment<3>(kStateV) - dp_C_O + dp_D_O;
  return s;
}

}  // namespace tumbledock::control
