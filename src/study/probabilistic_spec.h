#pragma once
/// The probabilistic kinds' sections: "reliability" (the probability that a run quantity exceeds a
/// threshold, by subset simulation) and "sensitivity" (Sobol' indices of run quantities). Both take
/// their uncertainty from /campaign/parameters, the distributions a montecarlo study draws from
/// (study/campaign_spec.h ReadUncertainty), so one uncertainty serves all three kinds.
///
///   "reliability": {"quantity": "peak_wheel_momentum_Nms", "threshold": t (default: the
///     mission's capacity for the quantity, scenario/run_quantity.h), "samples_per_level": 1000,
///     "conditional_probability": 0.1, "proposal_range": 2, "max_levels": 8,
///     "crude_comparison": true, "failure_points": 5}
///   "sensitivity": {"outputs": ["peak_wheel_momentum_Nms", "capture_time_s"],
///     "base_samples": 128, "estimator": "martinez", "bootstrap": 200, "confidence": 0.95}
#include <vector>

#include "analysis/reliability.h"
#include "analysis/sensitivity.h"
#include "scenario/run_quantity.h"
#include "scenario/simulation_spec.h"
#include "study/study_reader.h"

namespace tumbledock::study {

struct ReliabilitySpec {
  scenario::RunQuantity quantity = scenario::RunQuantity::kPeakWheelMomentum;
  double threshold = 0.0;  ///< in the quantity's unit
  analysis::ReliabilitySettings settings;
};

struct SensitivitySpec {
  std::vector<scenario::RunQuantity> outputs = {scenario::RunQuantity::kPeakWheelMomentum,
                                                scenario::RunQuantity::kCaptureTime};
  analysis::SensitivitySettings settings;
};

/// Reads /reliability; `simulation` (the study's base, limits as given) supplies the default
/// threshold.
ReliabilitySpec ReadReliabilitySpec(StudyReader& reader, const scenario::SimulationSpec& simulation);
/// Reads /sensitivity; `dimensions` (the uncertainty's, D) sizes its design N·(D + 2).
SensitivitySpec ReadSensitivitySpec(StudyReader& reader, int dimensions);

}  // namespace tumbledock::study
