#pragma once
/// A single closed-loop (or open-loop) simulation as typed settings: the plant, the initial
/// conditions, the control law and the runner's settings. Defaults are MODEL.md's (paper Table I)
/// and live here, in the structs; study/ only binds a study file's JSON to them.
/// Everything is SI; non-SI units exist only in study files and reports.
#include <optional>

#include "control/sdre_controller.h"
#include "control/weight_design.h"
#include "core/constants.h"
#include "dynamics/plant.h"
#include "sim/simulation.h"

namespace tumbledock::scenario {

/// Initial conditions at t = 0 (MODEL.md / paper Table I defaults).
struct InitialConditions {
  Vector4d q_DO = Vector4d(0, 0, 0, 1);  ///< debris attitude relative to O
  Vector3d w_DI_D = Vector3d(10, -10, 20) * kDegToRad;  ///< debris spin [rad/s]
  Vector4d q_CD = Vector4d(0, 0, 0, 1);  ///< chaser attitude relative to the debris
  Vector3d w_CI_C = Vector3d::Zero();    ///< chaser inertial rate [rad/s]
  Vector3d h_w_C = Vector3d::Zero();     ///< wheel momentum [N·m·s]
  Vector3d r_CD_O = Vector3d(50, 27, 100);  ///< chaser CoM relative to debris CoM, in O [m]
  Vector3d v_CD_O = Vector3d(0, -2, 0);  ///< rate of the O components of r_CD_O [m/s]
};

/// The true misalignment as a study states it, |d_C| [mm] along a direction in C: 2 mm along
/// [1, 1, 1]. Kept in this form because the SI vector does not give it back exactly
/// (|d_C|·1e3 = 2.0000000000000004, the direction normalised).
inline constexpr double kDefaultMisalignmentMm = 2.0;
inline Vector3d DefaultMisalignmentDirection_C() { return Vector3d(1, 1, 1); }

enum class ControlMode { kNone, kConstant, kSdre };

struct ControlSpec {
  ControlMode mode = ControlMode::kSdre;
  Vector3d constant_tau_w_C = Vector3d::Zero();  ///< [N·m] (mode constant)
  Vector3d constant_F_O = Vector3d::Zero();      ///< thrust commanded in O [N] (mode constant)
  control::SdreSettings sdre;
  /// Set when sdre.Q and sdre.R were derived by the automatic weight rule (scenario/auto_weights.h,
  /// the study's "weights": "auto"); none when they were given (or are the paper's).
  std::optional<control::WeightDesign> auto_weights;
};

struct SimulationSpec {
  /// MODEL.md / paper Table I, no actuator limits. Here, not in dynamics/, whose structs default
  /// to zero (its tests build their plant field by field, without misalignment).
  dynamics::PlantModel plant = {
      .orbit = {.semi_major_axis = kEarthRadius + 750.0e3,  // "Altitude, km 750"
                .eccentricity = 0.03,
                .inclination = 70.0 * kDegToRad,
                .raan = 50.0 * kDegToRad,
                .argument_of_perigee = 80.0 * kDegToRad,
                .true_anomaly_at_epoch = 0.0,
                .mu = kEarthMu},
      .chaser = {.mass = 50.0,
                 .inertia_C = 2.2 * Matrix3d::Identity(),
                 .grip_C = Vector3d(1, 1, 0),
                 .thrust_offset_C = kDefaultMisalignmentMm * 1e-3 *
                                    DefaultMisalignmentDirection_C().normalized()},
      .debris = {.inertia_D = 1.1 * Matrix3d::Identity(), .grip_D = Vector3d(1, 0, 1)},
      .limits = {}};
  InitialConditions initial;
  ControlSpec control;
  sim::SimulationSettings settings;
};

/// Whether the controller scales its command into the wheel-torque and thrust limits (an SDRE with
/// scale_into_limits): it is designed with them, so lifting them would measure another loop. A
/// clipped command (the actuators clip, the controller does not know) equals the lifted run until
/// it first touches a limit. The one statement of the rule that decides which limits a run that
/// measures demands may lift.
inline bool ControllerScalesIntoLimits(const ControlSpec& control) {
  return control.mode == ControlMode::kSdre && control.sdre.scale_into_limits;
}

/// The absolute plant state at t = 0 from the initial conditions (D relative to O at t = 0).
dynamics::PlantState InitialPlantState(const SimulationSpec& spec, const dynamics::Plant& plant);

/// The control law of the spec (empty for mode none). Stateless (sim::ControlLaw): the previous
/// SDRE step comes from the runner, so one law may serve any number of runs and threads.
sim::ControlLaw MakeControlLaw(const SimulationSpec& spec, const dynamics::Plant& plant);

}  // namespace tumbledock::scenario
