#pragma once
/// Search studies (kinds "worstcase", "design", "sizing"): the `search` section read into
/// search::SearchSpec (search/search_settings.h), with every issue's JSON pointer.
#include "scenario/simulation_spec.h"
#include "search/search_settings.h"
#include "study/study_reader.h"

namespace tumbledock::study {

enum class SearchKind { kWorstCase, kDesign, kSizing };

/// Reads /search of a search study; issues (bad bounds, empty set, negative budgets) go to
/// `reader` with their JSON pointers. `simulation` (the study's base) gives the defaults that
/// follow the scenario: the design's capture time limit (the run's) and penalty (H_max).
search::SearchSpec ReadSearchSpec(StudyReader& reader, SearchKind kind,
                                  const scenario::SimulationSpec& simulation);

}  // namespace tumbledock::study
