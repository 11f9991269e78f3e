#pragma once
/// Rotations and quaternions: the one place where attitude conventions live (MODEL.md).
///
/// A quaternion q_XY = [q1, q2, q3, q4] (vector part first, scalar LAST) is the attitude of
/// frame X relative to frame Y. Its attitude matrix
///     R_XY = R(q) = (q4² − |q_v|²)·I3 + 2·q_v·q_vᵀ − 2·q4·[q_v×]
/// maps Y components to X components (v_X = R_XY · v_Y), and the kinematics (paper eqs. 4–5) are
///     dq_XY/dt = ½·Ξ(q)·w_XY_X,   Ξ(q) = [q4·I3 + [q_v×]; −q_vᵀ]   (4×3),
/// where w_XY_X is the angular velocity of X relative to Y, expressed in X.
/// Composition: R(q_XY ⊗ q_YZ) = R_XY·R_YZ, so q_XZ = q_XY ⊗ q_YZ.
/// Eigen's Quaternion::toRotationMatrix() on the same four numbers gives R(q)ᵀ: never mix them.
#include "core/eigen_types.h"

namespace tumbledock::math {

/// [a×]: the skew-symmetric matrix with [a×]·b = a × b (the paper's sk(a)).
Matrix3d Skew(const Vector3d& a);

/// R(q) as above. Requires |q| = 1 (not checked here: hot path).
Matrix3d RotationFromQuaternion(const Vector4d& q);

/// Ξ(q) (4×3) of the kinematics dq/dt = ½·Ξ(q)·w.
Eigen::Matrix<double, 4, 3> KinematicsMatrix(const Vector4d& q);

/// dq_XY/dt for the rate w_XY_X.
Vector4d QuaternionRate(const Vector4d& q_XY, const Vector3d& w_XY_X);

/// q_XZ = q_XY ⊗ q_YZ, so that R(q_XZ) = R(q_XY)·R(q_YZ).
Vector4d QuaternionMultiply(const Vector4d& q_XY, const Vector4d& q_YZ);

/// q_YX from q_XY (the conjugate [−q_v, q4]).
Vector4d QuaternionInverse(const Vector4d& q_XY);

/// The unit quaternion with R(q) = R_XY (Shepperd's method, q4 ≥ 0). Requires R orthonormal.
Vector4d QuaternionFromRotation(const Matrix3d& R_XY);

/// Rotation angle [rad] in [0, π] of q (the attitude error of a relative quaternion).
double RotationAngle(const Vector4d& q);

/// The identity attitude [0, 0, 0, 1].
inline Vector4d IdentityQuaternion() { return Vector4d(0.0, 0.0, 0.0, 1.0); }

}  // namespace tumbledock::math
