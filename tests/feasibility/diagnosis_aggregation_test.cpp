// The feasibility report aggregates why its non-capturing evidence did not capture
// (feasibility/evidence.h diagnosis_reason → NonCaptureSummary::diagnoses and DiagnosisText).
// Evidence from real closed-loop runs of the MODEL.md nominal case, each forced by physics:
// two with a 1 N per-axis thrust limit (thrust_limit: the grip point needs ≈ 6.5 N), one with a
// 150 s time limit (time_limit_converging), one capturing; plus a campaign line (thrust_limit)
// and a capturing search evaluation in their journals' formats. The summary must count 3 of the
// 4 non-capturing records as thrust_limit (75 %), say so first in the sentence, never count a
// capture, and leave the status-based `reasons` as they were.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "control/sdre_controller.h"
#include "feasibility/evidence.h"
#include "feasibility/requirement_table.h"
#include "sim/simulation.h"
#include "support/nominal_case.h"

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;

sim::RunMetrics Nominal(std::optional<double> thrust_limit, double duration) {
  dynamics::PlantModel model = test_support::NominalPlantModel();
  model.limits.thrust_per_axis = thrust_limit;
  const dynamics::Plant plant(model);
  const control::SdreController controller(model, control::DefaultSdreSettings(model));
  const sim::ControlLaw law = [&controller](double t, const dynamics::PlantState& s,
                                            const control::ControlStep* previous) {
    return controller.Compute(t, s, previous);
  };
  sim::SimulationSettings run;
  run.duration = duration;
  return sim::Simulate(plant, test_support::NominalInitialState(plant), law, run);
}

TEST(DiagnosisAggregation, NonCapturingEvidenceIsCountedByReason) {
  const sim::RunMetrics limited = Nominal(1.0, 300.0);
  const sim::RunMetrics short_run = Nominal(std::nullopt, 150.0);
  const sim::RunMetrics captured = Nominal(std::nullopt, 300.0);
  ASSERT_EQ(limited.diagnosis.reason, sim::NonCaptureReason::kThrustLimit);
  ASSERT_EQ(short_run.diagnosis.reason, sim::NonCaptureReason::kTimeLimitConverging);
  ASSERT_TRUE(captured.captured);

  std::vector<EvidenceRecord> evidence;
  evidence.push_back(FromRunMetrics(captured, "nominal", false));
  evidence.push_back(FromRunMetrics(limited, "nominal", false));
  evidence.push_back(FromRunMetrics(limited, "nominal", false));
  evidence.push_back(FromRunMetrics(short_run, "nominal", false));
  // A campaign line and a search evaluation carry the reason in their own formats.
  const json line{{"index", 4},
                  {"status", "not_captured"},
                  {"parameters", json::object()},
                  {"metrics",
                   {{"captured", false},
                    {"peak_wheel_momentum", 1.0},
                    {"diagnosis", {{"reason", "thrust_limit"}}}}}};
  evidence.push_back(FromCampaignRecord(line, "montecarlo", false));
  const json evaluation{{"index", 7},       {"phase", "global"},
                        {"status", "ok"},   {"captured", true},
                        {"capture_time", 250.0}, {"peak_demanded_wheel_momentum", 1.0},
                        {"peak_wheel_torque", 0.1}, {"diagnosis_reason", "none"}};
  evidence.push_back(FromSearchEvaluation(evaluation, "worstcase"));
  EXPECT_EQ(evidence[0].diagnosis_reason, "");  // captured: no reason
  EXPECT_EQ(evidence[4].diagnosis_reason, "thrust_limit");
  EXPECT_EQ(evidence[5].diagnosis_reason, "");  // captured search point

  const RequirementTable t = BuildRequirementTable(evidence, Capacities{});
  const NonCaptureSummary& n = t.not_captured;
  std::printf("%s\n%s\n", n.DiagnosisText().c_str(), n.ToJson().dump().c_str());
  EXPECT_EQ(n.count, 4);
  EXPECT_EQ(n.diagnoses.at("thrust_limit"), 3);
  EXPECT_EQ(n.diagnoses.at("time_limit_converging"), 1);
  EXPECT_EQ(n.diagnoses.size(), 2u);
  EXPECT_EQ(n.reasons.at("time limit"), 4);  // the status-based reasons are unchanged
  EXPECT_EQ(n.DiagnosisText(),
            "thrust limit: 75 % of non-capturing cases (3 of 4); time limit (errors still "
            "shrinking): 25 % (1 of 4)");
  const json j = n.ToJson();
  EXPECT_EQ(j["diagnoses"]["thrust_limit"]["fraction_of_not_captured"].get<double>(), 0.75);
  EXPECT_EQ(j["diagnosis_text"].get<std::string>(), n.DiagnosisText());
}

}  // namespace
}  // namespace tumbledock::feasibility
