#pragma once
/// Reads the simulation sections of a study (orbit, debris, chaser, initial, actuators, control,
/// simulation) into scenario::SimulationSpec. Units in the file carry their suffix (_deg, _mm,
/// ...); the spec is SI.
#include "scenario/simulation_spec.h"
#include "study/study_reader.h"

namespace tumbledock::study {

/// Defaults from MODEL.md. Issues are collected in `reader`.
scenario::SimulationSpec ReadSimulationSpec(StudyReader& reader);

}  // namespace tumbledock::study
