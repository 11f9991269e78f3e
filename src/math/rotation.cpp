#include "math/rotation.h"

#include <algorithm>
#include <cmath>

namespace tumbledock::math {

Matrix3d Skew(const Vector3d& a) {
  Matrix3d s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

Matrix3d RotationFromQuaternion(const Vector4d& q) {
  const Vector3d qv = q.head<3>();
  const double q4 = q(3);
  return (q4 * q4 - qv.squaredNorm()) * Matrix3d::Identity() + 2.0 * qv * qv.transpose() -
         2.0 * q4 * Skew(qv);
}

Eigen::Matrix<double, 4, 3> KinematicsMatrix(const Vector4d& q) {
  Eigen::Matrix<double, 4, 3> xi;
  xi.topRows<3>() = q(3) * Matrix3d::Identity() + Skew(q.head<3>());
  xi.row(3) = -q.head<3>().transpose();
  return xi;
}

Vector4d QuaternionRate(const Vector4d& q_XY, const Vector3d& w_XY_X) {
  return 0.5 * KinematicsMatrix(q_XY) * w_XY_X;
}

Vector4d QuaternionMultiply(const Vector4d& q, const Vector4d& p) {
  // With the attitude-matrix convention above, R(q)·R(p) = R(q ⊗ p) for
  // q ⊗ p = [q4·p_v + p4·q_v − q_v × p_v;  q4·p4 − q_v·p_v]  (Shuster's product).
  const Vector3d qv = q.head<3>();
  const Vector3d pv = p.head<3>();
  Vector4d r;
  r.head<3>() = q(3) * pv + p(3) * qv - qv.cross(pv);
  r(3) = q(3) * p(3) - qv.dot(pv);
  return r;
}

Vector4d QuaternionInverse(const Vector4d& q) {
  return Vector4d(-q(0), -q(1), -q(2), q(3));
}

Vector4d QuaternionFromRotation(const Matrix3d& R) {
  // Shepperd: divide by the largest of 4·q_i², for accuracy. From R(q):
  // trace = 4·q4² − 1, 1 + 2·R(i,i) − trace = 4·q_i², R(1,2) − R(2,1) = 4·q4·q1 (cyclic),
  // R(0,1) + R(1,0) = 4·q1·q2 (cyclic).
  const double tr = R.trace();
  const double d0 = R(0, 0), d1 = R(1, 1), d2 = R(2, 2);
  Vector4d q;
  if (tr >= d0 && tr >= d1 && tr >= d2) {
    const double q4 = 0.5 * std::sqrt(std::max(0.0, 1.0 + tr));
    q << (R(1, 2) - R(2, 1)) / (4.0 * q4), (R(2, 0) - R(0, 2)) / (4.0 * q4),
        (R(0, 1) - R(1, 0)) / (4.0 * q4), q4;
  } else if (d0 >= d1 && d0 >= d2) {
    const double q1 = 0.5 * std::sqrt(std::max(0.0, 1.0 + 2.0 * d0 - tr));
    q << q1, (R(0, 1) + R(1, 0)) / (4.0 * q1), (R(0, 2) + R(2, 0)) / (4.0 * q1),
        (R(1, 2) - R(2, 1)) / (4.0 * q1);
  } else if (d1 >= d2) {
    const double q2 = 0.5 * std::sqrt(std::max(0.0, 1.0 + 2.0 * d1 - tr));
    q << (R(0, 1) + R(1, 0)) / (4.0 * q2), q2, (R(1, 2) + R(2, 1)) / (4.0 * q2),
        (R(2, 0) - R(0, 2)) / (4.0 * q2);
  } else {
    const double q3 = 0.5 * std::sqrt(std::max(0.0, 1.0 + 2.0 * d2 - tr));
    q << (R(0, 2) + R(2, 0)) / (4.0 * q3), (R(1, 2) + R(2, 1)) / (4.0 * q3), q3,
        (R(0, 1) - R(1, 0)) / (4.0 * q3);
  }
  if (q(3) < 0.0) q = -q;
  return q.normalized();
}

double RotationAngle(const Vector4d& q) {
  return 2.0 * std::atan2(q.head<3>().norm(), std::abs(q(3)));
}

}  // namespace tumbledock::math
