#pragma once
/// The largest value a scalar case parameter takes in a feasibility study — what a remedy that
/// restricts the parameter (feasibility/remedies.h) is compared with: the largest over the
/// search's uncertain set (its upper bound or fixed value) and the campaign's distributions
/// (a uniform's max, a fixed value); the base simulation's value when neither varies it. A
/// normal distribution has no largest value and is left out (and named in `from`).
#include <optional>
#include <string>

#include "analysis/sampling.h"
#include "scenario/simulation_spec.h"
#include "search/search_settings.h"

namespace tumbledock::feasibility {

struct MissionMaximum {
  std::optional<double> value;  ///< in the parameter's unit (its name says it)
  std::string from;             ///< "search set, campaign" / "base simulation" / why none
};

/// `set` null when the study has no search section. The base value is known for
/// debris_spin_deg_s (|w_DI_D|) and misalignment_mm (|d_C|).
MissionMaximum LargestValue(const std::string& name, const search::UncertainSet* set,
                            const analysis::CampaignDesign& campaign,
                            const scenario::SimulationSpec& base);

}  // namespace tumbledock::feasibility
