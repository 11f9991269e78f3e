#include "support/controller_oracles.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "control/relative_state.h"

namespace tumbledock::test_support {

Vector12d RateOfRelativeState(const control::SdreController& controller,
                              const dynamics::Plant& plant, double t,
                              const dynamics::PlantState& state,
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

Eigen::MatrixXd ReferenceCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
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

Vector6d InputOf(const control::SdreController& controller, double t,
                 const dynamics::PlantState& state, const dynamics::ActuatorCommand& command) {
  const control::RelativeKinematics k = controller.Kinematics(t, state);
  Vector6d u;
  u.segment<3>(control::kInputTorque) =
      command.tau_w_C - controller.settings().assumed_thrust_offset_C.cross(command.F_C);
  u.segment<3>(control::kInputForce) = k.R_OC * command.F_C;
  return u;
}

}  // namespace tumbledock::test_support
