#pragma once
/// One simulation of a scenario with its whole trajectory: the outcome of a study of kind
/// simulation (and of a rerun campaign case), before any output is written.
#include <functional>
#include <vector>

#include "scenario/simulation_spec.h"

namespace tumbledock::scenario {

struct SimulationRun {
  sim::RunMetrics metrics;
  std::vector<sim::TrajectorySample> samples;  ///< every output sample, in time order
};

/// Simulates `spec` from its initial conditions, keeping every sample; `progress` (optional)
/// sees each sample as it is produced.
SimulationRun RunSimulation(const SimulationSpec& spec,
                            const sim::TrajectoryObserver& progress = {});

}  // namespace tumbledock::scenario
