#pragma once
/// Default SDRE weights (MODEL.md: Q = I12, R = diag(R̃·I3, R_F·I3)); the choice of R_F is
/// derived in docs/sdre.md ("Choice of R_F").
#include "core/eigen_types.h"

namespace tumbledock::control {

/// R̃: weight of the wheel torque τ' [1/(N·m)²]; the paper's acceptable range is 120–200.
inline constexpr double kDefaultWheelTorqueWeight = 150.0;

/// R_F: weight of the thrust F_O [1/N²]. With Q = I12 the translational loop is close to a
/// double integrator per axis: initial thrust ≈ |ρ0|/√R_F, natural frequency (m²·R_F)^(-1/4)
/// (docs/sdre.md). PLACEHOLDER, set by the study in docs/sdre.md.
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
