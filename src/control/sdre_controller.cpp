#include "control/sdre_controller.h"

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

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

}  // namespace

SdreSettings DefaultSdreSettings(const dynamics::PlantModel& believed) {
  SdreSettings s;
  s.assumed_thrust_offset_C = believed.chaser.thrust_offset_C;
  return s;
}

SdreController::SdreController(const dynamics::PlantModel& believed, const SdreSettings& settings)
    : believed_(believed), settings_(settings) {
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

Vector6d SdreController::Feedforward(const SdcModel& model) const {
  return FeedforwardInput(parameters_, model);
}

dynamics::ActuatorCommand SdreController::CommandFromInput(const RelativeKinematics& k,
                                                           const Vector6d& u) const {
  dynamics::ActuatorCommand command;
  command.F_C = k.R_OC.transpose() * u.segment<3>(kInputForce);
  command.tau_w_C =
      u.segment<3>(kInputTorque) + settings_.assumed_thrust_offset_C.cross(command.F_C);
  return command;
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

  const riccati::CareResult<12> care =
      riccati::SolveCare<12, 6>(model.A, model.B, settings_.Q, settings_.R, settings_.care);
  step.care_status = care.status;
  step.care_method = care.method;
  step.care_fell_back = care.fell_back;
  step.care_relative_residual = care.relative_residual;
  step.care_iterations = care.iterations;
  step.care_max_closed_loop_real_part = care.max_closed_loop_real_part;

  if (care.ok() && care.P.allFinite()) {
    step.gain.noalias() = R_inv_ * (model.B.transpose() * care.P);
    step.gain_valid = step.gain.allFinite();
  }
  if (!step.gain_valid) {
    step.gain.setZero();
    if (previous != nullptr && previous->gain_valid && previous->gain.allFinite()) {
      step.gain = previous->gain;
      step.gain_valid = true;
      step.gain_from_previous = true;
    }
  }

  step.u = step.u_ff;
  if (step.gain_valid) step.u.noalias() -= step.gain * model.x;
  step.command = CommandFromInput(k, step.u);
  return step;
}

}  // namespace tumbledock::control
