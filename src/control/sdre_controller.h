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

/// How the wheel-torque → grip-point coupling B_ρ̇τ = R_OC·[P_C×]·I_C⁻¹ is treated when
/// coupled_input is true (docs/sdre.md, "The coupled input block").
enum class CouplingTreatment {
  /// The thrusters cancel it: the design input is v = [τ', F_O + m·B_ρ̇τ·τ'] (the net force on
  /// the grip point), whose input matrix is block-diagonal and exact; the Riccati design cannot
  /// then "translate" the grip point by spinning the chaser, an effect that the SDC model sees as
  /// sustained but that is bounded by 2|P_C| in reality. The default.
  kCancelWithThrust,
  /// B_ρ̇τ enters the Riccati design (u = [τ', F_O]); exact model, but with the paper's weights
  /// torque is ≈ 10³× cheaper than thrust for moving the grip point and the design exploits it
  /// (hundreds of newtons in the nominal case). For studies of that effect.
  kInRiccati,
};
const char* ToString(CouplingTreatment treatment);

/// The Riccati options of the SDRE loop: the defaults, except that the closed loop is proved
/// Hurwitz by the CARE's Lyapunov identity (Q ≻ 0 makes it conclusive; the exact spectral
/// abscissa only when it is not), which was 27 % of a warm solve. P, the status and so the run
/// are the same; ControlStep::care_max_closed_loop_real_part is then an upper bound.
inline riccati::CareOptions SdreCareOptions() {
  riccati::CareOptions options;
  options.closed_loop_check = riccati::ClosedLoopCheck::kLyapunovCertificate;
  return options;
}

struct SdreSettings {
  Matrix12d Q = DefaultStateWeight();
  Matrix6d R = DefaultControlWeight();    ///< diag(R̃·I3, R_F·I3) by default (sdre_weights.h)
  bool feedforward = true;               ///< cancel d(x,t) (false: pure feedback, for tests)
  bool coupled_input = true;             ///< B carries the wheel-torque → grip-point coupling
  CouplingTreatment coupling = CouplingTreatment::kCancelWithThrust;  ///< when coupled_input
  Vector3d assumed_thrust_offset_C = Vector3d::Zero();  ///< d̂_C the controller compensates [m]
  /// Zero-order-hold period T the command will be held for [s] (the runner's control period).
  /// When > 0 the feedforward is evaluated at the middle of the hold, t + T/2, on the state
  /// predicted by the believed plant (one RK4 step with this step's command), and F_O is turned
  /// into the body-fixed F_C with the attitude predicted there: the terms it cancels rotate with
  /// the debris (≈ 0.43 rad/s nominal), and holding their value at t would leave an O(T) lag
  /// (docs/sdre.md, "Zero-order hold"). 0: everything at t.
  double hold_period = 0.1;
  /// Start the Riccati solve from the previous step's P when Compute is given one (docs/sdre.md,
  /// "Warm start"): the same stabilising P to rounding, at a fraction of the cost.
  bool warm_start = true;
  /// Scale the command into the wheel-torque and thrust limits of the believed plant by priority
  /// (control/command_limits.h). false: the command ignores the limits and the actuators clip it
  /// per axis (the runner does), which turns its direction.
  bool scale_into_limits = true;
  riccati::CareOptions care = SdreCareOptions();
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
  double care_max_closed_loop_real_part = 0.0;  ///< max Re λ(A − B·K) of this solve [1/s],
                                                ///< or an upper bound of it (next flag)
  bool care_max_closed_loop_real_part_is_bound = false;  ///< see riccati::CareResult
  Vector6d u = Vector6d::Zero();      ///< [τ' (N·m, C), F_O (N, O)] actually commanded
  Vector6d u_ff = Vector6d::Zero();   ///< its feedforward part (zero without feedforward),
                                      ///< at t + T/2 when hold_period > 0
  /// K = R⁻¹·B_dᵀ·P of the design input matrix B_d used for the feedback: u = u_ff − T·K·x,
  /// with T = I except under kCancelWithThrust, where B_d has B_ρ̇τ = 0 and T adds
  /// −m·B_ρ̇τ·τ' to F_O. This step's when the solve succeeded, else the previous step's (see
  /// Compute); zero when gain_valid is false (feedforward only).
  Matrix6x12d gain = Matrix6x12d::Zero();
  bool gain_valid = false;
  bool gain_from_previous = false;    ///< the solve failed and the previous gain was reused
  /// This step's Riccati solution when the solve succeeded (P_valid), and its change from the
  /// previous step's when that one succeeded too (P_change_valid): the next step's warm start
  /// is P + P_change, a linear extrapolation (P changes smoothly along a run: the guess' error
  /// drops from ≈ 2e-3 to ≈ 6e-5 of ‖P‖ in the nominal case, one warm-start step less).
  Matrix12d P = Matrix12d::Zero();
  Matrix12d P_change = Matrix12d::Zero();
  bool P_valid = false;
  bool P_change_valid = false;
  bool care_warm_start_rejected = false;  ///< a warm start was tried and did not converge
  bool input_non_finite = false;      ///< x or u_ff was not finite: the command is zero
  /// The SDRE command before the controller scaled it into the actuator limits it knows
  /// (τ_w_C, F_C); equal to `command` when no limit binds.
  dynamics::ActuatorCommand demanded_command;
  bool wheel_torque_limited = false;  ///< the controller scaled τ_w_C into its per-wheel limit
  bool thrust_limited = false;        ///< the controller scaled F_C into its per-axis limit
};

