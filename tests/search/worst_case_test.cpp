// The worst-case search on the closed-loop docking, checked against independent references:
// random sampling of the same size, the physical lower bound of MODEL.md, the limited run's own
// saturation time (the envelope-lifted equivalence), determinism across thread counts, and the
// sizing's verification re-simulated with the recommended wheel (and a smaller one).
#include "search/worst_case.h"

#include <gtest/gtest.h>

#include "core/constants.h"
#include "search/sizing.h"
#include "study/study.h"
#include "support/studies.h"

namespace tumbledock::search {
namespace {

using nlohmann::json;

// The paper's spherical debris and chaser, shortened to 200 s so a search stays in seconds.
study::Study ShortStudy() {
  json study = test_support::NominalSimulationStudy("search-test");
  study["actuators"]["wheel_momentum_max_Nms"] = 1.0;
  study["control"]["sdre"]["R_wheel"] = 150;
  study["simulation"]["duration_s"] = 200;
  return test_support::LoadTestStudy(study);
}

constexpr double kSpinDegS = 10.0;

UncertainSet DirectionSet() {
  UncertainSet set;
  set.Fix("debris_spin_deg_s", {kSpinDegS});
  SearchParameter dir;
  dir.name = "debris_spin_direction";
  dir.shape = search::SearchShape::kDirection;
  set.parameters.push_back(dir);
  set.SetRange("misalignment_mm", 0.0, 5.0);
  return set;
}

WorstCaseSettings SmallBudget() {
  WorstCaseSettings s;
  s.optimiser.algorithm = "DIRECT_L";
  s.optimiser.max_evaluations = 16;
  s.optimiser.local_evaluations = 8;
  s.optimiser.local_starts = 2;
  return s;
}

TEST(WorstCase, DirectionCoordinatesHaveNoPoles) {
  const UncertainSet set = DirectionSet();
  EXPECT_EQ(set.Dimensions(), 4);
  const Box box = SearchBox(set);
  EXPECT_EQ(box.lower, (std::vector<double>{-1, -1, -1, 0}));
  // v/|v|: the poles (±z) and any other direction are reached the same way.
  const json at_pole = ParametersAt(set, {0, 0, -0.5, 1.0});
  EXPECT_EQ(at_pole["debris_spin_direction"], json({0.0, 0.0, -1.0}));
  const json general = ParametersAt(set, {0.3, 0.4, 0.0, 1.0});
  EXPECT_NEAR(general["debris_spin_direction"][0].get<double>(), 0.6, 1e-15);
  EXPECT_NEAR(general["debris_spin_direction"][1].get<double>(), 0.8, 1e-15);
  // The cube's centre has no direction: the base study's is kept.
  EXPECT_EQ(ParametersAt(set, {0, 0, 0, 1.0})["debris_spin_direction"], "base");
  EXPECT_EQ(ParametersAt(set, {0, 0, 0, 1.0})["debris_spin_deg_s"], kSpinDegS);
  UncertainSet empty;
  empty.Fix("debris_spin_deg_s", {5.0});
  EXPECT_THROW(SearchBox(empty), std::invalid_argument);
}

TEST(WorstCase, LiftedEvaluationGivesTheLimitedRunsSaturationTime) {
  const study::Study s = ShortStudy();
  UncertainSet set;
  set.SetRange("wheel_momentum_max_Nms", 0.2, 2.0);
  const std::vector<double> x = {0.4};  // H_max = 0.4 N·m·s: the nominal case saturates
  const PointOutcome lifted = EvaluatePoint(s.simulation, set, x, WorstCaseSettings{});
  ASSERT_TRUE(lifted.saturated);
  EXPECT_GT(lifted.peak_demanded_wheel_momentum, 0.4);
  const sim::RunMetrics limited = scenario::RunCase(SpecAt(s.simulation, set, x, true)).metrics;
  ASSERT_TRUE(limited.saturated);
  // Same trajectory until first contact; the two flags may differ by one RK4 step (an RK4 stage
  // inside that step can touch the envelope first): T_c / substeps = 0.1 s.
  EXPECT_NEAR(lifted.saturation_time, limited.saturation_time, 0.1 + 1e-12);
  EXPECT_LE(limited.peak_wheel_momentum, 0.4 * (1 + 1e-15));
}

TEST(WorstCase, BeatsRandomSamplingAndThePhysicalLowerBound) {
  const study::Study s = ShortStudy();
  const WorstCaseResult r = FindWorstCase(s.simulation, DirectionSet(), SmallBudget(), 3, 2);
  ASSERT_TRUE(r.random_worst.has_value());
  EXPECT_EQ(static_cast<long>(r.search.random.size()), r.evaluations);
  EXPECT_GE(r.peak_demanded_wheel_momentum, r.random_worst->peak_demanded_wheel_momentum);
  const double bound = PhysicalLowerBound(s.simulation.plant.chaser.inertia_C, kSpinDegS * kDegToRad);
  EXPECT_NEAR(bound, 2.2 * kSpinDegS * kDegToRad, 1e-12);  // I_C = 2.2·I3
  EXPECT_GE(r.peak_demanded_wheel_momentum, bound);
  EXPECT_EQ(r.parameters["debris_spin_deg_s"], kSpinDegS);
  EXPECT_FALSE(r.stop_reason.empty());
  EXPECT_EQ(r.worst.peak_demanded_wheel_momentum, r.peak_demanded_wheel_momentum);
}

TEST(WorstCase, SameSeedSameWorstPointForOneAndTwoThreads) {
  const study::Study s = ShortStudy();
  WorstCaseSettings settings = SmallBudget();
  settings.optimiser.random_comparison = false;
  settings.optimiser.algorithm = "CRS2";  // stochastic: seeded from the study seed
  const WorstCaseResult one = FindWorstCase(s.simulation, DirectionSet(), settings, 17, 1);
  const WorstCaseResult two = FindWorstCase(s.simulation, DirectionSet(), settings, 17, 2);
  EXPECT_EQ(one.x, two.x);
  EXPECT_EQ(one.peak_demanded_wheel_momentum, two.peak_demanded_wheel_momentum);
  EXPECT_EQ(one.evaluations, two.evaluations);
}

TEST(WorstCase, StopAtFirstSaturationEndsTheSearch) {
  const study::Study s = ShortStudy();
  WorstCaseSettings settings = SmallBudget();
  settings.optimiser.random_comparison = false;
  settings.stop_at_first_saturation = true;
  settings.stop_above_wheel_momentum = 0.3;  // and each run at the crossing
  scenario::SimulationSpec base = s.simulation;
  base.plant.limits.wheel_momentum = 0.3;
  const WorstCaseResult r = FindWorstCase(base, DirectionSet(), settings, 3, 2);
  EXPECT_TRUE(r.saturated);
  EXPECT_TRUE(r.search.history.back().detail["saturated"].get<bool>());
  EXPECT_NE(r.stop_reason.find("saturating point"), std::string::npos) << r.stop_reason;
  EXPECT_EQ(r.worst.status, "stopped_above_wheel_momentum");
}

TEST(Sizing, RecommendedWheelDoesNotSaturateAndASmallerOneDoes) {
  const study::Study s = ShortStudy();
  WorstCaseSettings settings = SmallBudget();
  settings.optimiser.random_comparison = false;
  search::SizingSpec sizing;
  sizing.margin = 1.2;
  const UncertainSet set = DirectionSet();
  const SizingResult z = SizeWheel(s.simulation, set, sizing, settings, 3, 2);
  EXPECT_FALSE(z.worst.worst.runaway);
  EXPECT_NEAR(z.recommended_wheel_momentum, 1.2 * z.required_wheel_momentum, 1e-12);
  // The verification is an independent run with the envelope ON.
  EXPECT_FALSE(z.verification.saturated);
  EXPECT_TRUE(z.verified);
  // With the recommended wheel the run is the envelope-lifted worst run itself (the envelope is
  // never touched), so it captures exactly when the worst case does.
  EXPECT_EQ(z.verification.captured, z.worst_case_captures);
  EXPECT_LE(z.verification.peak_wheel_momentum, z.required_wheel_momentum * (1 + 1e-9));
  // 10% below the requirement the same worst point must saturate (the sizing is tight).
  const sim::RunMetrics small = SimulateWithWheel(
      s.simulation, set, z.worst.x, 0.9 * z.required_wheel_momentum,
      1.2 * z.required_wheel_torque, true);
  EXPECT_TRUE(small.saturated);
}

}  // namespace
}  // namespace tumbledock::search

namespace tumbledock::search {
namespace {

// A runaway point scores above every non-runaway one (≤ cap), continuously at t_cap = T, and
// the sooner the run reaches the cap the larger its score (closed-form values).
TEST(RunawayObjective, RanksFasterRunawayAsWorseAndJoinsTheCapContinuously) {
  const double cap = 10.0;
  const double duration = 600.0;
  EXPECT_DOUBLE_EQ(RunawayObjective(cap, duration, duration), cap);
  EXPECT_DOUBLE_EQ(RunawayObjective(cap, 0.0, duration), 2.0 * cap);
  EXPECT_DOUBLE_EQ(RunawayObjective(cap, 150.0, duration), 17.5);
  EXPECT_GT(RunawayObjective(cap, 100.0, duration), RunawayObjective(cap, 200.0, duration));
  EXPECT_DOUBLE_EQ(RunawayObjective(cap, 700.0, duration), cap);  // clamped, never below cap
}

}  // namespace
}  // namespace tumbledock::search
