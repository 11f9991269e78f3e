// The design kind (search/design.h) on the paper's spherical debris, where the closed-loop capture
// time scales as 1/s_t with the translation bandwidth scale (269 s at s_t = 1, 205 s at 1.3,
// 132 s at 2; sweep measured over spin 18–26 deg/s): a time limit the study's own weights miss must
// be met by a faster approach, the baseline must say the study's weights miss it, and the best
// weights given back to a fresh study as explicit numbers (computed here by hand from the paper's)
// must reproduce the design's worst case through the study reader and a plain simulation.
#include "search/design.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "study/study.h"
#include "support/studies.h"

namespace tumbledock::search {
namespace {

using nlohmann::json;

constexpr double kTimeLimitS = 240.0;  // below the 269 s of the paper's weights
constexpr double kPenaltyNms = 10.0;

json ShortStudyDocument() {
  json study = test_support::NominalSimulationStudy("design-test");
  study["chaser"]["misalignment"]["magnitude_mm"] = 0;
  study["simulation"]["duration_s"] = 300;
  return study;
}

UncertainSet SpinSet() {
  UncertainSet set;
  set.SetRange("debris_spin_deg_s", 18.0, 26.0);
  return set;
}

WorstCaseSettings SmallBudget() {
  WorstCaseSettings s;
  s.optimiser.algorithm = "DIRECT_L";
  s.optimiser.max_evaluations = 6;
  s.optimiser.local_evaluations = 4;
  s.optimiser.local_starts = 1;
  s.optimiser.random_comparison = false;
  return s;
}

DesignSpec TranslationDesign() {
  DesignSpec d;
  d.variables = {{"translation_bandwidth_scale", 0.8, 2.0}};
  d.capture_time_limit = kTimeLimitS;
  d.capture_penalty = kPenaltyNms;
  d.curve_points = 3;
  d.outer_evaluations = 3;
  return d;
}

const DesignResult& Result() {
  static const DesignResult r = [] {
    const study::Study s = test_support::LoadTestStudy(ShortStudyDocument());
    return OptimiseDesign(s.simulation, SpinSet(), TranslationDesign(), SmallBudget(), 5, 2);
  }();
  return r;
}

TEST(Design, ATimeLimitTheStudysWeightsMissIsMetByAFasterApproach) {
  const DesignResult& r = Result();
  ASSERT_TRUE(r.baseline.has_value());
  const DesignPoint& own = *r.baseline;
  EXPECT_EQ(own.values, std::vector<double>{1.0});
  // Every case of the baseline captures at ≈ 269 s, after the limit: all miss, full penalty.
  EXPECT_EQ(own.missed, own.cases);
  EXPECT_FALSE(own.CapturedInTime());
  EXPECT_DOUBLE_EQ(own.objective, own.worst.search.value + kPenaltyNms * 2.0);
  // The best design captures every case in time, which needs s_t ≥ 269/240 = 1.12.
  EXPECT_TRUE(r.best.CapturedInTime());
  EXPECT_EQ(r.best.missed, 0);
  EXPECT_GT(r.best.cases, 0);
  EXPECT_GT(r.best.values[0], 269.0 / kTimeLimitS);
  EXPECT_DOUBLE_EQ(r.best.objective, r.best.worst.search.value);
  ASSERT_TRUE(r.best.worst.worst.captured);
  EXPECT_LE(r.best.worst.worst.capture_time, kTimeLimitS);
  // The peak momentum is the attitude loop's, which s_t leaves alone: the worst peaks agree.
  EXPECT_NEAR(r.best.worst.peak_demanded_wheel_momentum, own.worst.peak_demanded_wheel_momentum,
              0.01 * own.worst.peak_demanded_wheel_momentum);
}

TEST(Design, TheBestWeightsGivenExplicitlyReproduceItsWorstCase) {
  const DesignResult& r = Result();
  const double s_t = r.best.values[0];
  const double spin_deg_s = r.best.worst.parameters["debris_spin_deg_s"].get<double>();
  // The paper's Q = I12, R = diag(150·I3, 100·I3) with the translation loop s_t times faster.
  json doc = ShortStudyDocument();
  json& sdre = doc["control"]["sdre"];
  sdre.erase("weights");
  json q = json::array(), rr = json::array();
  for (int i = 0; i < 12; ++i) q.push_back(i >= 9 ? 1.0 / (s_t * s_t) : 1.0);
  for (int i = 0; i < 6; ++i) rr.push_back(i >= 3 ? 100.0 / std::pow(s_t, 4) : 150.0);
  sdre["Q_diagonal"] = q;
  sdre["R_diagonal"] = rr;
  const double base = std::sqrt(10.0 * 10 + 10 * 10 + 20 * 20);
  doc["debris"]["spin_deg_s"] = {10 * spin_deg_s / base, -10 * spin_deg_s / base,
                                 20 * spin_deg_s / base};
  const sim::RunMetrics m = test_support::RunSpec(test_support::LoadTestStudy(doc).simulation);
  ASSERT_TRUE(m.captured);
  // Same weights to rounding (1/s² against (1/s)·1·(1/s)), same spin: the same run.
  EXPECT_NEAR(m.capture_time, r.best.worst.worst.capture_time, 0.1 + 1e-9);
  EXPECT_NEAR(m.peak_wheel_momentum, r.best.worst.peak_demanded_wheel_momentum,
              1e-6 * m.peak_wheel_momentum);
}

}  // namespace
}  // namespace tumbledock::search
