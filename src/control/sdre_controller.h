#pragma once
/// The coupled SDRE controller (paper Section III; derivation in docs/sdre.md).
///
/// Controller state (12): x = [q_v(q_CD) (3), w_CD_C (3), r_pts_O (3), v_pts_O (3)],
/// q_CD the chaser attitude w.r.t. the debris with its sign chosen so that q4 ≥ 0,
/// w_CD_C = w_CI_C − R_CD·w_DI_D. Control (6): u = [τ'_C (3), F_O (3)].
/// Model: dx/dt = A(x,t)·x + B(x,t)·u + d(x,t), where d collects the terms that do not vanish
/// at x = 0 (the grip point keeps moving with the debris); the command is
///   u = u_ff(x,t) − R⁻¹·Bᵀ·P·x,  with B·u_ff = −d (feedforward),
/// P solving the CARE of (A(x,t), B(x,t), Q, R) at every control step. The realised wheel
/// torque adds the compensation of the misalignment torque the controller believes in:
///   τ_w_C = τ' + d̂_C × F_C,  F_C = R_CO·F_O.
#include "core/eigen_types.h"
#include "dynamics/actuators.h"
#include "dynamics/plant.h"
#include "riccati/care.h"

namespace tumbledock::control {

struct SdreSettings {
  Matrix12d Q = Matrix12d::Identity();
  Matrix6d R = Matrix6d::Identity();
  bool feedforward = true;               ///< cancel d(x,t) (false: pure feedback, for tests)
  bool coupled_input = true;             ///< B carries the wheel-torque → grip-point coupling
  Vector3d assumed_thrust_offset_C = Vector3d::Zero();  ///< d̂_C the controller compensates [m]
  riccati::CareOptions care;
};

/// The 12-state SDC model at one state: the controller's view of the dynamics.
struct SdcModel {
  Matrix12d A = Matrix12d::Zero();
  Matrix12x6d B = Matrix12x6d::Zero();
  Vector12d d = Vector12d::Zero();  ///< exogenous drift, not factorised
  Vector12d x = Vector12d::Zero();
};

struct ControlStep {
  dynamics::ActuatorCommand command;  ///< τ_w_C and F_C, before actuator limits
  Vector12d x = Vector12d::Zero();
  riccati::CareStatus care_status = riccati::CareStatus::kSuccess;
  riccati::CareMethod care_method = riccati::CareMethod::kSchur;
  bool care_fell_back = false;
  double care_relative_residual = 0.0;
  int care_iterations = 0;
};

class SdreController {
 public:
  /// `believed` is the plant model the controller designs with (may differ from the truth).
  SdreController(const dynamics::PlantModel& believed, const SdreSettings& settings);

  /// The 12-state of the controller from the absolute plant state at time t.
  Vector12d RelativeState(double t, const dynamics::PlantState& state) const;

  /// A(x,t), B(x,t), d(x,t) at the plant state (documented in docs/sdre.md).
  SdcModel Factorise(double t, const dynamics::PlantState& state) const;

  /// One control step. A failed Riccati solve is reported in the result; the command is then
  /// the feedforward alone (or zero without feedforward), never NaN.
  ControlStep Compute(double t, const dynamics::PlantState& state) const;

  const SdreSettings& settings() const { return settings_; }

 private:
  dynamics::Plant believed_;
  SdreSettings settings_;
  Matrix6d R_inv_;
};

}  // namespace tumbledock::control
