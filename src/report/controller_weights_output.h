#pragma once
/// The SDRE weights a study ran with, as its result states them: where they came from ("auto",
/// with the rule's bandwidths, predicted peaks and findings, or "given") and their diagonals.
#include <nlohmann/json.hpp>

#include "scenario/simulation_spec.h"

namespace tumbledock::report {

/// null for a spec whose control mode is not sdre.
nlohmann::json ControllerWeightsJson(const scenario::ControlSpec& control);

}  // namespace tumbledock::report
