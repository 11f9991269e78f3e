#pragma once
/// The controller's relative kinematics: from the absolute plant state (dynamics/plant.h) to the
/// 12-state x = [q_v(q_CD), w_CD_C, r_pts_O, v_pts_O] and every frame quantity the SDC
/// factorisation needs (derivation in docs/sdre.md, "Relative state").
///
/// Conventions (MODEL.md, math/rotation.h): quaternions scalar last, R_XY maps Y components to
/// X components, dq_XY/dt = ½·Ξ(q_XY)·w_XY_X, and dR_XY/dt = −[w_XY_X×]·R_XY.
///   R_OC = R_OI·R(q_CI)ᵀ,  R_OD = R_OI·R(q_DI)ᵀ,  R_CD = R(q_CI)·R(q_DI)ᵀ,
///   q_CD = q_CI ⊗ q_DI⁻¹ with its sign chosen so that q4 ≥ 0,
///   w_CD_C = w_CI_C − R_CD·w_DI_D,
///   p_C_O = R_OC·P_C,  p_D_O = R_OD·P_D  (grip points relative to their centres of mass, in O),
///   w_CO_O = R_OC·w_CI_C − Ω,  w_DO_O = R_OD·w_DI_D − Ω  (Ω = w_OI_O),
///   ṗ_C_O = w_CO_O × p_C_O,  ṗ_D_O = w_DO_O × p_D_O  (rates of the O components),
///   r_pts_O = r_CD_O + p_C_O − p_D_O,  v_pts_O = v_CD_O + ṗ_C_O − ṗ_D_O.
/// Stage quaternions that are slightly off unit norm are normalised first (as the plant does).
/// Fixed-size Eigen only: no heap allocation.
#include "core/eigen_types.h"
#include "dynamics/kepler_orbit.h"
#include "dynamics/plant.h"

namespace tumbledock::control {

/// Offsets of the blocks of the 12-state x.
inline constexpr int kStateQ = 0;      ///< q_v of q_CD [-]
inline constexpr int kStateW = 3;      ///< w_CD_C [rad/s]
inline constexpr int kStateR = 6;      ///< r_pts_O [m]
inline constexpr int kStateV = 9;      ///< v_pts_O [m/s]
/// Offsets of the blocks of the 6-input u = [τ'_C, F_O].
inline constexpr int kInputTorque = 0;  ///< τ' [N·m], in C
inline constexpr int kInputForce = 3;   ///< F_O [N], in O

/// Every frame quantity of one instant (names per MODEL.md; units SI).
struct RelativeKinematics {
  dynamics::OrbitState orbit;          ///< debris orbit and O frame at t
  Matrix3d R_OC = Matrix3d::Identity();
  Matrix3d R_OD = Matrix3d::Identity();
  Matrix3d R_CD = Matrix3d::Identity();
  Vector4d q_CD = Vector4d(0, 0, 0, 1);  ///< unit, q4 ≥ 0
  Vector3d w_CI_C = Vector3d::Zero();  ///< [rad/s]
  Vector3d w_DI_D = Vector3d::Zero();  ///< [rad/s]
  Vector3d w_DI_C = Vector3d::Zero();  ///< R_CD·w_DI_D [rad/s]
  Vector3d w_CD_C = Vector3d::Zero();  ///< ω of x [rad/s]
  Vector3d w_CO_O = Vector3d::Zero();  ///< [rad/s]
  Vector3d w_DO_O = Vector3d::Zero();  ///< [rad/s]
  Vector3d p_C_O = Vector3d::Zero();   ///< [m]
  Vector3d p_D_O = Vector3d::Zero();   ///< [m]
  Vector3d dp_C_O = Vector3d::Zero();  ///< [m/s]
  Vector3d dp_D_O = Vector3d::Zero();  ///< [m/s]
  Vector3d r_CD_O = Vector3d::Zero();  ///< [m]
  Vector3d v_CD_O = Vector3d::Zero();  ///< [m/s]
  Vector3d r_pts_O = Vector3d::Zero(); ///< [m]
  Vector3d v_pts_O = Vector3d::Zero(); ///< [m/s]
};

/// The frame quantities above at the debris orbit state `orbit` (the O frame at t).
RelativeKinematics ComputeRelativeKinematics(const dynamics::OrbitState& orbit,
                                             const dynamics::PlantState& state,
                                             const Vector3d& grip_C, const Vector3d& grip_D);

/// x = [q_v(q_CD), w_CD_C, r_pts_O, v_pts_O].
Vector12d PackRelativeState(const RelativeKinematics& kinematics);

/// The inverse map: a plant state whose relative state is x, keeping the debris attitude and
/// rate, the wheel momentum and nothing else of `reference` (chaser attitude, rate, position and
/// velocity are replaced). Requires |x_q| ≤ 1 (q4 = +√(1 − |q_v|²)). Used to build test states
/// and initial conditions from the controller's coordinates.
dynamics::PlantState PlantStateFromRelative(const dynamics::OrbitState& orbit,
                                            const Vector12d& x,
                                            const dynamics::PlantState& reference,
                                            const Vector3d& grip_C, const Vector3d& grip_D);

}  // namespace tumbledock::control
