#pragma once
/// Campaign studies (kinds "montecarlo" and "sweep"): the `campaign` section read into an
/// analysis::CampaignDesign, and the mapping of a case's parameters onto a copy of the base
/// simulation spec. The engine (threads, journal, resume, statistics) is in analysis/; this
/// file gives the parameters their physical meaning, which only study/ knows.
///
/// Parameters a campaign may vary (units in the name; each is applied to a copy of the base
/// simulation of the same study):
///   debris_spin_deg_s        |w_DI_D| [deg/s] (direction kept, or debris_spin_direction)
///   debris_spin_direction    direction of w_DI_D in D (unit; "sphere" or "fixed")
///   inertia_ratio            k: I_D = diag(k·Izz, k·Izz, Izz), Izz = the base I_D(z, z) [-]
///   misalignment_mm          |d_C| [mm] (direction kept, or misalignment_direction)
///   misalignment_direction   direction of d_C in C (unit)
///   R_wheel, R_thrust        R̃ and R_F of R = diag(R̃·I3, R_F·I3) [-]
///   wheel_momentum_max_Nms   H_max [N·m·s]
///   initial_position_offset_m, initial_velocity_offset_m_s
///                            added to the base r_CD_O [m] / v_CD_O [m/s] in O (3 components)
///   divergence_distance_m    the run's divergence distance [m] (a robustness/test knob)
/// Unless the study gives control/sdre/assumed_misalignment, the controller believes in each
/// case's true misalignment (MODEL.md's default).
#include <string>
#include <vector>

#include "analysis/campaign.h"
#include "analysis/sampling.h"
#include "study/simulation_spec.h"
#include "study/study_reader.h"

namespace tumbledock::study {

/// The names campaign parameters may have (see above).
const std::vector<std::string>& CampaignParameterNames();

/// Reads /campaign of a montecarlo (`sweep` false) or sweep study; issues go to `reader`.
analysis::CampaignDesign ReadCampaignDesign(StudyReader& reader, bool sweep, std::uint64_t seed);

/// The base spec with the case's parameter values applied. Throws std::invalid_argument for a
/// value the model cannot take (e.g. a normal draw of k below 0.5); the engine records it.
SimulationSpec ApplyCaseParameters(const SimulationSpec& base,
                                   const analysis::CaseParameters& parameters,
                                   bool assumed_misalignment_follows_true);

/// Runs one simulation of `spec` without an observer (no trajectory kept).
analysis::CaseOutcome RunCase(const SimulationSpec& spec);

}  // namespace tumbledock::study
