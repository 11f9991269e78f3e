// Plant bookkeeping and kinematics: the packed layout, the docking-point velocity against
// finite differences of the docking-point position along an integrated trajectory, and the
// relative rate helpers against finite differences of the relative quaternion.
#include "dynamics/plant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/constants.h"
#include "math/rk4.h"
#include "math/rotation.h"
#include "support/nominal_case.h"

namespace tumbledock::dynamics {
namespace {

// Five-point central difference at h = 0.01 s of r_pts_O (|r| ≈ 120 m, point rates ≲ 0.5 rad/s):
// truncation h⁴/30·|r⁽⁵⁾| ≈ 3e-10·(1.4 m·0.5⁵ s⁻⁵) ≈ 1.5e-11 m/s; round-off 1.5·ε·120 m/h ≈
// 4e-12 m/s; RK4's step-to-step error noise ≈ (|w|h)⁵/120·|P|/h ≈ 3e-12 m/s. Bound ×30 above.
constexpr double kFdStep = 0.01;                // [s] = integration step
constexpr double kPointVelocityFdTol = 1e-9;   // [m/s]
// Relative rate from 2·Ξ(q)ᵀ·q̇ with a five-point q̇ at h = 0.01 s: ε/h ≈ 2e-14 rad/s noise.
constexpr double kRateFdTol = 1e-11;  // [rad/s]

PlantState TumblingState() {
  PlantState s;
  s.q_DI = Vector4d(0.1, 0.2, -0.1, 0.95).normalized();
  s.w_DI_D = Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  s.q_CI = Vector4d(-0.2, 0.1, 0.3, 0.9).normalized();
  s.w_CI_C = Vector3d(0.05, 0.2, -0.1);
  s.h_w_C = Vector3d(0.1, -0.2, 0.3);
  s.r_CD_O = Vector3d(50.0, 27.0, 100.0);
  s.v_CD_O = Vector3d(0.0, -2.0, 0.0);
  return s;
}

PlantModel TumblingModel() {
  PlantModel m = test_support::PlantModelWithoutMisalignment();
  m.debris.inertia_D = Vector3d(1.1 * 2.0, 1.1 * 2.0, 1.1).asDiagonal();  // cylinder, k = 2
  m.chaser.inertia_C = Vector3d(2.0, 2.4, 2.2).asDiagonal();
  m.chaser.thrust_offset_C = Vector3d(1.0, 1.0, 1.0).normalized() * 2e-3;
  return m;
}

TEST(Plant, PackUnpackRoundTripAndLayout) {
  PlantVector x;
  for (int i = 0; i < kPlantStateSize; ++i) x(i) = 1.0 + i;
  const PlantState s = PlantState::Unpack(x);
  EXPECT_EQ(s.q_DI, Vector4d(1, 2, 3, 4));
  EXPECT_EQ(s.w_DI_D, Vector3d(5, 6, 7));
  EXPECT_EQ(s.q_CI, Vector4d(8, 9, 10, 11));
  EXPECT_EQ(s.w_CI_C, Vector3d(12, 13, 14));
  EXPECT_EQ(s.h_w_C, Vector3d(15, 16, 17));
  EXPECT_EQ(s.r_CD_O, Vector3d(18, 19, 20));
  EXPECT_EQ(s.v_CD_O, Vector3d(21, 22, 23));
  EXPECT_EQ(s.Pack(), x);
}

TEST(Plant, DerivativeBlocksByHand) {
  const PlantModel model = TumblingModel();
  const Plant plant(model);
  const PlantState s = TumblingState();
  ActuatorCommand cmd;
  cmd.tau_w_C = Vector3d(0.01, -0.02, 0.03);
  cmd.F_C = Vector3d(0.5, 1.0, -0.7);
  const PlantState d = PlantState::Unpack(plant.Derivative(12.0, s.Pack(), cmd));
  EXPECT_EQ(d.h_w_C, cmd.tau_w_C);  // no limits: the wheels take the whole command
  EXPECT_EQ(d.r_CD_O, s.v_CD_O);
  EXPECT_LT((d.q_DI - math::QuaternionRate(s.q_DI, s.w_DI_D)).norm(), 1e-16);
  EXPECT_LT((d.q_CI - math::QuaternionRate(s.q_CI, s.w_CI_C)).norm(), 1e-16);
  // Thrust enters translation through R_OC = R_OI·R_ICᵀ: compare with and without thrust.
  ActuatorCommand no_thrust = cmd;
  no_thrust.F_C.setZero();
  const PlantState d0 = PlantState::Unpack(plant.Derivative(12.0, s.Pack(), no_thrust));
  const OrbitState orbit = plant.orbit().StateAt(12.0);
  const Vector3d a_thrust =
      orbit.R_OI * math::RotationFromQuaternion(s.q_CI).transpose() * cmd.F_C / model.chaser.mass;
  EXPECT_LT((d.v_CD_O - d0.v_CD_O - a_thrust).norm(), 1e-15)
      << (d.v_CD_O - d0.v_CD_O).transpose() << " vs " << a_thrust.transpose();
}

TEST(Plant, DockingPointVelocityIsDerivativeOfPosition) {
  const Plant plant(TumblingModel());
  ActuatorCommand cmd;  // constant command: the trajectory is smooth (no ZOH jumps)
  cmd.tau_w_C = Vector3d(0.01, -0.005, 0.008);
  cmd.F_C = Vector3d(0.4, -0.3, 0.6);
  const auto f = [&](double t, const PlantVector& y) -> PlantVector {
    return plant.Derivative(t, y, cmd);
  };
  constexpr int kSteps = 3000;  // 30 s: several debris and chaser turns
  std::vector<PlantVector> xs;
  xs.reserve(kSteps + 1);
  xs.push_back(TumblingState().Pack());
  for (int k = 0; k < kSteps; ++k) xs.push_back(math::Rk4Step(f, k * kFdStep, xs.back(), kFdStep));
  const auto r_pts = [&](int k) -> Vector3d {
    return plant.DockingPointsAt(k * kFdStep, PlantState::Unpack(xs[k])).r_pts_O;
  };
  double worst = 0.0, max_v = 0.0, max_rot_term = 0.0;
  for (int k = 2; k <= kSteps - 2; ++k) {
    const Vector3d fd =
        (-r_pts(k + 2) + 8.0 * r_pts(k + 1) - 8.0 * r_pts(k - 1) + r_pts(k - 2)) / (12.0 * kFdStep);
    const PlantState s = PlantState::Unpack(xs[k]);
    const Vector3d v = plant.DockingPointsAt(k * kFdStep, s).v_pts_O;
    const double err = (fd - v).norm();
    if (err > worst) worst = err;
    max_v = std::max(max_v, v.norm());
    max_rot_term = std::max(max_rot_term, (v - s.v_CD_O).norm());
    ASSERT_LT(err, kPointVelocityFdTol) << "t = " << k * kFdStep << ": fd " << fd.transpose()
                                         << ", v_pts " << v.transpose();
  }
  std::printf(
      "[ measured ] v_pts_O vs 5-point FD of r_pts_O (h = %.2f s, 30 s, RK4 h = %.2f s): max err "
      "%.2e m/s; |v_pts| up to %.2f m/s, rotation terms up to %.2f m/s\n",
      kFdStep, kFdStep, worst, max_v, max_rot_term);
}

TEST(Plant, DockingPointsAreTheGripPointsDifferencedInInertial) {
  // r_pts_O from the inertial positions of the two grip points, rotated into O.
  const PlantModel model = TumblingModel();
  const Plant plant(model);
  const PlantState s = TumblingState();
  const double t = 321.0;
  const OrbitState o = plant.orbit().StateAt(t);
  const Vector3d r_C_I = o.r_I + o.R_OI.transpose() * s.r_CD_O;
  const Vector3d grip_C_I =
      r_C_I + math::RotationFromQuaternion(s.q_CI).transpose() * model.chaser.grip_C;
  const Vector3d grip_D_I =
      o.r_I + math::RotationFromQuaternion(s.q_DI).transpose() * model.debris.grip_D;
  const Vector3d expected = o.R_OI * (grip_C_I - grip_D_I);
  const Vector3d got = plant.DockingPointsAt(t, s).r_pts_O;
  // Differencing 7e6 m inertial positions: ε·7e6 ≈ 2e-9 m.
  EXPECT_LT((got - expected).norm(), 1e-8) << got.transpose() << " vs " << expected.transpose();
}

TEST(Plant, RelativeRatesMatchRelativeQuaternionRate) {
  const Plant plant(TumblingModel());
  const ActuatorCommand cmd;
  const auto f = [&](double t, const PlantVector& y) -> PlantVector {
    return plant.Derivative(t, y, cmd);
  };
  std::vector<PlantVector> xs{TumblingState().Pack()};
  for (int k = 0; k < 8; ++k) xs.push_back(math::Rk4Step(f, k * kFdStep, xs.back(), kFdStep));
  const auto q_CD = [&](int k) -> Vector4d {
    return RelativeAttitude_CD(PlantState::Unpack(xs[k]));
  };
  const int k = 4;
  const Vector4d dq =
      (-q_CD(k + 2) + 8.0 * q_CD(k + 1) - 8.0 * q_CD(k - 1) + q_CD(k - 2)) / (12.0 * kFdStep);
  // Inverting dq/dt = ½·Ξ(q)·w with ΞᵀΞ = |q|²·I and Ξᵀq = 0: w = 2·Ξ(q)ᵀ·dq/dt.
  const Vector4d q = q_CD(k);
  const Vector3d w_fd = 2.0 * math::KinematicsMatrix(q).transpose() * dq;
  const PlantState s = PlantState::Unpack(xs[k]);
  const Vector3d w_C = RelativeRate_CD_C(s);
  EXPECT_LT((w_fd - w_C).norm(), kRateFdTol) << w_fd.transpose() << " vs " << w_C.transpose();
  const Matrix3d R_DC = math::RotationFromQuaternion(q).transpose();
  EXPECT_LT((R_DC * w_C - RelativeRate_CD_D(s)).norm(), 1e-15);
  // q_CD maps D to C: R(q_CD) = R_CI·R_DIᵀ.
  const Matrix3d R_CD = math::RotationFromQuaternion(s.q_CI) *
                        math::RotationFromQuaternion(s.q_DI).transpose();
  EXPECT_LT((math::RotationFromQuaternion(q) - R_CD).norm(), 1e-14);
}

TEST(Plant, DebrisInvariantHelpers) {
  const PlantModel model = TumblingModel();
  const Plant plant(model);
  const PlantState s = TumblingState();
  const Vector3d H = plant.DebrisAngularMomentum_I(s);
  EXPECT_NEAR(H.norm(), (model.debris.inertia_D * s.w_DI_D).norm(), 1e-15);
  EXPECT_NEAR(plant.DebrisKineticEnergy(s), 0.5 * s.w_DI_D.dot(model.debris.inertia_D * s.w_DI_D),
              1e-16);
  const Vector3d H_C = plant.ChaserAngularMomentum_I(s);
  EXPECT_NEAR(H_C.norm(), (model.chaser.inertia_C * s.w_CI_C + s.h_w_C).norm(), 1e-15);
}

}  // namespace
}  // namespace tumbledock::dynamics
