#pragma once
/// Campaign studies (kinds "montecarlo" and "sweep"): the `campaign` section read into an
/// analysis::CampaignDesign. The parameters a campaign may vary and what each does to the base
/// simulation are scenario/case_parameters.h's catalogue.
#include <cstdint>

#include "analysis/sampling.h"
#include "study/study_reader.h"

namespace tumbledock::study {

/// Reads /campaign of a montecarlo (`sweep` false) or sweep study; issues go to `reader`.
analysis::CampaignDesign ReadCampaignDesign(StudyReader& reader, bool sweep, std::uint64_t seed);

}  // namespace tumbledock::study
