#pragma once
/// Default SDRE weights (MODEL.md: Q = I12, R = diag(R̃·I3, R_F·I3)); the choice of R_F is
/// derived in docs/sdre.md ("Choice of R_F").
#include "core/eigen_types.h"

namespace tumbledock::control {

/// R̃: weight of the wheel torque τ' [1/(N·m)²]; the paper's acceptable range is 120–200.
inline constexpr double kDefaultWheelTorqueWeight = 150.0;

/// R_F: weight of the (net grip-point) thrust F_O [1/N²]. With Q = I12 the translational loop
/// is close to a double integrator per axis: initial thrust ≈ |ρ0|/√R_F, natural frequency
/// (m²·R_F)^(-1/4) = 0.045 rad/s for m = 50 kg. 100 is the knee of the nominal sweep in
/// docs/sdre.md §10: capture in ≈ 270 s with ≈ 13 N per axis, the level the feedforward needs
/// anyway (≈ 6.5 N of circling the debris plus the attitude acquisition); larger R_F only
/// lengthens the approach (Δv, wheel load), smaller raises the peak as R_F^(−1/2).
inline constexpr double kDefaultThrustWeight = 100.0;

/// Q = I12 (the paper's fixed state weight).
inline Matrix12d DefaultStateWeight() { return Matrix12d::Identity(); }

/// R = diag(R̃·I3, R_F·I3).
inline Matrix6d DefaultControlWeight(double wheel_torque_weight = kDefaultWheelTorqueWeight,
                                     double thrust_weight = kDefaultThrustWeight) {
  Vector6d diag;
  diag << wheel_torque_weight, wheel_torque_weight, wheel_torque_weight, thrust_weight,
      thrust_weight, thrust_weight;
  return diag.asDiagonal();
}

}  // namespace tumbledock::control
