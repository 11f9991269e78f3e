// Probability of success (feasibility/success_probability.h): the success rule on campaign
// records written by hand in the journal's format, each cause of failure counted, an error
// record a failure, and the Clopper–Pearson numbers against values computed independently
// (exact binomial tail inversion by bisection in Python, math.comb; x = 0 also in closed form).
#include "feasibility/success_probability.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;

// The reference values are printed to 4 decimals (the ones the issue quotes) and 6 below.
constexpr double kFourDecimals = 5e-5;
constexpr double kSixDecimals = 5e-7;

json Line(long index, const std::string& status, bool captured, double capture_time_s,
          double momentum, double torque, double thrust, double delta_v) {
  return json{{"index", index},
              {"status", status},
              {"parameters", {{"debris_spin_deg_s", 3.0}}},
              {"metrics",
               {{"captured", captured},
                {"capture_time_s", captured ? json(capture_time_s) : json(nullptr)},
                {"peak_wheel_momentum", momentum},
                {"peak_wheel_torque", torque},
                {"peak_thrust", thrust},
                {"delta_v", delta_v},
                {"riccati_failures", 0}}}};
}

EvidenceRecord Campaign(const json& line) { return FromCampaignRecord(line, "montecarlo", false); }

Capacities Mission() {
  Capacities c;
  c.wheel_momentum = 1.0;
  c.wheel_torque = 0.1;
  c.thrust_per_axis = 10.0;
  c.capture_time = 600.0;
  c.delta_v = 20.0;
  return c;
}

/// One success, then one failure per cause, and an error record as the campaign writes it
/// (analysis/campaign.cpp MakeErrorRecord: metrics null).
std::vector<EvidenceRecord> EachCause() {
  return {
      Campaign(Line(0, "ok", true, 300, 0.9, 0.09, 9.0, 19.0)),          // success
      Campaign(Line(1, "ok", true, 300, 1.0, 0.1, 10.0, 20.0)),          // at every capacity
      Campaign(Line(2, "ok", true, 700, 0.5, 0.05, 5.0, 5.0)),           // capture_time
      Campaign(Line(3, "ok", true, 300, 1.2, 0.05, 5.0, 5.0)),           // wheel_momentum
      Campaign(Line(4, "ok", true, 300, 0.5, 0.2, 5.0, 5.0)),            // wheel_torque
      Campaign(Line(5, "ok", true, 300, 0.5, 0.05, 11.0, 25.0)),         // thrust and delta_v
      Campaign(Line(6, "not_captured", false, 0, 0.5, 0.05, 5.0, 5.0)),  // not_captured
      Campaign(
          Line(7, "riccati_failure", false, 0, 0.5, 0.05, 5.0, 5.0)),  // numerical, not captured
      Campaign(json{{"index", 8},
                    {"status", "error"},
                    {"message", "boom"},
                    {"parameters", json::object()},
                    {"metrics", nullptr}}),
  };
}

TEST(SuccessProbability, EachCauseOfFailureIsCountedAndAnErrorIsAFailure) {
  std::vector<EvidenceRecord> evidence = EachCause();
  // A record of another part is not a Monte Carlo case.
  evidence.push_back(FromSearchEvaluation(json{{"index", 0}, {"captured", false}}, "worstcase"));
  const SuccessProbability p =
      EstimateSuccessProbability(evidence, "montecarlo", Mission(), true, "");
  ASSERT_TRUE(p.available) << p.reason;
  EXPECT_EQ(p.cases, 9);
  EXPECT_EQ(p.successes, 2);
  EXPECT_EQ(p.Failures(), 7);
  const std::map<std::string, long> expected = {
      {"capture_time", 1}, {"wheel_momentum", 1}, {"wheel_torque", 1},      {"thrust_per_axis", 1},
      {"delta_v", 1},      {"not_captured", 2},   {"numerical_failure", 1}, {"error", 1}};
  EXPECT_EQ(p.failures_by_cause, expected);
  EXPECT_DOUBLE_EQ(p.estimate, 2.0 / 9.0);
  const json j = p.ToJson();
  EXPECT_EQ(j["method"], "clopper_pearson");
  EXPECT_EQ(j["source"], "montecarlo");
  EXPECT_EQ(j["confidence"], 0.95);
  EXPECT_EQ(j["failures_by_cause"]["error"], 1);
  EXPECT_FALSE(j.contains("reason"));
}

