// Attitude dynamics against closed forms and invariants that do not use our integrator's
// internals: the torque-free axisymmetric body (body rates and the full attitude, written with
// Rodrigues' formula, not quaternions), conservation of H in I and of kinetic energy for a
// triaxial body, and conservation of the chaser's total angular momentum (body + wheels) under
// a time-varying wheel torque.
#include "dynamics/rigid_body.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.h"
#include "dynamics/plant.h"
#include "math/rk4.h"
#include "math/rotation.h"
#include "support/nominal_case.h"

namespace tumbledock::dynamics {
namespace {

using Vector7 = Eigen::Matrix<double, 7, 1>;  // [q_BI (4), w_BI_B (3)]

// RK4 at h = 0.01 s with |w| ≈ 0.45 rad/s: local error ≈ (|w|·h)⁵/120 ≈ 2e-13 per step; over
// 1e5 steps the invariants drift ≲ 1e-11 relative, so 1e-10 (MODEL.md's bar) holds with margin.
constexpr double kInvariantRelTol = 1e-10;
// Axisymmetric closed form over 200 s at h = 0.01 s: the phase error grows linearly,
// ≈ 2e4 steps·(|w|·h)⁵/120 ≈ 4e-9 rad; allow 1e-8 in rates (relative) and attitude (rad).
constexpr double kClosedFormTol = 1e-8;

/// Active rotation by angle θ about the unit axis k (Rodrigues), written without quaternions:
/// cos θ·I + sin θ·[k×] + (1 − cos θ)·k·kᵀ.
Matrix3d AxisAngleActive(const Vector3d& k, double theta) {
  Matrix3d K;
  K << 0.0, -k.z(), k.y(), k.z(), 0.0, -k.x(), -k.y(), k.x(), 0.0;
  return std::cos(theta) * Matrix3d::Identity() + std::sin(theta) * K +
         (1.0 - std::cos(theta)) * k * k.transpose();
}

Vector7 TorqueFree(const Matrix3d& I, const Matrix3d& I_inv, const Vector7& x) {
  Vector7 dx;
  const Vector4d q = x.head<4>();
  const Vector3d w = x.tail<3>();
  dx.head<4>() = math::QuaternionRate(q, w);
  dx.tail<3>() =
      BodyRateDerivative(I, I_inv, w, Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero());
  return dx;
}

Matrix3d R_IB(const Vector7& x) {
  return math::RotationFromQuaternion(x.head<4>().normalized()).transpose();
}

TEST(RigidBody, EulerEquationsByHand) {
  // I·ẇ = −w × (I·w + h) − τ + N, written component-wise for a diagonal I.
  const Matrix3d I = Vector3d(1.0, 2.0, 3.0).asDiagonal();
  const Vector3d w(0.3, -0.2, 0.5), h(0.1, 0.0, -0.2), tau(0.01, 0.02, -0.03), N(0.0, 0.05, 0.0);
  const Vector3d H = I * w + h;
  const Vector3d expected((N.x() - tau.x() - (w.y() * H.z() - w.z() * H.y())) / 1.0,
                          (N.y() - tau.y() - (w.z() * H.x() - w.x() * H.z())) / 2.0,
                          (N.z() - tau.z() - (w.x() * H.y() - w.y() * H.x())) / 3.0);
  const Vector3d got = BodyRateDerivative(I, I.inverse(), w, h, tau, N);
  EXPECT_LT((got - expected).norm(), 1e-15) << got.transpose() << " vs " << expected.transpose();
}

TEST(RigidBody, AxisymmetricPrecessionClosedForm) {
  // I = diag(I1, I1, I3). Body rates: w3 constant, w1 + i·w2 = (w1(0) + i·w2(0))·e^{iλt},
  // λ = (I3 − I1)/I1·w3. Attitude: R_IB(t) = Rot(Ĥ_I, |H|/I1·t)·R_IB(0)·Rot(ẑ, −λ·t) (the rate
  // is w = H_B/I1 − λ·ẑ: precession about the inertially fixed H plus spin about the body axis).
  const double I1 = 1.1 * 2.0, I3 = 1.1;  // cylinder-like, k = 2 (MODEL.md's range)
  const Matrix3d I = Vector3d(I1, I1, I3).asDiagonal();
  const Matrix3d I_inv = I.inverse();
  const Vector3d w0 = Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  const Vector4d q0 = Vector4d(0.1, -0.3, 0.2, 0.9).normalized();
  Vector7 x;
  x << q0, w0;
  const double lambda = (I3 - I1) / I1 * w0.z();
  const Matrix3d R0 = R_IB(x);
  const Vector3d H_I = R0 * (I * w0);
  const Vector3d H_hat = H_I.normalized();
  constexpr double kStep = 0.01;  // [s]
  constexpr int kSteps = 20000;   // 200 s
  const auto f = [&](double, const Vector7& y) -> Vector7 { return TorqueFree(I, I_inv, y); };
  double worst_rate = 0.0, worst_att = 0.0, worst_dir = 0.0;
  for (int k = 1; k <= kSteps; ++k) {
    x = math::Rk4Step(f, (k - 1) * kStep, x, kStep);
    if (k % 100 != 0) continue;
    const double t = k * kStep;
    const Vector3d w_expected(w0.x() * std::cos(lambda * t) - w0.y() * std::sin(lambda * t),
                              w0.x() * std::sin(lambda * t) + w0.y() * std::cos(lambda * t),
                              w0.z());
    worst_rate = std::max(worst_rate, (x.tail<3>() - w_expected).norm() / w0.norm());
    const Matrix3d R_expected = AxisAngleActive(H_hat, H_I.norm() / I1 * t) * R0 *
                                AxisAngleActive(Vector3d::UnitZ(), -lambda * t);
    // Angle of R_IB·R_expectedᵀ: acos((trace − 1)/2), robust form via the antisymmetric part.
    const Matrix3d dR = R_IB(x) * R_expected.transpose();
    const Vector3d axis(dR(2, 1) - dR(1, 2), dR(0, 2) - dR(2, 0), dR(1, 0) - dR(0, 1));
    worst_att = std::max(worst_att, std::atan2(0.5 * axis.norm(), 0.5 * (dR.trace() - 1.0)));
    const Vector3d H_now = R_IB(x) * (I * x.tail<3>());
    worst_dir = std::max(worst_dir, (H_now.normalized() - H_hat).norm());
  }
  std::printf(
      "[ measured ] axisymmetric k = 2, RK4 h = %.2f s, 200 s: rate err %.2e (rel), attitude err "
      "%.2e rad, H direction err %.2e\n",
      kStep, worst_rate, worst_att, worst_dir);
  EXPECT_LT(worst_rate, kClosedFormTol);
  EXPECT_LT(worst_att, kClosedFormTol);
  EXPECT_LT(worst_dir, kInvariantRelTol);
}

TEST(RigidBody, TriaxialConservesMomentumInInertialAndEnergy) {
  const Matrix3d I = Vector3d(0.8, 1.1, 1.7).asDiagonal();  // I1 < I2 < I3, intermediate axis
  const Matrix3d I_inv = I.inverse();
  Vector7 x;
  x << math::IdentityQuaternion(), Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  const Vector3d H0 = R_IB(x) * (I * x.tail<3>());
  const double T0 = 0.5 * x.tail<3>().dot(I * x.tail<3>());
  constexpr double kStep = 0.01;  // [s]
  constexpr int kSteps = 100000;  // 1000 s
  const auto f = [&](double, const Vector7& y) -> Vector7 { return TorqueFree(I, I_inv, y); };
  double worst_H = 0.0, worst_T = 0.0, worst_qnorm = 0.0;
  for (int k = 1; k <= kSteps; ++k) {
    x = math::Rk4Step(f, (k - 1) * kStep, x, kStep);
    if (k % 100 != 0) continue;
    const Vector3d w = x.tail<3>();
    worst_H = std::max(worst_H, (R_IB(x) * (I * w) - H0).norm() / H0.norm());
    worst_T = std::max(worst_T, std::abs(0.5 * w.dot(I * w) / T0 - 1.0));
    worst_qnorm = std::max(worst_qnorm, std::abs(x.head<4>().norm() - 1.0));
  }
  std::printf(
      "[ measured ] triaxial diag(0.8,1.1,1.7), RK4 h = %.2f s, 1000 s: |dH_I|/|H| %.2e, |dT|/T "
      "%.2e, | |q|-1 | %.2e (no renormalisation)\n",
      kStep, worst_H, worst_T, worst_qnorm);
  EXPECT_LT(worst_H, kInvariantRelTol);
  EXPECT_LT(worst_T, kInvariantRelTol);
}

TEST(RigidBody, ChaserTotalMomentumConstantUnderWheelTorque) {
  // Wheel torques are internal: with no thrust and no misalignment torque R_IC·(I_C·w + h_w) is
  // constant in I whatever the (zero-order-held, time-varying) wheel command. A triaxial chaser
  // inertia makes the gyroscopic terms non-trivial; the plant's debris and orbit run alongside.
  PlantModel model = test_support::PlantModelWithoutMisalignment();
  model.chaser.inertia_C << 2.0, 0.1, -0.05, 0.1, 2.5, 0.08, -0.05, 0.08, 1.8;
  model.chaser.thrust_offset_C = Vector3d(1.0, 1.0, 1.0).normalized() * 2e-3;  // no thrust: inert
  const Plant plant(model);
  PlantState s;
  s.q_CI = Vector4d(0.2, 0.1, -0.3, 0.9).normalized();
  s.w_CI_C = Vector3d(0.1, -0.05, 0.2);
  s.h_w_C = Vector3d(0.05, 0.02, -0.01);
  s.w_DI_D = Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  s.r_CD_O = Vector3d(50.0, 27.0, 100.0);
  PlantVector x = s.Pack();
  const Vector3d H0 = plant.ChaserAngularMomentum_I(s);
  constexpr double kStep = 0.01;        // [s] integration step
  constexpr int kStepsPerControl = 10;  // command held for 0.1 s
  constexpr int kSteps = 60000;         // 600 s
  double worst = 0.0, max_h = 0.0;
  ActuatorCommand cmd;
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * kStep;
    if (k % kStepsPerControl == 0) {
      cmd.tau_w_C = 0.02 * Vector3d(std::sin(0.1 * t), std::cos(0.07 * t), std::sin(0.05 * t + 1.0));
    }
    const auto f = [&](double tt, const PlantVector& y) -> PlantVector {
      return plant.Derivative(tt, y, cmd);
    };
    x = math::Rk4Step(f, t, x, kStep);
    const PlantState now = PlantState::Unpack(x);
    worst = std::max(worst, (plant.ChaserAngularMomentum_I(now) - H0).norm() / H0.norm());
    max_h = std::max(max_h, now.h_w_C.norm());
  }
  std::printf(
      "[ measured ] chaser + wheels, time-varying wheel torque (ZOH 0.1 s), RK4 h = %.2f s, "
      "600 s: |dH_I|/|H| %.2e (peak |h_w| %.2f N m s)\n",
      kStep, worst, max_h);
  EXPECT_LT(worst, kInvariantRelTol);
}

TEST(RigidBody, ThrustThroughOffsetTorquesTheChaser) {
  // d_C × F_C is the only external torque: dH_I/dt = R_IC·(d_C × F_C), checked on the derivative.
  PlantModel model = test_support::PlantModelWithoutMisalignment();
  model.chaser.thrust_offset_C = Vector3d(2e-3, -1e-3, 3e-3);
  const Plant plant(model);
  PlantState s;
  s.q_CI = Vector4d(0.3, -0.1, 0.2, 0.9).normalized();
  s.w_CI_C = Vector3d(0.1, 0.2, -0.1);
  s.h_w_C = Vector3d(0.2, -0.1, 0.05);
  ActuatorCommand cmd;
  cmd.F_C = Vector3d(1.0, -2.0, 0.5);
  cmd.tau_w_C = Vector3d(0.01, 0.0, -0.02);
  const PlantVector dx = plant.Derivative(0.0, s.Pack(), cmd);
  // d/dt[R_IC·H_C] = R_IC·(dH_C/dt + w × H_C), with dH_C/dt = I_C·ẇ + ḣ_w.
  const Matrix3d R_IC = math::RotationFromQuaternion(s.q_CI).transpose();
  const Vector3d H_C = model.chaser.inertia_C * s.w_CI_C + s.h_w_C;
  const Vector3d dH_C = model.chaser.inertia_C * dx.segment<3>(11) + dx.segment<3>(14);
  const Vector3d dH_I = R_IC * (dH_C + s.w_CI_C.cross(H_C));
  const Vector3d expected = R_IC * model.chaser.thrust_offset_C.cross(cmd.F_C);
  EXPECT_LT((dH_I - expected).norm(), 1e-15) << dH_I.transpose() << " vs " << expected.transpose();
}

}  // namespace
}  // namespace tumbledock::dynamics
