// Rotation conventions against definitions that do not use our own composition code:
// the attitude matrix of an axis-angle rotation written out by hand, and the kinematics
// checked by finite differences of the attitude matrix.
#include "math/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/constants.h"

namespace tumbledock::math {
namespace {

// Products of unit quaternions and 3×3 rotations are exact to a few ulps.
constexpr double kRoundOff = 1e-14;

Vector4d RandomUnitQuaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector4d q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

TEST(Rotation, AttitudeMatrixOfRotationAboutZ) {
  // Frame X is frame Y turned by +θ about z: a vector fixed in Y has X components
  // rotated by −θ (passive rotation). q = [0, 0, sin(θ/2), cos(θ/2)].
  const double theta = 0.7;
  const Vector4d q(0.0, 0.0, std::sin(theta / 2), std::cos(theta / 2));
  Matrix3d expected;
  expected << std::cos(theta), std::sin(theta), 0.0,  //
      -std::sin(theta), std::cos(theta), 0.0,         //
      0.0, 0.0, 1.0;
  EXPECT_LT((RotationFromQuaternion(q) - expected).norm(), kRoundOff);
}

TEST(Rotation, MatrixIsOrthonormalAndComposes) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 100; ++i) {
    const Vector4d q = RandomUnitQuaternion(rng);
    const Vector4d p = RandomUnitQuaternion(rng);
    const Matrix3d Rq = RotationFromQuaternion(q);
    EXPECT_LT((Rq * Rq.transpose() - Matrix3d::Identity()).norm(), kRoundOff);
    EXPECT_NEAR(Rq.determinant(), 1.0, kRoundOff);
    EXPECT_LT((RotationFromQuaternion(QuaternionMultiply(q, p)) - Rq * RotationFromQuaternion(p))
                  .norm(),
              kRoundOff);
    EXPECT_LT((RotationFromQuaternion(QuaternionInverse(q)) - Rq.transpose()).norm(), kRoundOff);
  }
}

TEST(Rotation, QuaternionFromRotationInvertsRotationFromQuaternion) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200; ++i) {
    Vector4d q = RandomUnitQuaternion(rng);
    if (q(3) < 0) q = -q;
    const Vector4d back = QuaternionFromRotation(RotationFromQuaternion(q));
    EXPECT_LT((back - q).norm(), 1e-13) << "case " << i;
  }
}

TEST(Rotation, KinematicsMatchFiniteDifferenceOfAttitudeMatrix) {
  // dR_XY/dt = −[w_XY_X×]·R_XY for the stated kinematics. Central difference with
  // h = 1e-5 has truncation error ~h²·|w|³ ≈ 1e-10 and round-off ~1e-16/h ≈ 1e-11.
  constexpr double kFiniteDifferenceTolerance = 1e-9;
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Vector4d q = RandomUnitQuaternion(rng);
    const Vector3d w(0.3, -0.2, 0.5);
    const double h = 1e-5;
    const Vector4d qdot = QuaternionRate(q, w);
    const Matrix3d dR = (RotationFromQuaternion((q + h * qdot)) -
                         RotationFromQuaternion((q - h * qdot))) / (2 * h);
    const Matrix3d expected = -Skew(w) * RotationFromQuaternion(q);
    EXPECT_LT((dR - expected).norm(), kFiniteDifferenceTolerance) << "case " << i;
  }
}

TEST(Rotation, RotationAngle) {
  const double theta = 2.5;
  const Vector4d q(std::sin(theta / 2) / std::sqrt(3.0), std::sin(theta / 2) / std::sqrt(3.0),
                   std::sin(theta / 2) / std::sqrt(3.0), std::cos(theta / 2));
  EXPECT_NEAR(RotationAngle(q), theta, kRoundOff);
  EXPECT_NEAR(RotationAngle(-q), theta, kRoundOff);  // q and −q are the same attitude
}

}  // namespace
}  // namespace tumbledock::math
