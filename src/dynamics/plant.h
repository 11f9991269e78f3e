#pragma once
/// The coupled chaser–debris plant (the truth model the simulator integrates).
///
/// State (absolute, 23 numbers):
///   q_DI (4), w_DI_D (3)            debris attitude and rate, torque-free (Euler + quaternion)
///   q_CI (4), w_CI_C (3), h_w_C (3)  chaser attitude, rate and wheel momentum
///   r_CD_O (3), v_CD_O (3)          chaser CoM relative to debris CoM in O (rate of O components)
/// Inputs: wheel torque τ_w_C and thrust F_C, both in C (thrust is body-fixed; the controller
/// commands it in O and the simulator converts at the control instant). The thrust acts through
/// d_C (misalignment), so the chaser also feels the external torque d_C × F_C; the translational
/// acceleration is R_OC·F_C/m. Quaternions follow math/rotation.h (scalar last).
#include "core/eigen_types.h"
#include "dynamics/actuators.h"
#include "dynamics/kepler_orbit.h"

namespace tumbledock::dynamics {

inline constexpr int kPlantStateSize = 23;
using PlantVector = Eigen::Matrix<double, kPlantStateSize, 1>;

struct ChaserModel {
  double mass = 0.0;                           ///< [kg]
  Matrix3d inertia_C = Matrix3d::Zero();       ///< about CoM, in C [kg·m²]
  Vector3d grip_C = Vector3d::Zero();          ///< docking point P_C in C [m]
  Vector3d thrust_offset_C = Vector3d::Zero(); ///< misalignment d_C: thrust line offset [m]
};

struct DebrisModel {
  Matrix3d inertia_D = Matrix3d::Zero();  ///< principal inertia in D [kg·m²]
  Vector3d grip_D = Vector3d::Zero();     ///< docking point P_D in D [m]
};

struct PlantModel {
  OrbitElements orbit;
  ChaserModel chaser;
  DebrisModel debris;
  ActuatorLimits limits;
};

/// Named view of the packed state.
struct PlantState {
  Vector4d q_DI = Vector4d(0, 0, 0, 1);
  Vector3d w_DI_D = Vector3d::Zero();  ///< [rad/s]
  Vector4d q_CI = Vector4d(0, 0, 0, 1);
  Vector3d w_CI_C = Vector3d::Zero();  ///< [rad/s]
  Vector3d h_w_C = Vector3d::Zero();   ///< [N·m·s]
  Vector3d r_CD_O = Vector3d::Zero();  ///< [m]
  Vector3d v_CD_O = Vector3d::Zero();  ///< [m/s]

  PlantVector Pack() const;
  static PlantState Unpack(const PlantVector& x);
};

/// Relative position and velocity of the chaser docking point w.r.t. the debris docking point,
/// in O (rates of the O components):
///   r_pts_O = r_CD_O + R_OC·P_C − R_OD·P_D
///   v_pts_O = v_CD_O + w_CO_O × (R_OC·P_C) − w_DO_O × (R_OD·P_D),  w_XO_O = R_OX·w_XI_X − w_OI_O.
struct DockingPoints {
  Vector3d r_pts_O = Vector3d::Zero();  ///< [m]
  Vector3d v_pts_O = Vector3d::Zero();  ///< [m/s]
};

/// Relative attitude q_CD = q_CI ⊗ q_DI⁻¹ (chaser w.r.t. debris, scalar last; sign as computed,
/// not canonicalised).
Vector4d RelativeAttitude_CD(const PlantState& state);
/// Relative rate of C w.r.t. D in C: w_CD_C = w_CI_C − R_CD·w_DI_D [rad/s].
Vector3d RelativeRate_CD_C(const PlantState& state);
/// Relative rate of C w.r.t. D in D: w_CD_D = R_DC·w_CI_C − w_DI_D [rad/s] (trajectory column).
Vector3d RelativeRate_CD_D(const PlantState& state);

/// Immutable validated plant; all functions are const and reentrant.
class Plant {
 public:
  explicit Plant(const PlantModel& model);

  /// dx/dt of the packed state for the held command. The command is first clipped by
  /// ApplyCommandLimits (idempotent, so a caller that already clipped gets the same result), then
  /// the wheel torque is passed through the momentum envelope by EffectiveWheelTorque:
  ///   debris:  dq_DI/dt = ½Ξ(q_DI)·w_DI_D,  I_D·dw_DI_D/dt = −w_DI_D × I_D·w_DI_D
  ///   chaser:  dq_CI/dt = ½Ξ(q_CI)·w_CI_C,
  ///            I_C·dw_CI_C/dt = −w × (I_C·w + h_w) − τ_eff + d_C × F_C,  dh_w_C/dt = τ_eff
  ///   translation: dr_CD_O/dt = v_CD_O, dv_CD_O/dt = RelativeAcceleration_O(R_OC·F_C)
  /// with R_OC = R_OI·R(q_CI)ᵀ and the debris orbit at t from the Kepler orbit. Quaternions are
  /// not renormalised here (the integrator's caller may renormalise after a step); rotation
  /// matrices are built from q/|q| so a slightly non-unit stage quaternion does not scale forces.
  /// No heap allocation.
  PlantVector Derivative(double t, const PlantVector& x, const ActuatorCommand& command) const;

  DockingPoints DockingPointsAt(double t, const PlantState& state) const;

  /// Chaser total angular momentum (body + wheels) in I: R_IC·(I_C·w_CI_C + h_w_C) [N·m·s].
  /// Constant without thrust (any wheel torque is internal).
  Vector3d ChaserAngularMomentum_I(const PlantState& state) const;
  /// Debris angular momentum in I: R_ID·I_D·w_DI_D [N·m·s] (constant: torque-free).
  Vector3d DebrisAngularMomentum_I(const PlantState& state) const;
  /// Debris rotational kinetic energy ½·w_DI_Dᵀ·I_D·w_DI_D [J] (constant: torque-free).
  double DebrisKineticEnergy(const PlantState& state) const;
  /// Chaser body rotational kinetic energy ½·w_CI_Cᵀ·I_C·w_CI_C [J] (wheels excluded).
  double ChaserKineticEnergy(const PlantState& state) const;

  const PlantModel& model() const { return model_; }
  const KeplerOrbit& orbit() const { return orbit_; }
  const Matrix3d& chaser_inertia_inverse() const { return I_C_inv_; }
  const Matrix3d& debris_inertia_inverse() const { return I_D_inv_; }

 private:
  PlantModel model_;
  KeplerOrbit orbit_;
  Matrix3d I_C_inv_;
  Matrix3d I_D_inv_;
};

}  // namespace tumbledock::dynamics
