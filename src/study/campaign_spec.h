#pragma once
/// Campaign studies (kinds "montecarlo" and "sweep"): the `campaign` section read into an
/// analysis::CampaignDesign. The parameters a campaign may vary and what each does to the base
/// simulation are scenario/case_parameters.h's catalogue.
#include <cstdint>
#include <string>

#include "analysis/sampling.h"
#include "study/study_reader.h"

namespace tumbledock::study {

/// Reads /campaign of a montecarlo (`sweep` false) or sweep study; issues go to `reader`.
analysis::CampaignDesign ReadCampaignDesign(StudyReader& reader, bool sweep, std::uint64_t seed);

/// Reads /campaign/parameters alone, the uncertainty of a `kind` study that draws its own samples
/// (reliability, sensitivity: study/probabilistic_spec.h); cases, sampling and grid are refused.
analysis::CampaignDesign ReadUncertainty(StudyReader& reader, const std::string& kind,
                                         std::uint64_t seed);

}  // namespace tumbledock::study
