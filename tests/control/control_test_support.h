#pragma once
// Shared fixtures of the control tests: the MODEL.md nominal case, random plant states, the
// rate of the controller's state x computed from the truth plant alone (finite differences
// along the plant's own derivative), and an independent CARE solver (Hamiltonian eigenvectors)
// used as a second opinion on the project's riccati module.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>

#include "control/relative_state.h"
#include "control/sdre_controller.h"
#include "core/constants.h"
#include "core/eigen_types.h"
#include "dynamics/plant.h"
#include "math/rotation.h"

namespace tumbledock::control::testing {

/// Uniform in [lo, hi) from raw 53-bit draws (the standard distributions differ between
/// standard libraries; the engine does not).
inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

inline Vector3d UniformVector(std::mt19937_64& rng, double half_width) {
  return Vector3d(Uniform(rng, -half_width, half_width), Uniform(rng, -half_width, half_width),
                  Uniform(rng, -half_width, half_width));
}

/// Uniformly distributed unit quaternion (Shoemake).
inline Vector4d RandomUnitQuaternion(std::mt19937_64& rng) {
  const double u1 = Uniform(rng, 0.0, 1.0);
  const double u2 = Uniform(rng, 0.0, 2.0 * kPi);
  const double u3 = Uniform(rng, 0.0, 2.0 * kPi);
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  return Vector4d(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3));
}

/// MODEL.md nominal case (spherical debris, 2 mm misalignment along [1,1,1]/√3, no limits).
inline dynamics::PlantModel NominalPlantModel() {
  dynamics::PlantModel m;
  m.orbit.semi_major_axis = kEarthRadius + 750.0e3;
  m.orbit.eccentricity = 0.03;
  m.orbit.inclination = 70.0 * kDegToRad;
  m.orbit.raan = 50.0 * kDegToRad;
  m.orbit.argument_of_perigee = 80.0 * kDegToRad;
  m.orbit.true_anomaly_at_epoch = 0.0;
  m.orbit.mu = kEarthMu;
  m.chaser.mass = 50.0;
  m.chaser.inertia_C = 2.2 * Matrix3d::Identity();
  m.chaser.grip_C = Vector3d(1.0, 1.0, 0.0);
  m.chaser.thrust_offset_C = 0.002 * Vector3d(1.0, 1.0, 1.0).normalized();
  m.debris.inertia_D = 1.1 * Matrix3d::Identity();
  m.debris.grip_D = Vector3d(1.0, 0.0, 1.0);
  return m;
}

/// MODEL.md initial conditions (paper Table I): D aligned with O at t = 0, q_CD = identity,
/// w_DI_D = [10, −10, 20] deg/s, chaser inertially at rest with empty wheels.
inline dynamics::PlantState NominalInitialState(const dynamics::Plant& plant) {
  dynamics::PlantState s;
  const dynamics::OrbitState orbit = plant.orbit().StateAt(0.0);
  s.q_DI = math::QuaternionFromRotation(orbit.R_OI);  // R_DI = R_OI
  s.q_CI = s.q_DI;
  s.w_DI_D = Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  s.w_CI_C = Vector3d::Zero();
  s.h_w_C = Vector3d::Zero();
  s.r_CD_O = Vector3d(50.0, 27.0, 100.0);
  s.v_CD_O = Vector3d(0.0, -2.0, 0.0);
  return s;
}

/// Random symmetric positive definite inertia with eigenvalues in [lo, hi], arbitrary axes.
inline Matrix3d RandomInertia(std::mt19937_64& rng, double lo, double hi) {
  const Matrix3d R = math::RotationFromQuaternion(RandomUnitQuaternion(rng));
  const Vector3d e(Uniform(rng, lo, hi), Uniform(rng, lo, hi), Uniform(rng, lo, hi));
  const Matrix3d I = R * e.asDiagonal() * R.transpose();
  return 0.5 * (I + I.transpose());
}

