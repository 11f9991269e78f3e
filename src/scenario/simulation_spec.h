#pragma once
/// A single closed-loop (or open-loop) simulation as typed settings: the plant, the initial
/// conditions, the control law and the runner's settings. Defaults are MODEL.md's (paper Table I)
/// and live here, in the structs; study/ only binds a study file's JSON to them.
/// Everything is SI; non-SI units exist only in study files and reports.
#include "control/sdre_controller.h"
#include "dynamics/plant.h"
#include "sim/simulation.h"

namespace tumbledock::scenario {

/// Initial conditions at t = 0 (MODEL.md / paper Table I defaults).
struct InitialConditions {
  Vector4d q_DO = Vector4d(0, 0, 0, 1);  ///< debris attitude relative to O
  Vector3d w_DI_D = Vector3d::Zero();    ///< debris spin [rad/s]
  Vector4d q_CD = Vector4d(0, 0, 0, 1);  ///< chaser attitude relative to the debris
  Vector3d w_CI_C = Vector3d::Zero();    ///< chaser inertial rate [rad/s]
  Vector3d h_w_C = Vector3d::Zero();     ///< wheel momentum [N·m·s]
  Vector3d r_CD_O = Vector3d::Zero();    ///< chaser CoM relative to debris CoM, in O [m]
  Vector3d v_CD_O = Vector3d::Zero();    ///< rate of the O components of r_CD_O [m/s]
};

enum class ControlMode { kNone, kConstant, kSdre };

struct ControlSpec {
  ControlMode mode = ControlMode::kSdre;
  Vector3d constant_tau_w_C = Vector3d::Zero();  ///< [N·m] (mode constant)
  Vector3d constant_F_O = Vector3d::Zero();      ///< thrust commanded in O [N] (mode constant)
  control::SdreSettings sdre;
};

struct SimulationSpec {
  dynamics::PlantModel plant;
  InitialConditions initial;
  ControlSpec control;
  sim::SimulationSettings settings;
};

/// The absolute plant state at t = 0 from the initial conditions (D relative to O at t = 0).
dynamics::PlantState InitialPlantState(const SimulationSpec& spec, const dynamics::Plant& plant);

/// The control law of the spec (empty for mode none). Stateless (sim::ControlLaw): the previous
/// SDRE step comes from the runner, so one law may serve any number of runs and threads.
sim::ControlLaw MakeControlLaw(const SimulationSpec& spec, const dynamics::Plant& plant);

}  // namespace tumbledock::scenario
