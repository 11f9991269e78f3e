// A user of the installed package: the paper's nominal docking (MODEL.md / paper Table I, the
// defaults of study/simulation_spec.cpp) built from the sim/ layer's headers alone, one run.
#include <cmath>
#include <iostream>
#include <memory>

#include "control/sdre_controller.h"
#include "core/constants.h"
#include "math/rotation.h"
#include "sim/simulation.h"

using namespace tumbledock;

int main() {
  dynamics::PlantModel model;
  model.orbit = {.semi_major_axis = kEarthRadius + 750.0e3, .eccentricity = 0.03,
                 .inclination = 70.0 * kDegToRad, .raan = 50.0 * kDegToRad,
                 .argument_of_perigee = 80.0 * kDegToRad, .true_anomaly_at_epoch = 0.0,
                 .mu = kEarthMu};
  model.debris = {.inertia_D = 1.1 * Matrix3d::Identity(), .grip_D = Vector3d(1, 0, 1)};
  model.chaser = {.mass = 50.0, .inertia_C = 2.2 * Matrix3d::Identity(),
                  .grip_C = Vector3d(1, 1, 0),
                  .thrust_offset_C = 2.0e-3 * Vector3d(1, 1, 1).normalized()};
  const dynamics::Plant plant(model);

  // At rest 100 m off, D and C aligned with O at t = 0, the debris spinning (10, -10, 20) deg/s.
  dynamics::PlantState initial;
  initial.q_DI = math::QuaternionFromRotation(plant.orbit().StateAt(0.0).R_OI);
  initial.w_DI_D = Vector3d(10, -10, 20) * kDegToRad;
  initial.q_CI = initial.q_DI;
  initial.r_CD_O = Vector3d(50, 27, 100);
  initial.v_CD_O = Vector3d(0, -2, 0);

  // The SDRE law with the paper's weights; Simulate passes it the previous step (warm start).
  sim::SimulationSettings settings;  // 600 s at 10 Hz
  const auto controller =
      std::make_shared<const control::SdreController>(model, control::DefaultSdreSettings(model));
  const sim::ControlLaw law = [=](double t, const dynamics::PlantState& state,
                                  const control::ControlStep* previous) {
    return controller->Compute(t, state, previous);
  };

  const sim::RunMetrics m = sim::Simulate(plant, initial, law, settings);
  std::cout << "status " << sim::ToString(m.status) << ", captured " << m.captured << " at "
            << m.capture_time << " s, peak wheel momentum " << m.peak_wheel_momentum
            << " N m s, delta-v " << m.delta_v << " m/s, " << m.control_steps << " steps\n";
  const bool finite = std::isfinite(m.peak_wheel_momentum) && std::isfinite(m.delta_v) &&
                      std::isfinite(m.end_time) && std::isfinite(m.final_distance) &&
                      m.control_steps > 0;
  return finite ? 0 : 1;
}