TEST(SuccessProbability, NoDeltaVBudgetIsNotJudgedAndAnUnknownDemandIsAFailure) {
  Capacities c = Mission();
  c.delta_v.reset();
  const EvidenceRecord big_dv = Campaign(Line(0, "ok", true, 300, 0.5, 0.05, 5.0, 1e3));
  EXPECT_TRUE(FailureCauses(big_dv, c).empty());
  json line = Line(1, "ok", true, 300, 0.5, 0.05, 5.0, 1.0);
  line["metrics"].erase("peak_thrust");
  EXPECT_EQ(FailureCauses(Campaign(line), c), std::vector<std::string>{kCauseUnknownDemand});
}

TEST(SuccessProbability, NotAvailableWithoutTheMonteCarloPart) {
  const SuccessProbability p = EstimateSuccessProbability(
      EachCause(), "montecarlo", Mission(), false, "the montecarlo part was skipped: disabled");
  EXPECT_FALSE(p.available);
  const json j = p.ToJson();
  EXPECT_TRUE(j["estimate"].is_null());
  EXPECT_TRUE(j["lower_95"].is_null());
  EXPECT_EQ(j["reason"], "the montecarlo part was skipped: disabled");
  EXPECT_NE(SuccessProbabilityText(p).find("not estimated"), std::string::npos);
}

/// n records of which the first x succeed.
std::vector<EvidenceRecord> Successes(long x, long n) {
  std::vector<EvidenceRecord> e;
  for (long i = 0; i < n; ++i) {
    e.push_back(Campaign(Line(i, "ok", true, 300, i < x ? 0.5 : 2.0, 0.05, 5.0, 5.0)));
  }
  return e;
}

TEST(SuccessProbability, ClopperPearsonIntervalMatchesIndependentValues) {
  struct Case {
    long x, n;
    double lower, upper;
  };
  // Python: bisection on the exact binomial tails (P(X ≥ x) = 0.025, P(X ≤ x) = 0.025).
  const Case cases[] = {{0, 24, 0.0, 0.142474},
                        {12, 24, 0.291242, 0.708758},
                        {10, 16, 0.354346, 0.848016},
                        {20, 24, 0.626158, 0.952646}};
  for (const Case& c : cases) {
    const SuccessProbability p =
        EstimateSuccessProbability(Successes(c.x, c.n), "montecarlo", Mission(), true, "");
    EXPECT_EQ(p.successes, c.x);
    EXPECT_NEAR(p.lower_95, c.lower, kSixDecimals) << c.x << " of " << c.n;
    EXPECT_NEAR(p.upper_95, c.upper, kSixDecimals) << c.x << " of " << c.n;
  }
  // The numbers, and x = 0's closed form 1 − (α/2)^(1/n).
  const SuccessProbability none =
      EstimateSuccessProbability(Successes(0, 24), "montecarlo", Mission(), true, "");
  EXPECT_NEAR(none.upper_95, 0.1425, kFourDecimals);
  EXPECT_NEAR(none.upper_95, 1.0 - std::pow(0.025, 1.0 / 24.0), 1e-10);
  const SuccessProbability half =
      EstimateSuccessProbability(Successes(12, 24), "montecarlo", Mission(), true, "");
  EXPECT_NEAR(half.lower_95, 0.2912, kFourDecimals);
  EXPECT_NEAR(half.upper_95, 0.7088, kFourDecimals);
  EXPECT_EQ(SuccessProbabilityText(half),
            "P(success) = 0.50 [0.29, 0.71] over 24 Monte Carlo cases");
}

}  // namespace
}  // namespace tumbledock::feasibility
