#pragma once
/// MODEL.md's nominal case (paper Table I), written out here rather than taken from the study
/// code, so that the tests pin the numbers they check: the target orbit, the plant and the
/// initial state of the approach.
#include "core/eigen_types.h"
#include "dynamics/plant.h"

namespace tumbledock::test_support {

/// a = R_E + 750 km, e = 0.03, i = 70°, Ω = 50°, ω = 80°, ν0 = 0, μ = kEarthMu.
dynamics::OrbitElements NominalOrbit();

/// The thrust misalignment d_C: 2 mm along [1, 1, 1]/√3 [m].
Vector3d NominalThrustOffset();

/// 50 kg chaser, I_C = 2.2·I3 [kg·m²], spherical debris I_D = 1.1·I3 [kg·m²], grip points
/// P_C = [1, 1, 0] m and P_D = [1, 0, 1] m, thrust through the centre of mass, no actuator
/// limits: the plant of the dynamics tests, which add what a test needs.
dynamics::PlantModel PlantModelWithoutMisalignment();

/// The nominal plant: PlantModelWithoutMisalignment() with NominalThrustOffset(), no limits.
dynamics::PlantModel NominalPlantModel();

/// The initial state: D aligned with O at t = 0, q_CD = identity, w_DI_D = [10, −10, 20] deg/s,
/// the chaser inertially at rest with empty wheels, r_CD_O = [50, 27, 100] m,
/// v_CD_O = [0, −2, 0] m/s.
dynamics::PlantState NominalInitialState(const dynamics::Plant& plant);

}  // namespace tumbledock::test_support