/// A random absolute plant state spanning the approach: any attitudes, rates up to 30 deg/s,
/// wheel momentum up to 1 N·m·s, 200 m and 3 m/s.
inline dynamics::PlantState RandomPlantState(std::mt19937_64& rng) {
  dynamics::PlantState s;
  s.q_DI = RandomUnitQuaternion(rng);
  s.q_CI = RandomUnitQuaternion(rng);
  s.w_DI_D = UniformVector(rng, 30.0 * kDegToRad);
  s.w_CI_C = UniformVector(rng, 30.0 * kDegToRad);
  s.h_w_C = UniformVector(rng, 0.6);
  s.r_CD_O = UniformVector(rng, 200.0);
  s.v_CD_O = UniformVector(rng, 3.0);
  return s;
}

/// dx/dt of the controller state along the truth plant: φ(h) = x(t + h, s + h·f(t, s)) with f
/// the plant derivative; φ'(0) = ∂x/∂t + ∂x/∂s·f exactly (chain rule), computed with the
/// 8th-order central difference (error h⁸·φ⁽⁹⁾/630 plus round-off ≈ ε·|x|/h).
inline Vector12d RateOfRelativeState(const SdreController& controller, const dynamics::Plant& plant,
                                     double t, const dynamics::PlantState& state,
                                     const dynamics::ActuatorCommand& command, double h) {
  const dynamics::PlantVector s = state.Pack();
  const dynamics::PlantVector f = plant.Derivative(t, s, command);
  constexpr double kCoefficients[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
  Vector12d rate = Vector12d::Zero();
  for (int j = 1; j <= 4; ++j) {
    const double dt = j * h;
    const dynamics::PlantVector sp = s + dt * f;
    const dynamics::PlantVector sm = s - dt * f;
    const Vector12d xp = controller.RelativeState(t + dt, dynamics::PlantState::Unpack(sp));
    const Vector12d xm = controller.RelativeState(t - dt, dynamics::PlantState::Unpack(sm));
    rate += kCoefficients[j - 1] * (xp - xm);
  }
  return rate / h;
}

/// Stabilising CARE solution by the Hamiltonian eigenvector method (P = X·Y⁻¹ from the n
/// eigenvectors of the eigenvalues with negative real part — n, not the paper's 2n), in
/// dynamic-size Eigen: an independent second opinion for tests, not for the hot path.
inline Eigen::MatrixXd ReferenceCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -B * R.inverse() * B.transpose(), -Q, -A.transpose();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(H);
  Eigen::MatrixXcd V(2 * n, n);
  int k = 0;
  for (int i = 0; i < 2 * n && k < n; ++i) {
    if (es.eigenvalues()(i).real() < 0.0) V.col(k++) = es.eigenvectors().col(i);
  }
  if (k != n) return Eigen::MatrixXd::Constant(n, n, std::nan(""));
  const Eigen::MatrixXcd Y = V.topRows(n);
  const Eigen::MatrixXcd X = V.bottomRows(n);
  const Eigen::MatrixXcd P = X * Y.inverse();
  const Eigen::MatrixXd Pr = P.real();
  return 0.5 * (Pr + Pr.transpose());
}

/// The command the plant sees for a controller input u = [τ', F_O] at the kinematics of state.
inline dynamics::ActuatorCommand CommandOf(const SdreController& controller, double t,
                                           const dynamics::PlantState& state, const Vector6d& u) {
  return controller.CommandFromInput(controller.Kinematics(t, state), u);
}

/// The inverse of CommandFromInput: u = [τ_w − d̂ × F_C, R_OC·F_C].
inline Vector6d InputOf(const SdreController& controller, double t,
                        const dynamics::PlantState& state,
                        const dynamics::ActuatorCommand& command) {
  const RelativeKinematics k = controller.Kinematics(t, state);
  Vector6d u;
  u.segment<3>(kInputTorque) =
      command.tau_w_C - controller.settings().assumed_thrust_offset_C.cross(command.F_C);
  u.segment<3>(kInputForce) = k.R_OC * command.F_C;
  return u;
}

}  // namespace tumbledock::control::testing
