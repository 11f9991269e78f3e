#include "scenario/simulation_run.h"

namespace tumbledock::scenario {

SimulationRun RunSimulation(const SimulationSpec& spec, const sim::TrajectoryObserver& progress) {
  const dynamics::Plant plant(spec.plant);
  const dynamics::PlantState initial = InitialPlantState(spec, plant);
  const sim::ControlLaw law = MakeControlLaw(spec, plant);
  SimulationRun run;
  const sim::TrajectoryObserver observer = [&](const sim::TrajectorySample& sample) {
    run.samples.push_back(sample);
    if (progress) progress(sample);
  };
  run.metrics = sim::Simulate(plant, initial, law, spec.settings, observer);
  return run;
}

}  // namespace tumbledock::scenario
