#include "dynamics/plant.h"

#include <string>

#include "core/error.h"
#include "dynamics/relative_translation.h"
#include "dynamics/rigid_body.h"
#include "math/rotation.h"

namespace tumbledock::dynamics {
namespace {

// Offsets of the blocks in the packed state (order fixed by plant.h).
constexpr int kQDI = 0;
constexpr int kWDI = 4;
constexpr int kQCI = 7;
constexpr int kWCI = 11;
constexpr int kHW = 14;
constexpr int kR = 17;
constexpr int kV = 20;

// R(q/|q|): the attitude matrix of a stage quaternion that may be slightly off unit norm.
Matrix3d Attitude(const Vector4d& q) { return math::RotationFromQuaternion(q.normalized()); }

void CheckInertia(const Matrix3d& I, const char* which) {
  const double asym = (I - I.transpose()).norm();
  TUMBLEDOCK_CHECK(asym <= 1e-12 * I.norm(),
                   std::string(which) + " inertia not symmetric, |I − Iᵀ| = " +
                       std::to_string(asym));
  const Eigen::LLT<Matrix3d> llt(I);
  TUMBLEDOCK_CHECK(llt.info() == Eigen::Success,
                   std::string(which) + " inertia not positive definite");
}

}  // namespace

PlantVector PlantState::Pack() const {
  PlantVector x;
  x.segment<4>(kQDI) = q_DI;
  x.segment<3>(kWDI) = w_DI_D;
  x.segment<4>(kQCI) = q_CI;
  x.segment<3>(kWCI) = w_CI_C;
  x.segment<3>(kHW) = h_w_C;
  x.segment<3>(kR) = r_CD_O;
  x.segment<3>(kV) = v_CD_O;
  return x;
}

PlantState PlantState::Unpack(const PlantVector& x) {
  PlantState s;
  s.q_DI = x.segment<4>(kQDI);
  s.w_DI_D = x.segment<3>(kWDI);
  s.q_CI = x.segment<4>(kQCI);
  s.w_CI_C = x.segment<3>(kWCI);
  s.h_w_C = x.segment<3>(kHW);
  s.r_CD_O = x.segment<3>(kR);
  s.v_CD_O = x.segment<3>(kV);
  return s;
}

Vector4d RelativeAttitude_CD(const PlantState& state) {
  return math::QuaternionMultiply(state.q_CI, math::QuaternionInverse(state.q_DI));
}

Vector3d RelativeRate_CD_C(const PlantState& state) {
  const Matrix3d R_CD = Attitude(state.q_CI) * Attitude(state.q_DI).transpose();
  return state.w_CI_C - R_CD * state.w_DI_D;
}

Vector3d RelativeRate_CD_D(const PlantState& state) {
  const Matrix3d R_DC = Attitude(state.q_DI) * Attitude(state.q_CI).transpose();
  return R_DC * state.w_CI_C - state.w_DI_D;
}

Plant::Plant(const PlantModel& model) : model_(model), orbit_(model.orbit) {
  TUMBLEDOCK_CHECK(model.chaser.mass > 0.0,
                   "chaser mass = " + std::to_string(model.chaser.mass));
  CheckInertia(model.chaser.inertia_C, "chaser");
  CheckInertia(model.debris.inertia_D, "debris");
  I_C_inv_ = model.chaser.inertia_C.inverse();
  I_D_inv_ = model.debris.inertia_D.inverse();
}

PlantVector Plant::Derivative(double t, const PlantVector& x,
                              const ActuatorCommand& command) const {
  const ActuatorCommand cmd = ApplyCommandLimits(command, model_.limits);
  const Vector4d q_DI = x.segment<4>(kQDI);
  const Vector3d w_DI_D = x.segment<3>(kWDI);
  const Vector4d q_CI = x.segment<4>(kQCI);
  const Vector3d w_CI_C = x.segment<3>(kWCI);
  const Vector3d h_w_C = x.segment<3>(kHW);
  const Vector3d r_CD_O = x.segment<3>(kR);
  const Vector3d v_CD_O = x.segment<3>(kV);
  const Vector3d zero = Vector3d::Zero();

  PlantVector dx;
  // Debris: torque-free rigid body (paper eqs. 9, 10, 12 with N_D = T_D = 0; kinematics eq. 4).
  dx.segment<4>(kQDI) = math::QuaternionRate(q_DI, w_DI_D);
  dx.segment<3>(kWDI) = BodyRateDerivative(model_.debris.inertia_D, I_D_inv_, w_DI_D, zero, zero,
                                           zero);

  // Chaser with wheels (eqs. 8, 10, 11): the motors' torque on the wheels τ_eff reacts on the
  // body; the misaligned thrust adds the external torque d_C × F_C.
  const Vector3d tau_eff = EffectiveWheelTorque(h_w_C, cmd.tau_w_C, model_.limits);
  const Vector3d torque_C = model_.chaser.thrust_offset_C.cross(cmd.F_C);
  dx.segment<4>(kQCI) = math::QuaternionRate(q_CI, w_CI_C);
  dx.segment<3>(kWCI) = BodyRateDerivative(model_.chaser.inertia_C, I_C_inv_, w_CI_C, h_w_C,
                                           tau_eff, torque_C);
  dx.segment<3>(kHW) = tau_eff;

  // Relative translation in O (full nonlinear two-body difference).
  const OrbitState orbit = orbit_.StateAt(t);
  const Matrix3d R_OC = orbit.R_OI * Attitude(q_CI).transpose();
  const Vector3d force_O = R_OC * cmd.F_C;
  dx.segment<3>(kR) = v_CD_O;
  dx.segment<3>(kV) = RelativeAcceleration_O(orbit, r_CD_O, v_CD_O, force_O, model_.chaser.mass,
                                             model_.orbit.mu);
  return dx;
}

DockingPoints Plant::DockingPointsAt(double t, const PlantState& state) const {
  const OrbitState orbit = orbit_.StateAt(t);
  const Matrix3d R_OC = orbit.R_OI * Attitude(state.q_CI).transpose();
  const Matrix3d R_OD = orbit.R_OI * Attitude(state.q_DI).transpose();
  const Vector3d w_OI_O = orbit.w_OI_O();
  const Vector3d w_CO_O = R_OC * state.w_CI_C - w_OI_O;
  const Vector3d w_DO_O = R_OD * state.w_DI_D - w_OI_O;
  const Vector3d p_C_O = R_OC * model_.chaser.grip_C;
  const Vector3d p_D_O = R_OD * model_.debris.grip_D;
  DockingPoints out;
  out.r_pts_O = state.r_CD_O + p_C_O - p_D_O;
  out.v_pts_O = state.v_CD_O + w_CO_O.cross(p_C_O) - w_DO_O.cross(p_D_O);
  return out;
}

Vector3d Plant::ChaserAngularMomentum_I(const PlantState& state) const {
  const Vector3d H_C = model_.chaser.inertia_C * state.w_CI_C + state.h_w_C;
  return Attitude(state.q_CI).transpose() * H_C;
}

Vector3d Plant::DebrisAngularMomentum_I(const PlantState& state) const {
  const Vector3d H_D = model_.debris.inertia_D * state.w_DI_D;
  return Attitude(state.q_DI).transpose() * H_D;
}

double Plant::DebrisKineticEnergy(const PlantState& state) const {
  return 0.5 * state.w_DI_D.dot(model_.debris.inertia_D * state.w_DI_D);
}

double Plant::ChaserKineticEnergy(const PlantState& state) const {
  return 0.5 * state.w_CI_C.dot(model_.chaser.inertia_C * state.w_CI_C);
}

}  // namespace tumbledock::dynamics
