// The requirement table and verdict rules (feasibility/requirements.h), against margins and
// verdicts worked out by hand from the documented formula margin = (available − required)/available.
#include "feasibility/requirements.h"

#include <gtest/gtest.h>

namespace tumbledock::feasibility {
namespace {

// Margins are a subtraction and a division of numbers given exactly in decimal: a few ulp.
constexpr double kMarginTolerance = 1e-14;

TEST(Requirement, KeepsTheLargestDemandAndTheCaseThatSetIt) {
  Requirement r("wheel_momentum", "N·m·s", "", 2.0);
  r.Observe(1.2, "nominal");
  r.Observe(1.5, "montecarlo case 3");
  r.Observe(1.5, "montecarlo case 7");  // a tie keeps the first
  r.Observe(std::numeric_limits<double>::quiet_NaN(), "failed run");
  EXPECT_EQ(r.required().value(), 1.5);
  EXPECT_EQ(r.set_by(), "montecarlo case 3");
  EXPECT_EQ(r.observations(), 3);
  EXPECT_NEAR(r.Margin().value(), (2.0 - 1.5) / 2.0, kMarginTolerance);
}

TEST(Requirement, StatusFollowsTheMarginRules) {
  const double m_req = 0.1;
  Requirement met("a", "", "", 10.0), marginal("b", "", "", 10.0), not_met("c", "", "", 10.0);
  met.Observe(8.9, "x");       // margin 0.11
  marginal.Observe(9.5, "x");  // margin 0.05
  not_met.Observe(10.5, "x");  // margin −0.05
  EXPECT_EQ(met.Status(m_req), RequirementStatus::kMet);
  EXPECT_EQ(marginal.Status(m_req), RequirementStatus::kMarginal);
  EXPECT_EQ(not_met.Status(m_req), RequirementStatus::kNotMet);
  EXPECT_NEAR(not_met.Margin().value(), -0.05, kMarginTolerance);
  // Exactly at the boundaries: margin = m_req is met, margin = 0 is marginal.
  Requirement at_req("d", "", "", 10.0), at_zero("e", "", "", 10.0);
  at_req.Observe(9.0, "x");
  at_zero.Observe(10.0, "x");
  EXPECT_EQ(at_req.Status(0.1), RequirementStatus::kMet);
  EXPECT_EQ(at_zero.Status(0.1), RequirementStatus::kMarginal);
}

TEST(Requirement, UnboundedUnconstrainedAndUnevaluated) {
  Requirement capture("capture_time", "s", "", 600.0);
  capture.Observe(270.0, "nominal");
  capture.ObserveUnbounded("montecarlo case 2", "did not capture");
  capture.Observe(300.0, "montecarlo case 3");
  EXPECT_EQ(capture.Status(0.1), RequirementStatus::kNotMet);
  EXPECT_FALSE(capture.Margin().has_value());
  EXPECT_EQ(capture.set_by(), "montecarlo case 2");
  const nlohmann::json j = capture.ToJson(0.1);
  EXPECT_TRUE(j["required"].is_null());
  EXPECT_EQ(j["largest_finite"].get<double>(), 300.0);

  Requirement budgetless("delta_v", "m/s", "", std::nullopt);
  budgetless.Observe(40.0, "nominal");
  EXPECT_EQ(budgetless.Status(0.1), RequirementStatus::kUnconstrained);

  Requirement nothing("thrust_per_axis", "N", "", 20.0);
  EXPECT_EQ(nothing.Status(0.1), RequirementStatus::kNotEvaluated);
}

TEST(Assess, VerdictRules) {
  Requirement ok("wheel_momentum", "", "", 3.0), tight("thrust_per_axis", "", "", 20.0),
      over("wheel_torque", "", "", 0.1), free("delta_v", "", "", std::nullopt);
  ok.Observe(2.0, "nominal");      // 0.33
  tight.Observe(19.0, "nominal");  // 0.05
  over.Observe(0.15, "case 4");    // −0.5
  free.Observe(1e3, "nominal");    // not judged
  EXPECT_EQ(Assess({ok, free}, 0.1).verdict, Verdict::kFeasible);
  EXPECT_EQ(Assess({ok, tight, free}, 0.1).verdict, Verdict::kMarginal);
  const Assessment a = Assess({ok, tight, over}, 0.1);
  EXPECT_EQ(a.verdict, Verdict::kInfeasible);
  EXPECT_NE(a.reason.find("wheel_torque"), std::string::npos) << a.reason;
  EXPECT_NE(a.reason.find("case 4"), std::string::npos) << a.reason;
  // With no margin required, the tight one is met.
  EXPECT_EQ(Assess({ok, tight}, 0.0).verdict, Verdict::kFeasible);
  // A requirement nobody could evaluate is not a pass.
  EXPECT_EQ(Assess({ok, Requirement("x", "", "", 1.0)}, 0.1).verdict, Verdict::kInfeasible);
}

}  // namespace
}  // namespace tumbledock::feasibility
