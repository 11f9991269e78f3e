#pragma once
/// Boundary studies (kind "boundary"): the `boundary` section read into boundary::BoundarySpec
/// (boundary/boundary_settings.h documents the section), with every issue's JSON pointer.
#include "boundary/boundary_settings.h"
#include "study/study_reader.h"

namespace tumbledock::study {

/// Reads /boundary of a boundary study (its `search` section read before, as `inner`); issues go
/// to `reader`.
boundary::BoundarySpec ReadBoundarySpec(StudyReader& reader, const scenario::SimulationSpec& base,
                                        const search::SearchSpec& inner);

}  // namespace tumbledock::study
