#pragma once
/// Outputs of the probabilistic kinds: report.json's result and the figures — for reliability the
/// exceedance curve of subset simulation's levels, P(q > t_k), with the threshold and the crude
/// comparison (exceedance.png); for sensitivity a bar chart of the first-order and total Sobol'
/// indices with their bootstrap intervals per output (sobol_<output>.png); for a parameter of
/// several coordinates (a direction) the bounds its coordinates put on its own indices.
#include <nlohmann/json.hpp>

#include "analysis/reliability.h"
#include "analysis/sensitivity.h"
#include "report/output_target.h"
#include "study/study_job.h"

namespace tumbledock::report {

/// The inputs with the largest total index per output, largest first: the "drivers" of a
/// sensitivity result ({output, input, total, first}; at most `per_output` per output).
nlohmann::json SensitivityDrivers(const analysis::SensitivityResult& r, std::size_t per_output);

Written WriteOutputs(const OutputTarget& target, const study::ReliabilityJob& job,
                     const analysis::ReliabilityResult& outcome);
Written WriteOutputs(const OutputTarget& target, const study::SensitivityJob& job,
                     const analysis::SensitivityResult& outcome);

}  // namespace tumbledock::report
