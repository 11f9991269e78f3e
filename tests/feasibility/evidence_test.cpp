// The body of evidence, the requirement table built from it, the wheel recommendation and the
// quality gates (feasibility/evidence.h, requirement_table.h, wheel_recommendation.h,
// quality.h): no simulation, records written by hand in the parts' own formats.
#include <gtest/gtest.h>

#include "feasibility/evidence.h"
#include "feasibility/quality.h"
#include "feasibility/requirement_table.h"
#include "feasibility/wheel_recommendation.h"
#include "search/search_settings.h"
#include "support/tolerances.h"

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;
using test_support::kProductTolerance;

json CampaignLine(long index, bool captured, double peak, double torque, double thrust,
                  const std::string& status) {
  return json{{"index", index},
              {"status", status},
              {"parameters", {{"misalignment_mm", 1.0 + index}}},
              {"metrics",
               {{"captured", captured},
                {"capture_time_s", captured ? json(250.0 + index) : json(nullptr)},
                {"peak_wheel_momentum", peak},
                {"peak_wheel_momentum_per_wheel", 0.5 * peak},
                {"peak_wheel_torque", torque},
                {"peak_thrust", thrust},
                {"delta_v", 10.0 * peak},
                {"riccati_failures", 0}}}};
}

json SearchLine(long index, bool captured, double peak, double torque, const std::string& status) {
  return json{{"index", index},
              {"phase", "global"},
              {"status", status},
              {"captured", captured},
              {"capture_time", captured ? json(260.0) : json(nullptr)},
              {"peak_demanded_wheel_momentum", peak},
              {"peak_wheel_torque", torque},
              {"runaway", false},
              {"failed", false},
              {"parameters", {{"misalignment_mm", 2.0}}}};
}

/// nominal captures at 2.4; campaign: case 0 captures at 7.1, case 1 does not (19.0, the time
/// limit), case 2 fails numerically; search: evaluation 0 does not capture at 12.8, 1 captures
/// at 3.0 with the largest torque.
std::vector<EvidenceRecord> Evidence() {
  std::vector<EvidenceRecord> e;
  sim::RunMetrics nominal;
  nominal.status = sim::RunStatus::kOk;
  nominal.captured = true;
  nominal.capture_time = 269.1;
  nominal.peak_wheel_momentum = 2.4;
  nominal.peak_wheel_momentum_per_wheel = 2.0;
  nominal.peak_wheel_torque = 0.15;
  nominal.peak_thrust = 13.0;
  nominal.delta_v = 40.0;
  e.push_back(FromRunMetrics(nominal, "nominal", false));
  e.push_back(FromCampaignRecord(CampaignLine(0, true, 7.1, 0.18, 15.0, "ok"), "montecarlo", false));
  e.push_back(FromCampaignRecord(CampaignLine(1, false, 19.0, 0.23, 33.0, "not_captured"),
                                 "montecarlo", false));
  e.push_back(FromCampaignRecord(CampaignLine(2, false, 1.0, 0.1, 5.0, "riccati_failure"),
                                 "montecarlo", false));
  e.push_back(FromSearchEvaluation(SearchLine(0, false, 12.8, 0.17, "not_captured"), "worstcase"));
  e.push_back(FromSearchEvaluation(SearchLine(1, true, 3.0, 0.19, "ok"), "worstcase"));
  return e;
}

Capacities PaperCapacities() {
  Capacities c;
  c.wheel_momentum = 1.0;
  c.wheel_torque = 0.2;
  c.thrust_per_axis = 20.0;
  c.capture_time = 600.0;
  c.delta_v = 100.0;
  return c;
}

TEST(Evidence, RecordsFromEachPartsFormat) {
  const std::vector<EvidenceRecord> e = Evidence();
  EXPECT_EQ(e[0].label, "nominal");
  EXPECT_TRUE(e[0].captured);
  EXPECT_EQ(e[1].label, "montecarlo case 0");
  EXPECT_EQ(e[2].not_captured_reason, "time limit");
  EXPECT_TRUE(e[3].numerical_failure);
  EXPECT_EQ(e[3].not_captured_reason, "no stabilising Riccati solution");
  EXPECT_EQ(e[4].label, "worstcase evaluation 0 (global)");
  EXPECT_FALSE(e[4].peak_thrust.has_value());  // a search point does not know its thrust
  // The box envelope reads the per-wheel peak.
  const EvidenceRecord box =
      FromCampaignRecord(CampaignLine(0, true, 7.1, 0.18, 15.0, "ok"), "montecarlo", true);
  EXPECT_EQ(box.peak_wheel_momentum.value(), 0.5 * 7.1);
  EXPECT_EQ(NotCapturedReason("stopped_above_wheel_momentum", false),
            "runaway (stopped above the wheel-momentum cap)");
}

