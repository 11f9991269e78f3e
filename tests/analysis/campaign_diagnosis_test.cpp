// A campaign aggregates why its cases did not capture: each case is a real closed-loop run of the
// MODEL.md nominal case (300 s), with a 1 N per-axis thrust limit when its drawn x < 1 (far below
// the ≈ 6.5 N that holds the grip point: thrust_limit) and none otherwise (it captures at
// ≈ 269 s). The summary must count exactly the limited cases under thrust_limit (the count is
// known from the parameters, not from the runs), give them 100 % of the non-capturing cases and
// say so in reason_text; each journal line carries the reason, and a record parsed back from the
// journal (the resume path) keeps it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/campaign.h"
#include "analysis/statistics.h"
#include "control/sdre_controller.h"
#include "sim/simulation.h"
#include "support/nominal_case.h"

namespace tumbledock::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr long kCases = 6;
constexpr double kLimitedBelow = 1.0;  // x < this: thrust limited

CaseOutcome NominalWithThrustLimit(const CaseParameters& p) {
  dynamics::PlantModel model = test_support::NominalPlantModel();
  const bool limited = (*p.Find("x"))[0] < kLimitedBelow;
  if (limited) model.limits.thrust_per_axis = 1.0;  // [N]
  const dynamics::Plant plant(model);
  const control::SdreController controller(model, control::DefaultSdreSettings(model));
  const sim::ControlLaw law = [&controller](double t, const dynamics::PlantState& s,
                                            const control::ControlStep* previous) {
    return controller.Compute(t, s, previous);
  };
  sim::SimulationSettings run;
  run.duration = 300.0;  // [s]
  CaseOutcome o;
  o.metrics = sim::Simulate(plant, test_support::NominalInitialState(plant), law, run);
  return o;
}

TEST(CampaignDiagnosis, SummaryCountsTheNonCapturingCasesByReason) {
  const fs::path dir = fs::path(TUMBLEDOCK_BINARY_DIR) / "test-output" / "campaign-diagnosis";
  fs::remove_all(dir);
  fs::create_directories(dir);
  CampaignDesign design;
  design.seed = 11;
  design.cases = kCases;
  design.sampling = Sampling::kRandom;
  design.parameters = {{"x", DistributionKind::kUniform, 1, 0.0, 2.0, {}, {}, {}}};
  CampaignOptions options;
  options.directory = dir.string();
  options.threads = 2;
  options.study_text = "{\"study\": \"campaign-diagnosis\"}";
  const CampaignRun run = RunCampaign(CaseSampler(design), NominalWithThrustLimit, options);
  ASSERT_TRUE(run.complete);

  std::vector<CaseRecord> records;
  run.Records()([&](const CaseRecord& r) { records.push_back(r); });
  ASSERT_EQ(static_cast<long>(records.size()), kCases);
  long limited = 0;
  for (const CaseRecord& r : records) {
    const bool is_limited = r.parameters.at(0).value.at(0) < kLimitedBelow;
    limited += is_limited ? 1 : 0;
    EXPECT_EQ(r.captured, !is_limited) << r.line;
    EXPECT_EQ(r.diagnosis_reason, is_limited ? "thrust_limit" : "none") << r.line;
    const std::optional<CaseRecord> parsed = ParseRecord(r.line);
    ASSERT_TRUE(parsed);
    EXPECT_EQ(parsed->diagnosis_reason, r.diagnosis_reason);
    const json line = json::parse(r.line);
    EXPECT_GT(line["metrics"]["diagnosis"]["limit_active_fraction"]["thrust"].get<double>(),
              is_limited ? 0.5 : -1.0);
  }
  // The seed draws both kinds of case (checked, so the test cannot pass vacuously).
  ASSERT_GT(limited, 0);
  ASSERT_LT(limited, kCases);

  const json s = Summarise(run.Records(), kCases);
  std::printf("reason_counts %s\nreason_text: %s\n", s["reason_counts"].dump().c_str(),
              s["reason_text"].get<std::string>().c_str());
  EXPECT_EQ(s["not_captured"].get<long>(), limited);
  ASSERT_TRUE(s["reason_counts"].contains("thrust_limit"));
  EXPECT_EQ(s["reason_counts"].size(), 1u);  // the capturing cases are not counted
  EXPECT_EQ(s["reason_counts"]["thrust_limit"]["cases"].get<long>(), limited);
  EXPECT_EQ(s["reason_counts"]["thrust_limit"]["fraction_of_not_captured"].get<double>(), 1.0);
  EXPECT_EQ(s["reason_text"].get<std::string>(),
            "thrust limit: 100 % of non-capturing cases (" + std::to_string(limited) + " of " +
                std::to_string(limited) + ")");
}

TEST(CampaignDiagnosis, ErrorAndOldRecordsCountAsErrorAndUnknown) {
  // A case that threw has no diagnosis; a journal line from before the diagnosis has no reason.
  CaseParameters p;
  p.index = 0;
  CaseRecord error = MakeErrorRecord(p, "boom");
  CaseRecord old = *ParseRecord(
      R"({"index":1,"status":"not_captured","message":"","parameters":{},"metrics":{"captured":false}})");
  EXPECT_EQ(old.diagnosis_reason, "");
  const json s = Summarise({error, old}, 2);
  EXPECT_EQ(s["reason_counts"]["error"]["cases"].get<long>(), 1);
  EXPECT_EQ(s["reason_counts"]["unknown"]["cases"].get<long>(), 1);
  EXPECT_EQ(s["reason_counts"]["unknown"]["fraction_of_not_captured"].get<double>(), 0.5);
}

// A torn or foreign line is refused by the result, never by an exception: a field of the wrong
// type used to throw json::type_error out of ParseRecord (issue 17, the journal fuzz harness).
TEST(CampaignJournal, WrongTypedFieldIsNotARecord) {
  const std::string head = R"({"index":1,"status":"ok","parameters":{},)";
  EXPECT_FALSE(ParseRecord(head + R"("metrics":{"captured":1}})").has_value());
  EXPECT_FALSE(ParseRecord(head + R"("metrics":{"saturated":"no"}})").has_value());
  EXPECT_FALSE(ParseRecord(head + R"("message":5,"metrics":{}})").has_value());
  // A non-string diagnosis reason is ignored (DiagnosisReasonOf checks it), not refused.
  const std::optional<CaseRecord> ok =
      ParseRecord(head + R"("metrics":{"captured":true,"diagnosis":{"reason":7}}})");
  ASSERT_TRUE(ok.has_value());
  EXPECT_TRUE(ok->captured);
  EXPECT_EQ(ok->diagnosis_reason, "");
}

}  // namespace
}  // namespace tumbledock::analysis
