#include "scenario/simulation_spec.h"

#include <memory>

#include "math/rotation.h"

namespace tumbledock::scenario {

dynamics::PlantState InitialPlantState(const SimulationSpec& spec, const dynamics::Plant& plant) {
  const dynamics::OrbitState orbit0 = plant.orbit().StateAt(0.0);
  const Vector4d q_OI = math::QuaternionFromRotation(orbit0.R_OI);
  dynamics::PlantState s;
  s.q_DI = math::QuaternionMultiply(spec.initial.q_DO, q_OI);
  s.w_DI_D = spec.initial.w_DI_D;
  s.q_CI = math::QuaternionMultiply(spec.initial.q_CD, s.q_DI);
  s.w_CI_C = spec.initial.w_CI_C;
  s.h_w_C = spec.initial.h_w_C;
  s.r_CD_O = spec.initial.r_CD_O;
  s.v_CD_O = spec.initial.v_CD_O;
  return s;
}

sim::ControlLaw MakeControlLaw(const SimulationSpec& spec, const dynamics::Plant& plant) {
  switch (spec.control.mode) {
    case ControlMode::kNone:
      return {};
    case ControlMode::kConstant: {
      const Vector3d tau = spec.control.constant_tau_w_C;
      const Vector3d F_O = spec.control.constant_F_O;
      const dynamics::KeplerOrbit orbit = plant.orbit();
      // Thrust is commanded in O and realised by body-fixed thrusters: F_C = R_CI·R_IO·F_O.
      return [tau, F_O, orbit](double t, const dynamics::PlantState& state,
                               const control::ControlStep* /*previous*/) {
        control::ControlStep step;
        const Matrix3d R_CI = math::RotationFromQuaternion(state.q_CI);
        step.command.tau_w_C = tau;
        step.command.F_C = R_CI * orbit.StateAt(t).R_OI.transpose() * F_O;
        return step;
      };
    }
    case ControlMode::kSdre: {
      // The controller designs with the study's plant but its own belief of the misalignment
      // (SdreSettings::assumed_thrust_offset_C); it is shared, immutable, by every copy of the law.
      // The previous step (warm start, reused gain) is the runner's, so the law holds no state.
      auto controller =
          std::make_shared<const control::SdreController>(spec.plant, spec.control.sdre);
      return [controller](double t, const dynamics::PlantState& state,
                          const control::ControlStep* previous) {
        return controller->Compute(t, state, previous);
      };
    }
  }
  return {};
}

}  // namespace tumbledock::scenario