TEST(RequirementTable, AWheelRequirementIsADemandOfCasesThatCapture) {
  const RequirementTable t = BuildRequirementTable(Evidence(), PaperCapacities());
  const Requirement& momentum = t.rows[0];
  EXPECT_EQ(momentum.name(), "wheel_momentum");
  EXPECT_EQ(momentum.required().value(), 7.1);  // not 19.0 nor 12.8: those never captured
  EXPECT_EQ(momentum.set_by(), "montecarlo case 0");
  EXPECT_EQ(t.rows[1].required().value(), 0.19);  // torque: the capturing search point
  EXPECT_EQ(t.rows[1].set_by(), "worstcase evaluation 1 (global)");
  EXPECT_EQ(t.rows[2].required().value(), 15.0);  // thrust: 33 N belongs to a non-capture
  EXPECT_DOUBLE_EQ(t.rows[4].required().value(), 71.0);  // delta-v of montecarlo case 0
  // Capture time is not met: some case did not capture.
  EXPECT_EQ(t.rows[3].Status(0.1), RequirementStatus::kNotMet);
  EXPECT_EQ(Assess(t.rows, 0.1).verdict, Verdict::kInfeasible);
  // The non-capturing cases, counted with reasons and the worst first.
  EXPECT_EQ(t.not_captured.count, 3);
  EXPECT_EQ(t.not_captured.reasons.at("time limit"), 2);
  EXPECT_EQ(t.not_captured.reasons.at("no stabilising Riccati solution"), 1);
  EXPECT_EQ(t.not_captured.exceeds.at("wheel_momentum"), 2);  // 19.0 and 12.8 > 1
  ASSERT_EQ(t.not_captured.worst.size(), 3u);
  EXPECT_EQ(t.not_captured.worst[0], "montecarlo case 1");
  EXPECT_EQ(t.not_captured.worst[1], "worstcase evaluation 0 (global)");
  const json row = momentum.ToJson(0.1);
  const std::string summary = row["summary"].get<std::string>();
  EXPECT_NE(summary.find("largest captured demand 7.1 N·m·s, set by montecarlo case 0"),
            std::string::npos) << summary;
  EXPECT_NE(summary.find("3 cases did not capture"), std::string::npos) << summary;
  EXPECT_NE(summary.find("time limit: 2"), std::string::npos) << summary;
  EXPECT_EQ(row["not_captured"]["count"], 3);
  EXPECT_EQ(t.records, 6);
  EXPECT_EQ(t.captured, 3);
}

TEST(RequirementTable, NoCaseCapturesIsNotEvaluatedNotASize) {
  std::vector<EvidenceRecord> e = {
      FromCampaignRecord(CampaignLine(0, false, 19.0, 0.2, 30.0, "not_captured"), "montecarlo",
                         false)};
  const RequirementTable t = BuildRequirementTable(e, PaperCapacities());
  EXPECT_FALSE(t.rows[0].required().has_value());
  EXPECT_EQ(t.rows[0].Status(0.1), RequirementStatus::kNotEvaluated);
  EXPECT_FALSE(RecommendWheel(e, 1.2).Available());
}

TEST(WheelRecommendation, CoversEveryCapturedDemandWithTheMargin) {
  const std::vector<EvidenceRecord> e = Evidence();
  const WheelRecommendation w = RecommendWheel(e, 1.2);
  ASSERT_TRUE(w.Available());
  EXPECT_NEAR(*w.recommended_wheel_momentum, 1.2 * 7.1, kProductTolerance);
  EXPECT_NEAR(*w.recommended_wheel_torque, 1.2 * 0.19, kProductTolerance);
  EXPECT_EQ(w.set_by, "montecarlo case 0");
  ASSERT_TRUE(w.worst_captured.has_value());
  EXPECT_EQ(w.worst_captured->parameters["misalignment_mm"], 1.0);
  EXPECT_EQ(w.captured_records, 3);
  for (const EvidenceRecord& r : e) {
    if (!r.captured) continue;
    EXPECT_GE(*w.recommended_wheel_momentum, *r.peak_wheel_momentum) << r.label;
    EXPECT_GE(*w.recommended_wheel_torque, *r.peak_wheel_torque) << r.label;
  }
}

