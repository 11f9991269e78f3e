#pragma once
// Shared scenario of the dynamics tests: MODEL.md's defaults, written out here (not taken from
// any study code) so that the tests pin the numbers they check.
#include <cmath>

#include "core/constants.h"
#include "dynamics/plant.h"

namespace tumbledock::dynamics::testing {

/// MODEL.md's target orbit: a = R_E + 750 km, e = 0.03, i = 70°, Ω = 50°, ω = 80°, ν0 = 0.
inline OrbitElements DefaultOrbit() {
  OrbitElements el;
  el.semi_major_axis = 6378137.0 + 750e3;
  el.eccentricity = 0.03;
  el.inclination = 70.0 * kDegToRad;
  el.raan = 50.0 * kDegToRad;
  el.argument_of_perigee = 80.0 * kDegToRad;
  el.true_anomaly_at_epoch = 0.0;
  el.mu = 3.986004418e14;
  return el;
}

/// MODEL.md's plant: 50 kg chaser, I_C = 2.2·I3, spherical debris I_D = 1.1·I3, grip points
/// P_C = [1, 1, 0] m and P_D = [1, 0, 1] m, no misalignment and no limits unless a test sets them.
inline PlantModel DefaultPlantModel() {
  PlantModel m;
  m.orbit = DefaultOrbit();
  m.chaser.mass = 50.0;
  m.chaser.inertia_C = 2.2 * Matrix3d::Identity();
  m.chaser.grip_C = Vector3d(1.0, 1.0, 0.0);
  m.debris.inertia_D = 1.1 * Matrix3d::Identity();
  m.debris.grip_D = Vector3d(1.0, 0.0, 1.0);
  return m;
}

/// Active rotation by angle θ about the unit axis k (Rodrigues), written without quaternions:
/// cos θ·I + sin θ·[k×] + (1 − cos θ)·k·kᵀ.
inline Matrix3d AxisAngleActive(const Vector3d& k, double theta) {
  Matrix3d K;
  K << 0.0, -k.z(), k.y(), k.z(), 0.0, -k.x(), -k.y(), k.x(), 0.0;
  return std::cos(theta) * Matrix3d::Identity() + std::sin(theta) * K +
         (1.0 - std::cos(theta)) * k * k.transpose();
}

}  // namespace tumbledock::dynamics::testing
