#include "support/studies.h"

#include "dynamics/plant.h"

namespace tumbledock::test_support {

nlohmann::json NominalSimulationStudy(const std::string& name) {
  nlohmann::json study = nlohmann::json::parse(R"({
    "schema_version": 1, "kind": "simulation",
    "debris": {"inertia_kg_m2": [1.1, 1.1, 1.1], "spin_deg_s": [10, -10, 20]},
    "chaser": {"misalignment": {"magnitude_mm": 2, "direction_C": [1, 1, 1]}},
    "control": {"mode": "sdre", "rate_hz": 10, "sdre": {"weights": "paper"}},
    "simulation": {"duration_s": 600, "output_step_s": 1}
  })");
  study["name"] = name;
  return study;
}

study::Study LoadTestStudy(const nlohmann::json& document) {
  return study::LoadStudyFromJson(document, "test");
}

sim::RunMetrics RunSpec(const scenario::SimulationSpec& spec) {
  const dynamics::Plant plant(spec.plant);
  return sim::Simulate(plant, scenario::InitialPlantState(spec, plant),
                       scenario::MakeControlLaw(spec, plant), spec.settings);
}

RecordedRun RecordSpec(const scenario::SimulationSpec& spec) {
  const dynamics::Plant plant(spec.plant);
  RecordedRun run;
  run.metrics = sim::Simulate(plant, scenario::InitialPlantState(spec, plant),
                              scenario::MakeControlLaw(spec, plant), spec.settings,
                              [&run](const sim::TrajectorySample& x) { run.samples.push_back(x); });
  return run;
}

RecordedRun RecordStudy(const nlohmann::json& document) {
  return RecordSpec(LoadTestStudy(document).simulation);
}

}  // namespace tumbledock::test_support
