#pragma once
/// Second opinions on the SDRE controller computed without it: the rate of its state x along the
/// truth plant alone (finite differences), an independent CARE solver, and the inverse of its
/// input → command map.
#include <Eigen/Dense>

#include "control/sdre_controller.h"
#include "core/eigen_types.h"
#include "dynamics/plant.h"

namespace tumbledock::test_support {

/// dx/dt of the controller state along the truth plant: φ(h) = x(t + h, s + h·f(t, s)) with f
/// the plant derivative under `command`; φ'(0) = ∂x/∂t + ∂x/∂s·f exactly (chain rule), computed
/// with the 8th-order central difference of step h [s] (error h⁸·φ⁽⁹⁾/630 plus round-off
/// ≈ ε·|x|/h).
Vector12d RateOfRelativeState(const control::SdreController& controller,
                              const dynamics::Plant& plant, double t,
                              const dynamics::PlantState& state,
                              const dynamics::ActuatorCommand& command, double h);

/// Stabilising solution of AᵀP + PA − P·B·R⁻¹·Bᵀ·P + Q = 0 by the Hamiltonian eigenvector
/// method (P = X·Y⁻¹ from the n eigenvectors of the eigenvalues with negative real part — n, not
/// the paper's 2n), in dynamic-size Eigen: independent of src/riccati, for tests only. NaN when
/// the Hamiltonian does not have n stable eigenvalues.
Eigen::MatrixXd ReferenceCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// The inverse of SdreController::CommandFromInput: u = [τ_w − d̂ × F_C, R_OC·F_C].
Vector6d InputOf(const control::SdreController& controller, double t,
                 const dynamics::PlantState& state, const dynamics::ActuatorCommand& command);

}  // namespace tumbledock::test_support
