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

nlohmann::json SmallCampaignStudy(const std::string& name, long cases, double duration_s) {
  using nlohmann::json;
  return json{{"schema_version", 1},
              {"kind", "montecarlo"},
              {"name", name},
              {"seed", 3},
              {"actuators", {{"wheel_momentum_max_Nms", 1.0}}},
              {"control", {{"sdre", {{"R_wheel", 150}, {"R_thrust", 100}}}}},
              {"simulation", {{"duration_s", duration_s}, {"output_step_s", 10}}},
              {"campaign",
               {{"cases", cases},
                {"sampling", "random"},
                {"parameters",
                 {{"debris_spin_deg_s", {{"distribution", "uniform"}, {"min", 0}, {"max", 25}}},
                  {"misalignment_mm", {{"distribution", "uniform"}, {"min", 0}, {"max", 4}}}}}}}};
}

nlohmann::json SmallSearchStudy(const std::string& kind, const std::string& name) {
  nlohmann::json s = SmallCampaignStudy(name, 1, 150);
  s["kind"] = kind;
  s.erase("campaign");
  s["search"] = {{"uncertain",
                  {{"debris_spin_deg_s", {{"min", 2}, {"max", 20}}},
                   {"debris_spin_direction", {{"range", "sphere"}}},
                   {"misalignment_mm", {{"min", 0}, {"max", 4}}}}},
                 {"optimiser",
                  {{"algorithm", "DIRECT_L"}, {"screening", 9}, {"max_evaluations", 8},
                   {"local_algorithm", "BOBYQA"}, {"local_starts", 3}, {"local_evaluations", 5},
                   {"random_comparison", true}}}};
  return s;
}

nlohmann::json SmallBoundaryStudy(const std::string& name) {
  nlohmann::json s = SmallSearchStudy("boundary", name);
  s["search"]["optimiser"]["random_comparison"] = false;
  s["search"]["uncertain"].erase("debris_spin_deg_s");
  s["search"]["uncertain"].erase("misalignment_mm");
  s["boundary"] = {
      {"coordinates", {{"misalignment_mm", {{"min", 0}, {"max", 4}, {"points", 4}}}}},
      {"spin_deg_s",
       {{"initial_lower", 4}, {"initial_upper", 16}, {"min", 0}, {"max", 40}, {"tolerance", 0.5},
        {"max_evaluations", 10}}},
      {"fit", {{"model", "tracking_plus_misalignment"}, {"cv_folds", 0}}},
      {"verification", {{"points", 3}}}};
  return s;
}

nlohmann::json SmallFeasibilityStudy(bool with_search) {
  nlohmann::json doc{
      {"schema_version", 1},
      {"kind", "feasibility"},
      {"name", "composition"},
      {"seed", 7},
      {"debris", {{"inertia_kg_m2", {1.1, 1.1, 1.1}}, {"spin_deg_s", {0, 0, 8}}}},
      {"initial", {{"position_m", {2.0, 1.0, 3.0}}, {"velocity_m_s", {0.0, 0.0, 0.0}}}},
      {"actuators", {{"wheel_momentum_max_Nms", 1.0}, {"wheel_torque_max_Nm", 1.0}, {"thrust_max_N", 50}}},
      {"simulation", {{"duration_s", 185}, {"output_step_s", 5}}},
      {"campaign",
       {{"cases", 6},
        {"sampling", "lhs"},
        {"parameters",
         {{"debris_spin_deg_s", {{"distribution", "uniform"}, {"min", 3.0}, {"max", 14.0}}},
          {"misalignment_mm", {{"distribution", "uniform"}, {"min", 0.0}, {"max", 6.0}}}}}}},
      {"feasibility",
       {{"requirements", {{"capture_time_max_s", 185}, {"margin_required", 0.1}}},
        {"parts", {{"boundary", false}, {"sizing", false}}}}}};
  if (with_search) {
    doc["search"] = nlohmann::json{{"uncertain",
                          {{"debris_spin_deg_s", {{"min", 3.0}, {"max", 14.0}}},
                           {"misalignment_mm", {{"min", 0.0}, {"max", 6.0}}}}},
                         {"optimiser",
                          {{"algorithm", "DIRECT_L"}, {"local_algorithm", "none"},
                           {"max_evaluations", 8}, {"screening", 8}, {"random_comparison", false}}}};
  }
  return doc;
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
