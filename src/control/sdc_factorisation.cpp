#include "control/sdc_factorisation.h"

#include <cmath>

#include "math/rotation.h"

namespace tumbledock::control {

Matrix3d DifferentialGravitySdc(double orbit_radius, const Vector3d& r, double mu) {
  const double Rd = orbit_radius;
  const Vector3d rho(Rd + r.x(), r.y(), r.z());  // R + r
  const double s = rho.norm();
  const double s3 = s * s * s;
  const double Rd3 = Rd * Rd * Rd;
  const double c = (s * s + s * Rd + Rd * Rd) / (Rd3 * s3 * (s + Rd));
  Matrix3d G = (-mu / s3) * Matrix3d::Identity();
  // μ·c·R·(2R + r)ᵀ: only the first row, R = [Rd, 0, 0].
  const double k = mu * c * Rd;
  G(0, 0) += k * (2.0 * Rd + r.x());
  G(0, 1) += k * r.y();
  G(0, 2) += k * r.z();
  return G;
}

SdcModel FactoriseSdc(const SdcParameters& p, const RelativeKinematics& k, const Vector3d& h_w_C) {
  SdcModel m;
  m.x = PackRelativeState(k);
  const Matrix3d I3 = Matrix3d::Identity();

  // --- Rotation ---------------------------------------------------------------------------
  // Kinematics dq_v/dt = ½(q4·I + [q_v×])·ω (exact; d_q = 0).
  const Vector3d q_v = k.q_CD.head<3>();
  m.A.block<3, 3>(kStateQ, kStateW) = 0.5 * (k.q_CD(3) * I3 + math::Skew(q_v));

  // dω/dt = ẇ_CI_C + ω × a − R_CD·ẇ_DI_D with w_CI = ω + a and
  // I_C·ẇ_CI_C = −w_CI × (I_C·w_CI + h) − τ' (misalignment torque compensated by d̂):
  // −w_CI × (I_C·w_CI + h) = −ω × I_C·ω + (I_C·a + h) × ω − a × I_C·ω − a × (I_C·a + h).
  const Vector3d& a = k.w_DI_C;
  const Vector3d& w = k.w_CD_C;
  const Vector3d H_a = p.I_C * a + h_w_C;
  const Matrix3d skew_a = math::Skew(a);
  m.A.block<3, 3>(kStateW, kStateW) =
      p.I_C_inv * (-math::Skew(w) * p.I_C + math::Skew(H_a) - skew_a * p.I_C) - skew_a;
  const Vector3d dw_DI_D = p.I_D_inv * (-k.w_DI_D.cross(p.I_D * k.w_DI_D));  // torque-free
  m.d.segment<3>(kStateW) = -(p.I_C_inv * a.cross(H_a)) - k.R_CD * dw_DI_D;
  m.B.block<3, 3>(kStateW, kInputTorque) = -p.I_C_inv;

  // --- Translation ------------------------------------------------------------------------
  // ρ = r + p_C − p_D, r̈ = −2Ω×ṙ − Ω̇×r − Ω×(Ω×r) + G(r)·r + F_O/m, so with
  // M(r) = G(r) − [Ω̇×] − [Ω×]² and r = ρ + (p_D − p_C), ṙ = ρ̇ + (ṗ_D − ṗ_C):
  // ρ̈ = M·ρ − 2[Ω×]·ρ̇ + M·(p_D − p_C) − 2Ω×(ṗ_D − ṗ_C) + p̈_C − p̈_D + F_O/m.
  const Vector3d W = k.orbit.w_OI_O();
  const Vector3d dW = k.orbit.dw_OI_O();
  const Matrix3d skew_W = math::Skew(W);
  const Matrix3d M =
      DifferentialGravitySdc(k.orbit.radius, k.r_CD_O, p.mu) - math::Skew(dW) - skew_W * skew_W;
  m.A.block<3, 3>(kStateR, kStateV) = I3;
  m.A.block<3, 3>(kStateV, kStateR) = M;
  m.A.block<3, 3>(kStateV, kStateV) = -2.0 * skew_W;

  // p̈_X = ẇ_XO_O × p_X + w_XO_O × ṗ_X with ẇ_XO_O = R_OX·ẇ_XI_X − Ω × (R_OX·w_XI_X) − Ω̇
  // (the rate of the O components of w_XO_O = R_OX·w_XI_X − Ω, using dR_OX/dt = [w_XO_O×]R_OX).
  // Chaser: ẇ_CI_C without the controlled torque (its part −I_C⁻¹·τ' is B_ρ̇τ below).
  const Vector3d dw_CI_C_free =
      p.I_C_inv * (-k.w_CI_C.cross(p.I_C * k.w_CI_C + h_w_C));
  const Vector3d w_CI_O = k.R_OC * k.w_CI_C;
  const Vector3d dw_CO_O = k.R_OC * dw_CI_C_free - W.cross(w_CI_O) - dW;
  const Vector3d ddp_C_O = dw_CO_O.cross(k.p_C_O) + k.w_CO_O.cross(k.dp_C_O);
  const Vector3d w_DI_O = k.R_OD * k.w_DI_D;
  const Vector3d dw_DO_O = k.R_OD * dw_DI_D - W.cross(w_DI_O) - dW;
  const Vector3d ddp_D_O = dw_DO_O.cross(k.p_D_O) + k.w_DO_O.cross(k.dp_D_O);
  m.d.segment<3>(kStateV) = M * (k.p_D_O - k.p_C_O) - 2.0 * W.cross(k.dp_D_O - k.dp_C_O) +
                            ddp_C_O - ddp_D_O;

  // Controlled part of p̈_C: (R_OC·α) × p_C with α = −I_C⁻¹·τ' gives
  // p_C × (R_OC·I_C⁻¹·τ') = [p_C×]·R_OC·I_C⁻¹·τ' = R_OC·[P_C×]·I_C⁻¹·τ'.
  if (p.coupled_input) {
    m.B.block<3, 3>(kStateV, kInputTorque) = k.R_OC * math::Skew(p.grip_C) * p.I_C_inv;
  }
  m.B.block<3, 3>(kStateV, kInputForce) = I3 / p.mass;
  return m;
}

Vector6d FeedforwardInput(const SdcParameters& p, const SdcModel& model) {
  Vector6d u;
  const Vector3d tau_ff = p.I_C * model.d.segment<3>(kStateW);
  u.segment<3>(kInputTorque) = tau_ff;
  const Vector3d coupled = model.B.block<3, 3>(kStateV, kInputTorque) * tau_ff;
  u.segment<3>(kInputForce) = -p.mass * (model.d.segment<3>(kStateV) + coupled);
  return u;
}

}  // namespace tumbledock::control