class SdreController {
 public:
  /// `believed` is the plant model the controller designs with (may differ from the truth);
  /// its thrust offset is replaced by settings.assumed_thrust_offset_C (the controller's one
  /// belief about the misalignment). Throws ConfigError when R is not symmetric positive
  /// definite, Q not symmetric, or hold_period negative.
  SdreController(const dynamics::PlantModel& believed, const SdreSettings& settings);

  /// The 12-state of the controller from the absolute plant state at time t.
  Vector12d RelativeState(double t, const dynamics::PlantState& state) const;

  /// All frame quantities at t (the O frame of the believed orbit).
  RelativeKinematics Kinematics(double t, const dynamics::PlantState& state) const;

  /// A(x,t), B(x,t), d(x,t) at the plant state (documented in docs/sdre.md).
  SdcModel Factorise(double t, const dynamics::PlantState& state) const;

  /// The believed plant state at t + dt under a held command (one RK4 step, quaternions
  /// renormalised): the controller's prediction over the hold.
  dynamics::PlantState Predict(double t, const dynamics::PlantState& state,
                               const dynamics::ActuatorCommand& command, double dt) const;

  /// The feedforward u_ff (B·u_ff = −d) of a model from Factorise.
  Vector6d Feedforward(const SdcModel& model) const;

  /// The input matrix the Riccati design uses: model.B, with B_ρ̇τ removed under
  /// kCancelWithThrust (and already absent without coupled_input).
  Matrix12x6d DesignInputMatrix(const SdcModel& model) const;

  /// Physical input of a design input: T·v (see ControlStep::gain).
  Vector6d PhysicalInput(const SdcModel& model, const Vector6d& v) const;

  /// One control step. A failed Riccati solve is reported in the result; the command is then
  /// the feedforward alone (or zero without feedforward), never NaN.
  ControlStep Compute(double t, const dynamics::PlantState& state) const;

  /// As above, with the previous step of the same run: its P (when valid) starts the Riccati
  /// solve if settings().warm_start; when the solve fails and `previous` carries a valid gain
  /// (previous->gain_valid), that gain is reused (gain_from_previous = true) instead of dropping
  /// the feedback.
  ControlStep Compute(double t, const dynamics::PlantState& state,
                      const ControlStep* previous) const;

  /// The actuator command of an input u = [τ', F_O] at the kinematics k:
  /// F_C = R_CO·F_O, τ_w_C = τ' + d̂_C × F_C.
  dynamics::ActuatorCommand CommandFromInput(const RelativeKinematics& k, const Vector6d& u) const;

  const SdreSettings& settings() const { return settings_; }
  const SdcParameters& parameters() const { return parameters_; }
  const dynamics::Plant& believed() const { return believed_; }

 private:
  /// The feedback of one step: the design input v = −K·x, its physical input T·v, and the part of
  /// T·v that cancels the attitude feedback's push on the grip point (zero force part otherwise).
  struct FeedbackInput {
    Vector6d design;
    Vector6d physical;
    Vector6d coupling;
  };
  /// u = u_ff + T·v and its actuator command at k; scaled into the believed limits by priority
  /// when they bind and settings_.scale_into_limits (control/command_limits.h).
  void SetCommand(const RelativeKinematics& k, const FeedbackInput& feedback,
                  ControlStep* step) const;

  dynamics::Plant believed_;
  SdreSettings settings_;
  Matrix6d R_inv_;
  SdcParameters parameters_;
};

}  // namespace tumbledock::control
