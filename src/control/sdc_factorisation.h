#pragma once
/// State-dependent-coefficient (SDC) factorisation of the coupled relative motion
/// (derivation in docs/sdre.md; the paper's eqs. 27–30, corrected):
///
///   dx/dt = A(x,t)·x + B(x,t)·u + d(x,t),   x = [q_v, ω, ρ, ρ̇] (12),  u = [τ', F_O] (6),
///
/// q = q_CD (q4 ≥ 0), ω = w_CD_C, ρ = r_pts_O, ρ̇ = v_pts_O; a = R_CD·w_DI_D, h = h_w_C,
/// Ω = w_OI_O, Ω̇ = dw_OI_O, r = r_CD_O = ρ − p_C + p_D, m the chaser mass.
/// Non-zero blocks (all others zero):
///   A_qω  = ½·(q4·I + [q_v×])                                        (exact kinematics)
///   A_ωω  = I_C⁻¹·(−[ω×]·I_C + [(I_C·a + h)×] − [a×]·I_C) − [a×]
///   A_ρρ̇ = I,   A_ρ̇ρ = M(r) = G(r) − [Ω̇×] − [Ω×]²,   A_ρ̇ρ̇ = −2·[Ω×]
///   B_ωτ  = −I_C⁻¹,   B_ρ̇τ = R_OC·[P_C×]·I_C⁻¹ (coupled_input only),   B_ρ̇F = I/m
///   d_ω   = −I_C⁻¹·(a × (I_C·a + h)) − R_CD·ẇ_DI_D
///   d_ρ̇  = M(r)·(p_D − p_C) − 2·Ω×(ṗ_D − ṗ_C) + p̈_C|τ'=0 − p̈_D
/// G(r) is the exact SDC of the differential gravity: G(r)·r = μR/|R|³ − μ(R+r)/|R+r|³,
/// R = [|r_D|, 0, 0] (see DifferentialGravitySdc). The wheel torque the controller commands is
/// τ_w = τ' + d̂_C × F_C, so the misalignment torque it believes in (d̂) cancels in its model
/// (B_ωF = 0). With the true misalignment equal to d̂ and coupled_input, the model is exact:
/// A·x + B·u + d equals the rate of x of the plant (tests/control/sdc_factorisation_test.cpp).
/// Fixed-size Eigen only: no heap allocation.
#include "control/relative_state.h"
#include "core/eigen_types.h"

namespace tumbledock::control {

/// The 12-state SDC model at one state: the controller's view of the dynamics.
struct SdcModel {
  Matrix12d A = Matrix12d::Zero();
  Matrix12x6d B = Matrix12x6d::Zero();
  Vector12d d = Vector12d::Zero();  ///< exogenous drift, not factorised
  Vector12d x = Vector12d::Zero();
};

/// What the factorisation needs of the (believed) plant.
struct SdcParameters {
  double mass = 0.0;                      ///< chaser mass m [kg]
  Matrix3d I_C = Matrix3d::Identity();    ///< chaser inertia in C [kg·m²]
  Matrix3d I_C_inv = Matrix3d::Identity();  ///< its inverse [1/(kg·m²)]
  Matrix3d I_D = Matrix3d::Identity();    ///< debris inertia in D [kg·m²]
  Matrix3d I_D_inv = Matrix3d::Identity();  ///< its inverse [1/(kg·m²)]
  Vector3d grip_C = Vector3d::Zero();     ///< P_C in C [m]
  Vector3d grip_D = Vector3d::Zero();     ///< P_D in D [m]
  double mu = 0.0;                        ///< gravitational parameter [m³/s²]
  bool coupled_input = true;              ///< keep B_ρ̇τ (false: the paper's eq. 30)
};

/// G(r) with G(r)·r = μR/|R|³ − μ(R+r)/|R+r|³ exactly, R = [orbit_radius, 0, 0]:
///   G(r) = −μ/|R+r|³·I + μ·c(r)·R·(2R + r)ᵀ,
///   c(r) = (|R+r|² + |R+r|·|R| + |R|²) / (|R|³·|R+r|³·(|R+r| + |R|)),
/// from 1/|R|³ − 1/|R+r|³ = (|R+r| − |R|)(|R+r|² + |R+r||R| + |R|²)/(|R|³|R+r|³) and
/// |R+r| − |R| = (2R + r)·r/(|R+r| + |R|). Free of cancellation. [1/s²]
Matrix3d DifferentialGravitySdc(double orbit_radius, const Vector3d& r, double mu);

/// A, B, d and x at the kinematics `k` with wheel momentum h_w_C [N·m·s].
SdcModel FactoriseSdc(const SdcParameters& p, const RelativeKinematics& k, const Vector3d& h_w_C);

/// The feedforward u_ff with B_act·u_ff = −d_act on the actuated rows (ω and ρ̇), B_act block
/// lower-triangular: τ'_ff = I_C·d_ω, F_ff = −m·(d_ρ̇ + B_ρ̇τ·τ'_ff). Then B·u_ff + d = 0 in
/// every row (d_q = d_ρ = 0). Requires B_ωτ = −I_C⁻¹ and B_ρ̇F = I/m (as FactoriseSdc builds).
Vector6d FeedforwardInput(const SdcParameters& p, const SdcModel& model);

}  // namespace tumbledock::control
