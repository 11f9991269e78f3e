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

/// Immutable validated plant; all functions are const and reentrant.
class Plant {
 public:
  explicit Plant(const PlantModel& model);

  /// dx/dt of the packed state for the held command (wheel torque passed through the momentum
  /// envelope by EffectiveWheelTorque).
  PlantVector Derivative(double t, const PlantVector& x, const ActuatorCommand& command) const;

  DockingPoints DockingPointsAt(double t, const PlantState& state) const;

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
