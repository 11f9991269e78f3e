// The remedies table and the verdict sentence (feasibility/remedies.h, verdict_sentence.h) on a
// hand-made body of evidence and a hand-made boundary: every value worked out by hand below.
#include "feasibility/remedies.h"

#include <gtest/gtest.h>

#include "feasibility/verdict_sentence.h"

namespace tumbledock::feasibility {
namespace {

using nlohmann::json;

// value / (1 − m) and the relative changes are a division or two of exact decimals: a few ulp.
constexpr double kArithmeticTolerance = 1e-12;

json Line(long index, bool captured, double momentum) {
  return json{{"index", index},
              {"status", captured ? "ok" : "not_captured"},
              {"parameters", {{"debris_spin_deg_s", 5.0}}},
              {"metrics",
               {{"captured", captured},
                {"capture_time_s", captured ? json(300.0) : json(nullptr)},
                {"peak_wheel_momentum", momentum},
                {"peak_wheel_torque", 0.08},
                {"peak_thrust", 5.0},
                {"delta_v", 5.0},
                {"riccati_failures", 0}}}};
}

/// H_max 1.0, τ 0.1, F 10, Δv 20, capture 600 s: only the wheel momentum (1.3) is short.
struct Fixture {
  std::vector<EvidenceRecord> evidence;
  Capacities capacities;
  RequirementTable table;
  WheelRecommendation wheel;
  BoundarySummary boundary;
  explicit Fixture(bool one_not_captured = false) {
    evidence = {FromCampaignRecord(Line(0, true, 0.7), "montecarlo", false),
                FromCampaignRecord(Line(1, true, 1.3), "montecarlo", false)};
    if (one_not_captured) {
      evidence.push_back(FromCampaignRecord(Line(2, false, 0.4), "montecarlo", false));
    }
    capacities.wheel_momentum = 1.0;
    capacities.wheel_torque = 0.1;
    capacities.thrust_per_axis = 10.0;
    capacities.capture_time = 600.0;
    capacities.delta_v = 20.0;
    table = BuildRequirementTable(evidence, capacities);
    wheel = RecommendWheel(evidence, 1.2);
    // ω_crit falls with the misalignment; the 3 mm point's check still finds a counterexample.
    boundary.misalignment_is_coordinate = true;
    boundary.wheel_momentum_max = 1.0;
    const double misalignment[] = {0.0, 1.0, 2.0, 3.0};
    const double spin[] = {12.0, 9.0, 6.0, 3.0};
    for (int i = 0; i < 4; ++i) {
      BoundaryPointSummary p;
      p.index = i;
      p.label = "boundary point " + std::to_string(i);
      p.misalignment_mm = misalignment[i];
      p.critical_spin_deg_s = spin[i];
      p.status = "converged";
      p.verified = i < 3;
      p.verification = i < 3 ? "no saturating member" : "counterexample";
      boundary.points.push_back(p);
    }
  }
  RemedyInputs Inputs() const {
    RemedyInputs in;
    in.table = &table;
    in.margin_required = 0.1;
    in.current = capacities;
    in.wheel = &wheel;
    WheelVerification ok;
    ok.verified = true;
    ok.captured = true;
    in.exact_wheel_momentum_case = ok;
    in.boundary = &boundary;
    in.spin_max_deg_s = {8.0, "search set"};
    in.misalignment_max_mm = {2.0, "search set"};
    return in;
  }
};

const Remedy& RowOf(const Remedies& r, const std::string& name) {
  for (const Remedy& row : r.rows) {
    if (row.remedy == name) return row;
  }
  throw std::runtime_error("no row " + name);
}

TEST(Remedies, EveryRowFromTheEvidenceAndTheBoundary) {
  const Fixture f;
  const Remedies r = FindRemedies(f.Inputs());
  ASSERT_EQ(r.rows.size(), 6u);

  const Remedy& h = RowOf(r, "wheel_momentum");
  EXPECT_DOUBLE_EQ(*h.value, 1.3);  // the largest captured demand
  EXPECT_NEAR(*h.value_with_margin, 1.3 / 0.9, kArithmeticTolerance);
  EXPECT_NEAR(*h.RelativeChange(), 1.3 / 0.9 - 1.0, kArithmeticTolerance);
  EXPECT_EQ(h.verified, true);
  EXPECT_EQ(h.feasible_after, true);
  EXPECT_NE(h.found_by.find("montecarlo case 1"), std::string::npos) << h.found_by;

  // Spin: the smallest ω_crit within 2 mm (the 2 mm point, 6 deg/s), not the 3 mm point's 3.
  const Remedy& w = RowOf(r, "debris_spin_max");
  EXPECT_DOUBLE_EQ(*w.value, 6.0);
  EXPECT_NEAR(*w.RelativeChange(), (8.0 - 6.0) / 8.0, kArithmeticTolerance);
  EXPECT_EQ(w.verified, true);
  EXPECT_NE(w.found_by.find("boundary point 2"), std::string::npos) << w.found_by;

  // Misalignment: ω_crit ≥ 8 at 0 and 1 mm, not at 2 mm: the tolerance is 1 mm.
  const Remedy& m = RowOf(r, "misalignment_max");
  EXPECT_DOUBLE_EQ(*m.value, 1.0);
  EXPECT_EQ(m.verified, true);
  EXPECT_NE(m.found_by.find("boundary point 2"), std::string::npos) << m.found_by;

  // Thrust and Δv are already sufficient: no change needed, not re-simulated.
  const Remedy& thrust = RowOf(r, "thrust_per_axis");
  EXPECT_NEAR(*thrust.value_with_margin, 5.0 / 0.9, kArithmeticTolerance);
  EXPECT_LT(*thrust.RelativeChange(), 0.0);
  EXPECT_FALSE(thrust.verified.has_value());
  EXPECT_EQ(thrust.feasible_after, false);  // the wheel momentum stays short

  // Cheapest: the spin restriction (25 %) before the wheel (44 %) and the misalignment (50 %).
  ASSERT_TRUE(r.cheapest.has_value());
  EXPECT_EQ(r.rows[*r.cheapest].remedy, "debris_spin_max");
  EXPECT_EQ(r.cheapest_text, "debris spin at most 6 deg/s (now 8)");
  const json j = r.ToJson();
  EXPECT_EQ(j["cheapest"], "debris_spin_max");
  EXPECT_FALSE(j["rows"][0].contains("reason"));
}

TEST(Remedies, AContradictedBoundaryPointIsNotACheapestRemedy) {
  Fixture f;
  f.boundary.points[2].verified = false;  // the point that sets the spin
  const Remedies r = FindRemedies(f.Inputs());
  EXPECT_EQ(RowOf(r, "debris_spin_max").verified, false);
  EXPECT_EQ(RowOf(r, "debris_spin_max").feasible_after, false);
  EXPECT_EQ(r.rows[*r.cheapest].remedy, "wheel_momentum");
  // The torque already suffices: the wheel keeps it.
  EXPECT_EQ(r.cheapest_text, "a 1.44 N·m·s wheel (now 1)");
}

TEST(Remedies, RowsThatCannotBeComputedStayWithAReason) {
  Fixture f;
  RemedyInputs in = f.Inputs();
  in.boundary = nullptr;
  in.boundary_missing = "the boundary part was skipped: disabled in /feasibility/parts";
  const Remedies r = FindRemedies(in);
  ASSERT_EQ(r.rows.size(), 6u);
  for (const char* name : {"debris_spin_max", "misalignment_max"}) {
    const Remedy& row = RowOf(r, name);
    EXPECT_FALSE(row.value.has_value()) << name;
    EXPECT_FALSE(row.feasible_after.has_value()) << name;
    EXPECT_EQ(row.reason, in.boundary_missing) << name;
    EXPECT_EQ(row.ToJson()["value"], nullptr);
  }
  EXPECT_EQ(r.rows[*r.cheapest].remedy, "wheel_momentum");

  // The boundary does not reach down to a misalignment whose ω_crit covers 20 deg/s.
  in = f.Inputs();
  in.spin_max_deg_s = {20.0, "search set"};
  const Remedy& m = RowOf(FindRemedies(in), "misalignment_max");
  EXPECT_FALSE(m.value.has_value());
  EXPECT_NE(m.reason.find("smallest misalignment (0 mm)"), std::string::npos) << m.reason;

  f.boundary.misalignment_is_coordinate = false;
  in = f.Inputs();
  EXPECT_NE(RowOf(FindRemedies(in), "misalignment_max").reason.find("not a coordinate"),
            std::string::npos);
  // Without the coordinate every point counts for the spin: the 3 mm point's 3 deg/s.
  EXPECT_DOUBLE_EQ(*RowOf(FindRemedies(in), "debris_spin_max").value, 3.0);
}

TEST(Remedies, ACaseThatDoesNotCaptureHasNoRemedy) {
  const Fixture f(/*one_not_captured=*/true);
  const Remedies r = FindRemedies(f.Inputs());
  for (const Remedy& row : r.rows) {
    if (row.value) {
      EXPECT_EQ(row.feasible_after, false) << row.remedy;
    }
  }
  EXPECT_FALSE(r.cheapest.has_value());
  EXPECT_EQ(r.cheapest_text, "none found (1 cases do not capture even with the limits lifted)");
}

// A requirement left marginal keeps the verdict marginal: the wheel alone is then no remedy.
// Thrust capacity 5.2 against a 5.0 demand: margin 0.038 < 0.1.
TEST(Remedies, AMarginalRequirementLeftMakesNoSingleRemedyFeasible) {
  Fixture f;
  f.capacities.thrust_per_axis = 5.2;
  f.table = BuildRequirementTable(f.evidence, f.capacities);
  const Remedies r = FindRemedies(f.Inputs());
  ASSERT_TRUE(r.rows[0].feasible_after.has_value());
  EXPECT_FALSE(*r.rows[0].feasible_after) << "wheel momentum, with thrust still marginal";
  ASSERT_TRUE(r.rows[4].feasible_after.has_value());
  EXPECT_FALSE(*r.rows[4].feasible_after) << "thrust, with the wheel still short";
  EXPECT_FALSE(r.cheapest.has_value());
}

// A controller that scales into the thrust limit and reached it hides the demand: no thrust
// remedy is named (feasible_after null), whatever the other rows.
TEST(Remedies, AThrustPeakAtALimitTheControllerScalesIntoNamesNoThrust) {
  Fixture f;
  f.capacities.thrust_per_axis = 5.0;  // the peak equals the limit
  f.table = BuildRequirementTable(f.evidence, f.capacities);
  RemedyInputs in = f.Inputs();
  in.thrust_lifted = false;
  const Remedies r = FindRemedies(in);
  EXPECT_EQ(r.rows[4].remedy, "thrust_per_axis");
  EXPECT_FALSE(r.rows[4].feasible_after.has_value());
  EXPECT_NE(r.rows[4].verification.find("the demand is unknown"), std::string::npos);
}

TEST(VerdictSentence, StatesVerdictProbabilityDriversAndTheCheapestRemedy) {
  const Fixture f;
  const Remedies remedies = FindRemedies(f.Inputs());
  SuccessProbability p;
  p.available = true;
  p.cases = 24;
  p.successes = 10;
  p.estimate = 10.0 / 24.0;
  p.lower_95 = 0.2211;
  p.upper_95 = 0.6336;
  EXPECT_EQ(VerdictSentence(Verdict::kInfeasible, false, p, {}, remedies),
            "Infeasible (normal confidence): P(success) = 0.42 [0.22, 0.63] over 24 Monte Carlo "
            "cases; drivers: not analysed (no sensitivity part); cheapest remedy: debris spin at "
            "most 6 deg/s (now 8).");
  const std::vector<Driver> drivers = {{"R_wheel", 0.05, std::nullopt},
                                       {"debris_spin_deg_s", 0.71, 0.6},
                                       {"misalignment_mm", 0.22, 0.1}};
  const std::string s = VerdictSentence(Verdict::kInfeasible, true, p, drivers, remedies);
  EXPECT_NE(s.find("Infeasible (low confidence): "), std::string::npos) << s;
  EXPECT_NE(s.find("main drivers: debris_spin_deg_s (S_T 0.71), misalignment_mm (S_T 0.22);"),
            std::string::npos)
      << s;
  EXPECT_EQ(s.find("R_wheel"), std::string::npos) << s;
  SuccessProbability none;
  none.reason = "the montecarlo part was skipped: disabled in /feasibility/parts";
  EXPECT_NE(
      VerdictSentence(Verdict::kFeasible, false, none, {}, remedies)
          .find("Feasible (normal confidence): P(success) not estimated (the montecarlo part"),
      std::string::npos);
}

}  // namespace
}  // namespace tumbledock::feasibility
