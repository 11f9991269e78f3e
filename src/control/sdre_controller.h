#pragma once
/// The coupled SDRE controller (paper Section III; derivation in docs/sdre.md).
///
/// Controller state (12): x = [q_v(q_CD) (3), w_CD_C (3), r_pts_O (3), v_pts_O (3)],
/// q_CD the chaser attitude w.r.t. the debris with its sign chosen so that q4 ≥ 0,
/// w_CD_C = w_CI_C − R_CD·w_DI_D. Control (6): u = [τ'_C (3), F_O (3)].
/// Model: dx/dt = A(x,t)·x + B(x,t)·u + d(x,t), where d collects the terms that do not vanish
/// at x = 0 (the grip point keeps moving with the debris); the blocks are listed in
/// control/sdc_factorisation.h. The command is
///   u = u_ff(x,t) − R⁻¹·Bᵀ·P·x,  with B·u_ff = −d (feedforward),
/// P solving the CARE of (A(x,t), B(x,t), Q, R) at every control step. The realised wheel
/// torque adds the compensation of the misalignment torque the controller believes in:
///   τ_w_C = τ' + d̂_C × F_C,  F_C = R_CO·F_O.
/// The controller is immutable and reentrant (one instance may serve many threads); what a
/// caller wants carried from step to step (the last good gain) travels in ControlStep.
/// Factorise and Compute allocate nothing but what the Riccati solver allocates.
#include "control/relative_state.h"
#include "control/sdc_factorisation.h"
#include "control/sdre_weights.h"
#include "core/eigen_types.h"
#include "dynamics/actuators.h"
#include "dynamics/plant.h"
#include "riccati/care.h"

namespace tumbledock::control {

struct SdreSettings {
  Matrix12d Q = DefaultStateWeight();
  Matrix6d R = DefaultControlWeight();    ///< diag(R̃·I3, R_F·I3) by default (sdre_weights.h)
  bool feedforward = true;               ///< cancel d(x,t) (false: pure feedback, for tests)
  bool coupled_input = true;             ///< B carries the wheel-torque → grip-point coupling
  Vector3d assumed_thrust_offset_C = Vector3d::Zero();  ///< d̂_C the controller compensates [m]
  riccati::CareOptions care;
};

/// Default settings for a believed plant: default weights, d̂ = the model's misalignment
/// (MODEL.md: "by default the true value").
SdreSettings DefaultSdreSettings(const dynamics::PlantModel& believed);

struct ControlStep {
  dynamics::ActuatorCommand command;  ///< τ_w_C and F_C, before actuator limits
  Vector12d x = Vector12d::Zero();
  riccati::CareStatus care_status = riccati::CareStatus::kSuccess;
  riccati::CareMethod care_method = riccati::CareMethod::kSchur;
  bool care_fell_back = false;
  double care_relative_residual = 0.0;
  int care_iterations = 0;
  double care_max_closed_loop_real_part = 0.0;  ///< max Re λ(A − B·K) of this solve [1/s]
  Vector6d u = Vector6d::Zero();      ///< [τ' (N·m, C), F_O (N, O)] actually commanded
  Vector6d u_ff = Vector6d::Zero();   ///< its feedforward part (zero without feedforward)
  /// K = R⁻¹·Bᵀ·P used for the feedback −K·x: this step's when the solve succeeded, else the
  /// previous step's (see Compute); zero when gain_valid is false (feedforward only).
  Matrix6x12d gain = Matrix6x12d::Zero();
  bool gain_valid = false;
  bool gain_from_previous = false;    ///< the solve failed and the previous gain was reused
  bool input_non_finite = false;      ///< x or u_ff was not finite: the command is zero
};

class SdreController {
 public:
  /// `believed` is the plant model the controller designs with (may differ from the truth).
  /// Throws ConfigError when R is not symmetric positive definite or Q not symmetric.
  SdreController(const dynamics::PlantModel& believed, const SdreSettings& settings);

  /// The 12-state of the controller from the absolute plant state at time t.
  Vector12d RelativeState(double t, const dynamics::PlantState& state) const;

  /// All frame quantities at t (the O frame of the believed orbit).
  RelativeKinematics Kinematics(double t, const dynamics::PlantState& state) const;

  /// A(x,t), B(x,t), d(x,t) at the plant state (documented in docs/sdre.md).
  SdcModel Factorise(double t, const dynamics::PlantState& state) const;

  /// The feedforward u_ff (B·u_ff = −d) of a model from Factorise.
  Vector6d Feedforward(const SdcModel& model) const;

  /// One control step. A failed Riccati solve is reported in the result; the command is then
  /// the feedforward alone (or zero without feedforward), never NaN.
  ControlStep Compute(double t, const dynamics::PlantState& state) const;

  /// As above; when the solve fails and `previous` carries a valid gain (previous->gain_valid),
  /// that gain is reused (gain_from_previous = true) instead of dropping the feedback.
  ControlStep Compute(double t, const dynamics::PlantState& state,
                      const ControlStep* previous) const;

  /// The actuator command of an input u = [τ', F_O] at the kinematics k:
  /// F_C = R_CO·F_O, τ_w_C = τ' + d̂_C × F_C.
  dynamics::ActuatorCommand CommandFromInput(const RelativeKinematics& k, const Vector6d& u) const;

  const SdreSettings& settings() const { return settings_; }
  const SdcParameters& parameters() const { return parameters_; }
  const dynamics::Plant& believed() const { return believed_; }

 private:
  dynamics::Plant believed_;
  SdreSettings settings_;
  Matrix6d R_inv_;
  SdcParameters parameters_;
};

}  // namespace tumbledock::control
