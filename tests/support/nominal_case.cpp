#include "support/nominal_case.h"

#include "core/constants.h"
#include "math/rotation.h"

namespace tumbledock::test_support {

dynamics::OrbitElements NominalOrbit() {
  dynamics::OrbitElements el;
  el.semi_major_axis = kEarthRadius + 750.0e3;
  el.eccentricity = 0.03;
  el.inclination = 70.0 * kDegToRad;
  el.raan = 50.0 * kDegToRad;
  el.argument_of_perigee = 80.0 * kDegToRad;
  el.true_anomaly_at_epoch = 0.0;
  el.mu = kEarthMu;
  return el;
}

Vector3d NominalThrustOffset() { return 0.002 * Vector3d(1.0, 1.0, 1.0).normalized(); }

dynamics::PlantModel PlantModelWithoutMisalignment() {
  dynamics::PlantModel m;
  m.orbit = NominalOrbit();
  m.chaser.mass = 50.0;
  m.chaser.inertia_C = 2.2 * Matrix3d::Identity();
  m.chaser.grip_C = Vector3d(1.0, 1.0, 0.0);
  m.debris.inertia_D = 1.1 * Matrix3d::Identity();
  m.debris.grip_D = Vector3d(1.0, 0.0, 1.0);
  return m;
}

dynamics::PlantModel NominalPlantModel() {
  dynamics::PlantModel m = PlantModelWithoutMisalignment();
  m.chaser.thrust_offset_C = NominalThrustOffset();
  return m;
}

dynamics::PlantState NominalInitialState(const dynamics::Plant& plant) {
  dynamics::PlantState s;
  const dynamics::OrbitState orbit = plant.orbit().StateAt(0.0);
  s.q_DI = math::QuaternionFromRotation(orbit.R_OI);  // R_DI = R_OI
  s.q_CI = s.q_DI;
  s.w_DI_D = Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  s.w_CI_C = Vector3d::Zero();
  s.h_w_C = Vector3d::Zero();
  s.r_CD_O = Vector3d(50.0, 27.0, 100.0);
  s.v_CD_O = Vector3d(0.0, -2.0, 0.0);
  return s;
}

}  // namespace tumbledock::test_support