TEST(Quality, GatesAtTheirDocumentedThresholds) {
  PartQuality ok, bad;
  CheckBoundary(1.0, 20.0, 0.95, &ok);     // 5 % of the range, 0.95 ≥ 0.9
  CheckBoundary(2.6, 20.0, 0.75, &bad);    // 13 %, 0.75
  EXPECT_TRUE(ok.ok);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.reasons.size(), 2u);
  PartQuality at;
  CheckBoundary(2.0, 20.0, 0.9, &at);      // exactly at both thresholds: ok
  EXPECT_TRUE(at.ok) << at.ToJson().dump();
  PartQuality unverified;
  CheckBoundary(1.0, 20.0, std::nullopt, &unverified);
  EXPECT_FALSE(unverified.ok);

  PartQuality narrow, wide;
  CheckCampaign(0.40, 0.65, 200, &narrow);
  CheckCampaign(0.53, 0.90, 24, &wide);
  EXPECT_TRUE(narrow.ok);
  EXPECT_FALSE(wide.ok);
  EXPECT_NE(wide.reasons[0].find("24 cases"), std::string::npos) << wide.reasons[0];

  PartQuality ahead, behind, broke, tie;
  CheckSearch(19.1, 19.0, 0.3, "global DIRECT_L: evaluation budget reached", &ahead);
  CheckSearch(12.8, 19.0, std::nullopt, "global DIRECT_L: evaluation budget reached", &behind);
  CheckSearch(19.1, std::nullopt, -0.1, "global CRS2: nlopt failure", &broke);
  CheckSearch(19.0 * (1.0 - 0.1 * kSearchMarginTolerance), 19.0, std::nullopt, "", &tie);
  EXPECT_TRUE(ahead.ok);
  EXPECT_FALSE(behind.ok);
  EXPECT_FALSE(broke.ok);
  EXPECT_EQ(broke.reasons.size(), 2u);  // behind random and broke off
  EXPECT_TRUE(tie.ok);                  // within the re-normalisation tolerance

  PartQuality clean, failing;
  CheckNumericalFailures(0, 0, &clean);
  CheckNumericalFailures(1, 3, &failing);
  EXPECT_TRUE(clean.ok);
  EXPECT_EQ(failing.reasons.size(), 2u);
  EXPECT_EQ(failing.ToJson()["status"], "low");
}

TEST(CoordinatesOf, MapsACampaignPointIntoTheSearchsCoordinates) {
  search::UncertainSet set;
  set.SetRange("debris_spin_deg_s", 20.0, 27.0);
  search::SearchParameter direction;
  direction.name = "misalignment_direction";
  direction.shape = search::SearchShape::kDirection;
  set.parameters.push_back(direction);
  std::string why;
  const std::vector<double> x = search::CoordinatesOf(
      set, json{{"debris_spin_deg_s", 23.0}, {"misalignment_direction", {0.0, 3.0, 4.0}}}, &why);
  ASSERT_EQ(x.size(), 4u) << why;
  EXPECT_EQ(x[0], 23.0);
  EXPECT_NEAR(x[2], 0.6, kProductTolerance);
  EXPECT_NEAR(x[3], 0.8, kProductTolerance);
  // Outside the set: out of range, a parameter the set does not vary, a missing one.
  EXPECT_TRUE(search::CoordinatesOf(set, json{{"debris_spin_deg_s", 28.0},
                                             {"misalignment_direction", {1, 0, 0}}}, &why).empty());
  EXPECT_NE(why.find("outside [20, 27]"), std::string::npos) << why;
  EXPECT_TRUE(search::CoordinatesOf(set, json{{"debris_spin_deg_s", 23.0},
                                             {"misalignment_direction", {1, 0, 0}},
                                             {"R_wheel", 150.0}}, &why).empty());
  EXPECT_NE(why.find("R_wheel"), std::string::npos) << why;
  EXPECT_TRUE(search::CoordinatesOf(set, json{{"debris_spin_deg_s", 23.0}}, &why).empty());
  EXPECT_NE(why.find("misalignment_direction"), std::string::npos) << why;
}

}  // namespace
}  // namespace tumbledock::feasibility
