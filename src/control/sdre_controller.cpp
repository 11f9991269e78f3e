#include "control/sdre_controller.h"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "control/command_limits.h"
#include "core/error.h"
#include "math/rk4.h"

namespace tumbledock::control {
namespace {

// Weights come from studies; a relative asymmetry above this is an input error, not round-off.
constexpr double kSymmetryTolerance = 1e-12;

void CheckWeights(const SdreSettings& settings) {
  std::vector<ConfigIssue> issues;
  const double q_asym = (settings.Q - settings.Q.transpose()).norm();
  if (!settings.Q.allFinite() || q_asym > kSymmetryTolerance * settings.Q.norm()) {
    issues.push_back({"", "", "SDRE state weight Q must be finite and symmetric (|Q − Qᵀ| = " +
                                  std::to_string(q_asym) + ")"});
  }
  const double r_asym = (settings.R - settings.R.transpose()).norm();
  const Eigen::LLT<Matrix6d> llt(settings.R);
  if (!settings.R.allFinite() || r_asym > kSymmetryTolerance * settings.R.norm() ||
      llt.info() != Eigen::Success) {
    std::ostringstream os;
    os << "SDRE control weight R must be symmetric positive definite; diagonal = ["
       << settings.R.diagonal().transpose() << "]";
    issues.push_back({"", "", os.str()});
  }
  if (!(settings.hold_period >= 0.0) || !std::isfinite(settings.hold_period)) {
    issues.push_back({"", "", "SDRE hold_period must be finite and ≥ 0 s, got " +
                                  std::to_string(settings.hold_period)});
  }
  if (!settings.assumed_thrust_offset_C.allFinite()) {
    issues.push_back({"", "", "assumed thrust offset d̂_C must be finite"});
  }
  if (!issues.empty()) throw ConfigError(std::move(issues));
}

SdcParameters MakeParameters(const dynamics::Plant& plant, bool coupled_input) {
  const dynamics::PlantModel& model = plant.model();
  SdcParameters p;
  p.mass = model.chaser.mass;
  p.I_C = model.chaser.inertia_C;
  p.I_C_inv = plant.chaser_inertia_inverse();
  p.I_D = model.debris.inertia_D;
  p.I_D_inv = plant.debris_inertia_inverse();
  p.grip_C = model.chaser.grip_C;
  p.grip_D = model.debris.grip_D;
  p.mu = model.orbit.mu;
  p.coupled_input = coupled_input;
  return p;
}

// The design input with its force part zeroed: what the attitude feedback alone asks.
Vector6d WithoutForce(Vector6d v) {
  v.segment<3>(kInputForce).setZero();
  return v;
}

// The believed plant carries the misalignment the controller assumes (used by Predict).
dynamics::PlantModel WithAssumedOffset(dynamics::PlantModel model, const SdreSettings& settings) {
  model.chaser.thrust_offset_C = settings.assumed_thrust_offset_C;
  return model;
}

}  // namespace

const char* ToString(CouplingTreatment treatment) {
  switch (treatment) {
    case CouplingTreatment::kCancelWithThrust:
      return "cancel_with_thrust";
    case CouplingTreatment::kInRiccati:
      return "in_riccati";
  }
  return "unknown";
}

SdreSettings DefaultSdreSettings(const dynamics::PlantModel& believed) {
  SdreSettings s;
  s.assumed_thrust_offset_C = believed.chaser.thrust_offset_C;
  return s;
}

SdreController::SdreController(const dynamics::PlantModel& believed, const SdreSettings& settings)
    : believed_(WithAssumedOffset(believed, settings)), settings_(settings) {
  CheckWeights(settings_);
  R_inv_ = settings_.R.llt().solve(Matrix6d::Identity());
  R_inv_ = 0.5 * (R_inv_ + R_inv_.transpose()).eval();
  parameters_ = MakeParameters(believed_, settings_.coupled_input);
}

RelativeKinematics SdreController::Kinematics(double t, const dynamics::PlantState& state) const {
  return ComputeRelativeKinematics(believed_.orbit().StateAt(t), state, parameters_.grip_C,
                                   parameters_.grip_D);
}

Vector12d SdreController::RelativeState(double t, const dynamics::PlantState& state) const {
  return PackRelativeState(Kinematics(t, state));
}

SdcModel SdreController::Factorise(double t, const dynamics::PlantState& state) const {
  return FactoriseSdc(parameters_, Kinematics(t, state), state.h_w_C);
}

Matrix12x6d SdreController::DesignInputMatrix(const SdcModel& model) const {
  Matrix12x6d B = model.B;
  if (settings_.coupling == CouplingTreatment::kCancelWithThrust) {
    B.block<3, 3>(kStateV, kInputTorque).setZero();
  }
  return B;
}

Vector6d SdreController::PhysicalInput(const SdcModel& model, const Vector6d& v) const {
  Vector6d u = v;
  if (settings_.coupling == CouplingTreatment::kCancelWithThrust) {
    // B·T·v = B_d·v: the thrust takes over the grip-point acceleration the torque causes.
    u.segment<3>(kInputForce).noalias() -=
        parameters_.mass * (model.B.block<3, 3>(kStateV, kInputTorque) *
                            v.segment<3>(kInputTorque));
  }
  return u;
}

dynamics::PlantState SdreController::Predict(double t, const dynamics::PlantState& state,
                                             const dynamics::ActuatorCommand& command,
                                             double dt) const {
  const auto f = [&](double tt, const dynamics::PlantVector& xx) {
    return believed_.Derivative(tt, xx, command);
  };
  dynamics::PlantState out =
      dynamics::PlantState::Unpack(math::Rk4Step(f, t, state.Pack(), dt));
  out.q_DI.normalize();
  out.q_CI.normalize();
  return out;
}

Vector6d SdreController::Feedforward(const SdcModel& model) const {
  return FeedforwardInput(parameters_, model);
}

dynamics::ActuatorCommand SdreController::CommandFromInput(const RelativeKinematics& k,
                                                           const Vector6d& u) const {
  return RealiseInput(u.segment<3>(kInputTorque), u.segment<3>(kInputForce), k.R_OC,
                      settings_.assumed_thrust_offset_C);
}

void SdreController::SetCommand(const RelativeKinematics& k, const FeedbackInput& feedback,
                               ControlStep* step) const {
  step->u = step->u_ff + feedback.physical;
  step->command = CommandFromInput(k, step->u);
  step->demanded_command = step->command;
  step->wheel_torque_limited = false;
  step->thrust_limited = false;
  const dynamics::ActuatorLimits& limits = believed_.model().limits;
  if (!settings_.scale_into_limits || !HasCommandLimits(limits)) return;
  step->wheel_torque_limited =
      limits.wheel_torque && step->command.tau_w_C.cwiseAbs().maxCoeff() > *limits.wheel_torque;
  step->thrust_limited =
      limits.thrust_per_axis && step->command.F_C.cwiseAbs().maxCoeff() > *limits.thrust_per_axis;
  if (!step->wheel_torque_limited && !step->thrust_limited) return;
  CommandParts parts;
  parts.u_ff = step->u_ff;
  parts.tau_feedback_C = feedback.design.segment<3>(kInputTorque);
  parts.F_coupling_O = feedback.coupling.segment<3>(kInputForce);
  parts.F_feedback_O = feedback.design.segment<3>(kInputForce);
  step->u = ScaleIntoLimits(parts, k.R_OC, settings_.assumed_thrust_offset_C, limits).u;
  step->command = CommandFromInput(k, step->u);
}

ControlStep SdreController::Compute(double t, const dynamics::PlantState& state) const {
  return Compute(t, state, nullptr);
}

ControlStep SdreController::Compute(double t, const dynamics::PlantState& state,
                                    const ControlStep* previous) const {
  ControlStep step;
  const RelativeKinematics k = Kinematics(t, state);
  const SdcModel model = FactoriseSdc(parameters_, k, state.h_w_C);
  step.x = model.x;
  if (settings_.feedforward) step.u_ff = FeedforwardInput(parameters_, model);

  if (!model.x.allFinite() || !step.u_ff.allFinite() || !model.A.allFinite() ||
      !model.B.allFinite()) {
    // A non-finite plant state is the caller's divergence to report; never pass NaN on.
    step.input_non_finite = true;
    step.care_status = riccati::CareStatus::kInvalidInput;
    step.u_ff.setZero();
    step.command = dynamics::ActuatorCommand{};
    return step;
  }

  const Matrix12x6d B_design = DesignInputMatrix(model);
  const bool warm = settings_.warm_start && previous != nullptr && previous->P_valid;
  Matrix12d P_guess;
  if (warm) {
    P_guess = previous->P;
    if (previous->P_change_valid) P_guess += previous->P_change;
  }
  const riccati::CareResult<12> care = riccati::SolveCare<12, 6>(
      model.A, B_design, settings_.Q, settings_.R, settings_.care, warm ? &P_guess : nullptr);
  step.care_status = care.status;
  step.care_warm_start_rejected = care.warm_start_rejected;
  step.care_method = care.method;
  step.care_fell_back = care.fell_back;
  step.care_relative_residual = care.relative_residual;
  step.care_iterations = care.iterations;
  step.care_max_closed_loop_real_part = care.max_closed_loop_real_part;
  step.care_max_closed_loop_real_part_is_bound = care.max_closed_loop_real_part_is_bound;

  if (care.ok() && care.P.allFinite()) {
    // Coefficient-based products (each entry summed in k order, as GEMM's kernel does): Eigen's
    // GEMM path packs its operands, which cost more than these 6×12 products (3 % of a run).
    Matrix6x12d BtP;
    BtP.noalias() = B_design.transpose().lazyProduct(care.P);
    step.gain.noalias() = R_inv_.lazyProduct(BtP);
    step.gain_valid = step.gain.allFinite();
    step.P = care.P;
    step.P_valid = true;
    if (previous != nullptr && previous->P_valid) {
      step.P_change = care.P - previous->P;
      step.P_change_valid = true;
    }
  }
  if (!step.gain_valid) {
    step.gain.setZero();
    if (previous != nullptr && previous->gain_valid && previous->gain.allFinite()) {
      step.gain = previous->gain;
      step.gain_valid = true;
      step.gain_from_previous = true;
    }
  }

  Vector6d v_fb = Vector6d::Zero();
  if (step.gain_valid) v_fb = -(step.gain * model.x);
  const FeedbackInput feedback{v_fb, PhysicalInput(model, v_fb),
                               PhysicalInput(model, WithoutForce(v_fb)) - WithoutForce(v_fb)};
  SetCommand(k, feedback, &step);

  if (settings_.feedforward && settings_.hold_period > 0.0) {
    // Hold-aware feedforward: the exogenous terms at the middle of the hold, on the state the
    // believed plant reaches under this command; the feedback part stays that of x(t).
    const double half = 0.5 * settings_.hold_period;
    const dynamics::PlantState mid = Predict(t, state, step.command, half);
    const RelativeKinematics k_mid = Kinematics(t + half, mid);
    const SdcModel model_mid = FactoriseSdc(parameters_, k_mid, mid.h_w_C);
    const Vector6d u_ff_mid = FeedforwardInput(parameters_, model_mid);
    if (u_ff_mid.allFinite() && k_mid.R_OC.allFinite()) {
      step.u_ff = u_ff_mid;
      SetCommand(k_mid, feedback, &step);
    }
  }
  return step;
}

}  // namespace tumbledock::control
