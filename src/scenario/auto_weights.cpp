#include "scenario/auto_weights.h"

#include "control/relative_state.h"
#include "math/rotation.h"

namespace tumbledock::scenario {

control::WeightDesignInputs WeightDesignInputsOf(const SimulationSpec& spec) {
  const dynamics::PlantModel& model = spec.plant;
  const dynamics::Plant plant(model);
  const dynamics::PlantState initial = InitialPlantState(spec, plant);
  const control::RelativeKinematics k = control::ComputeRelativeKinematics(
      plant.orbit().StateAt(0.0), initial, model.chaser.grip_C, model.debris.grip_D);

  control::WeightDesignInputs in;
  in.chaser_mass = model.chaser.mass;
  // C and D are principal frames (MODEL.md): the moments about their axes.
  in.chaser_inertia_C = model.chaser.inertia_C.diagonal();
  in.debris_inertia_D = model.debris.inertia_D.diagonal();
  in.grip_C = model.chaser.grip_C;
  in.grip_D = model.debris.grip_D;
  in.w_DI_D = spec.initial.w_DI_D;
  in.thrust_offset = spec.control.sdre.assumed_thrust_offset_C.norm();
  in.initial_attitude_error = math::RotationAngle(k.q_CD);
  in.initial_rate_error = k.w_CD_C.norm();
  in.initial_distance = k.r_pts_O.norm();
  in.initial_speed = k.v_pts_O.norm();
  in.initial_total_momentum = (model.chaser.inertia_C * initial.w_CI_C + initial.h_w_C).norm();
  in.wheel_torque_max = model.limits.wheel_torque;
  in.thrust_max = model.limits.thrust_per_axis;
  in.distance_tolerance = spec.settings.capture.distance;
  in.attitude_tolerance = spec.settings.capture.attitude;
  in.rate_tolerance = spec.settings.capture.rate;
  in.time_limit = spec.settings.duration;
  return in;
}

void ApplyAutoWeights(SimulationSpec* spec) {
  control::WeightDesign design = control::DesignWeights(WeightDesignInputsOf(*spec));
  spec->control.sdre.Q = design.Q;
  spec->control.sdre.R = design.R;
  spec->control.auto_weights = std::move(design);
}

}  // namespace tumbledock::scenario
