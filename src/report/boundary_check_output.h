#pragma once
/// The independent checks in report.json's boundary result (schemas/report.schema.json,
/// boundary_result.independent_check and points[].check).
#include <nlohmann/json.hpp>

#include "boundary/boundary_study.h"

namespace tumbledock::report {

/// One spin evaluation: spin, worst peak, saturated, simulations, worst parameters, stop reason.
nlohmann::json SpinEvaluationJson(const boundary::SpinEvaluation& e);

/// A point's checks and corrections: {checks: [...], uncorrected_omega_crit_deg_s: [...],
/// corrected, verified}.
nlohmann::json PointCheckJson(const boundary::BoundaryPoint& p);

/// The run's summary of the checks: counts, pass fraction, the search's settings, cost.
nlohmann::json IndependentCheckJson(const boundary::BoundaryJob& study, const boundary::BoundaryRun& run);

}  // namespace tumbledock::report
