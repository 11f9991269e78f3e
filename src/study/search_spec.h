#pragma once
/// Search studies (kinds "worstcase", "design", "sizing"): the `search` section read into
/// search::SearchSpec (search/search_settings.h), with every issue's JSON pointer.
#include "search/search_settings.h"
#include "study/study_reader.h"

namespace tumbledock::study {

enum class SearchKind { kWorstCase, kDesign, kSizing };

/// Reads /search of a search study; issues (bad bounds, empty set, negative budgets) go to
/// `reader` with their JSON pointers.
search::SearchSpec ReadSearchSpec(StudyReader& reader, SearchKind kind);

}  // namespace tumbledock::study
