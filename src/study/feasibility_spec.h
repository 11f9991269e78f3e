#pragma once
/// Feasibility studies (kind "feasibility"): the `feasibility` section read into
/// feasibility::FeasibilitySpec (feasibility/feasibility_settings.h documents the section).
#include "feasibility/feasibility_settings.h"
#include "study/study_reader.h"

namespace tumbledock::study {

/// Reads /feasibility; `duration` is the simulation's time limit [s] (the default capture time
/// and its upper bound). Issues (with JSON pointers) go to `reader`.
feasibility::FeasibilitySpec ReadFeasibilitySpec(StudyReader& reader, double duration);

}  // namespace tumbledock::study
