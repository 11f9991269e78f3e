#pragma once
/// The automatic SDRE weights of a scenario (control/weight_design.h): the rule's inputs read from
/// a simulation spec, and the spec with its Q and R replaced by the rule's.
///
/// The weights are a design decision taken once, on the scenario as the study states it (its base
/// debris, chaser, initial conditions, limits and tolerances): cases that vary the spin, the inertia
/// or the misalignment run with that one controller, as a flight controller designed for the
/// nominal debris meets the real one. Case parameters that set R_wheel or R_thrust override the
/// derived R as they override given weights.
#include "control/weight_design.h"
#include "scenario/simulation_spec.h"

namespace tumbledock::scenario {

/// The rule's inputs: chaser and debris from the plant, initial errors from the initial state,
/// capacities from the limits, tolerances and time limit from the runner's settings.
control::WeightDesignInputs WeightDesignInputsOf(const SimulationSpec& spec);

/// Derives the weights of `spec` (mode sdre) and records the design in spec.control.auto_weights.
/// Throws ConfigError when the scenario cannot be designed for (control::DesignWeights).
void ApplyAutoWeights(SimulationSpec* spec);

}  // namespace tumbledock::scenario
