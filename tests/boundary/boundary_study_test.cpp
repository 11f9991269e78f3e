// The boundary study on the real closed-loop model, kept small (a short approach, a 1-D design,
// a small inner search): the root search finds sign changes, the fit goes through the points
// and runs just inside / just outside the fitted surface are classified correctly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "boundary/boundary_study.h"
#include "report/boundary_output.h"
#include "study/study.h"

namespace tumbledock::boundary {
namespace {

using nlohmann::json;

/// Spherical debris, H_max = 1 N·m·s, misalignment 0..4 mm (above ≈ 6 mm the approach impulse alone saturates) along the
/// default direction; the inner search takes the worst spin direction. 150 s covers the
/// attitude acquisition (the tracking peak) and part of the misalignment's secular load; the
/// boundary is that of this shorter mission, which is all the test needs.
json SmallStudy() {
  return json::parse(R"({
    "schema_version": 1, "kind": "boundary", "name": "boundary-test", "seed": 3,
    "debris": {"inertia_kg_m2": [1.1, 1.1, 1.1], "spin_deg_s": [10, -10, 20]},
    "actuators": {"wheel_momentum_max_Nms": 1.0},
    "control": {"sdre": {"weights": "paper"}},
    "simulation": {"duration_s": 150},
    "search": {
      "uncertain": {"debris_spin_direction": {"range": "sphere"}},
      "optimiser": {"algorithm": "DIRECT_L", "local_algorithm": "none", "max_evaluations": 12,
                    "random_comparison": false}
    },
    "boundary": {
      "coordinates": {"misalignment_mm": {"min": 0, "max": 4, "points": 4}},
      "spin_deg_s": {"initial_lower": 8, "initial_upper": 26, "min": 0, "max": 60,
                     "tolerance": 0.05, "max_evaluations": 20},
      "fit": {"model": "tracking_plus_misalignment", "cv_folds": 0},
      "verification": {"points": 4, "refinement_rounds": 0,
                       "independent": {"samples": 24, "polishes": 1, "polish_evaluations": 15}}
    }
  })");
}

TEST(BoundaryStudy, FittedSurfaceSeparatesSaturatingFromSafeRuns) {
  const study::Study s = study::LoadStudyFromJson(SmallStudy(), "boundary-test.json");
  BoundaryOptions options;
  options.threads = 2;
  const BoundaryRun run = RunBoundaryStudy(s.BoundaryJob(), options);
  ASSERT_EQ(run.points.size(), 4u);
  for (const BoundaryPoint& p : run.points) {
    ASSERT_TRUE(p.HasRoot()) << p.error << " " << p.root.message;
    // A root is a sign change of the worst case: below it safe, above it saturating.
    EXPECT_LT(p.root.lower, p.root.upper);
    // The physical bound H_max/λ_max(I_C) = 26.04 deg/s cannot be exceeded (MODEL.md): the
    // tracking momentum alone reaches H_max there.
    EXPECT_LT(p.root.root, run.physical_bound_deg_s + 0.05);
  }
  // More misalignment, more wheel load: ω_crit falls along the design.
  EXPECT_GT(run.points.front().root.root, run.points.back().root.root);
  ASSERT_TRUE(run.fit.has_value()) << run.fit_message;
  EXPECT_TRUE(run.fit->converged) << run.fit->termination;
  ASSERT_EQ(run.verification_rounds.size(), 1u);  // refinement_rounds 0: the design's fit
  ASSERT_EQ(run.Verification().cases.size(), 8u);
  long correct = 0, ran = 0;
  for (const VerificationCase& c : run.Verification().cases) {
    ASSERT_TRUE(c.error.empty()) << c.error;
    ++ran;
    correct += c.correct;
  }
  // The issue's acceptance level.
  EXPECT_GE(static_cast<double>(correct) / ran, 0.95)
      << correct << " of " << ran << "; fit rms " << run.fit->rms_residual << " deg/s";
  const json result = report::BoundaryResultJson(s.BoundaryJob(), run, json::object());
  EXPECT_EQ(result["points"].size(), 4u);
  EXPECT_TRUE(result["points"][0]["omega_crit"].is_number());
  EXPECT_TRUE(result["fit"]["covariance"].is_array());
  EXPECT_TRUE(result["verification"]["correct_fraction"].is_number());
}

/// A surface that cannot be right (a constant through points from ≈ 21 to ≈ 6 deg/s) fails its
/// verification; refinement turns each failed verification point into a boundary point (its
/// root searched, warm-started from the saturating member found), fits again and verifies on
/// fresh points.
TEST(BoundaryStudy, RefinementAddsPointsWhereTheVerificationFailedAndVerifiesAfresh) {
  json doc = SmallStudy();
  doc["boundary"]["coordinates"]["misalignment_mm"]["points"] = 3;
  doc["boundary"]["fit"] = {{"model", "polynomial"}, {"degree", 0}, {"cv_folds", 0}};
  doc["boundary"]["verification"]["points"] = 3;
  doc["boundary"]["verification"]["refinement_rounds"] = 1;
  const study::Study s = study::LoadStudyFromJson(doc, "refinement.json");
  BoundaryOptions options;
  options.threads = 2;
  const BoundaryRun run = RunBoundaryStudy(s.BoundaryJob(), options);
  ASSERT_EQ(run.verification_rounds.size(), 2u);
  const VerificationRound& first = run.verification_rounds[0];
  const VerificationRound& second = run.verification_rounds[1];
  ASSERT_LT(first.correct, first.ran);  // the constant is wrong somewhere
  // One new point per verification point with a misclassified run, at its coordinates.
  std::vector<std::vector<double>> failed;
  for (const VerificationCase& c : first.cases) {
    if (!c.correct && (failed.empty() || failed.back() != c.coordinates)) failed.push_back(c.coordinates);
  }
  EXPECT_EQ(first.points_added, static_cast<long>(failed.size()));
  ASSERT_EQ(run.points.size(), 3u + failed.size());
  for (std::size_t k = 0; k < failed.size(); ++k) {
    const BoundaryPoint& p = run.points[3 + k];
    EXPECT_EQ(p.round, 1);
    EXPECT_EQ(p.coordinates, failed[k]);
    EXPECT_TRUE(p.HasRoot()) << p.root.message;
  }
  // The refit uses them; the second round verifies it on freshly drawn coordinates.
  ASSERT_TRUE(run.fit.has_value());
  EXPECT_EQ(run.fit->points, static_cast<int>(run.points.size()));
  EXPECT_EQ(second.fitted_points, run.fit->points);
  EXPECT_EQ(second.points_added, 0);
  for (const VerificationCase& c : second.cases) {
    for (const VerificationCase& d : first.cases) EXPECT_NE(c.coordinates, d.coordinates);
  }
  const json result = report::BoundaryResultJson(s.BoundaryJob(), run, json::object());
  EXPECT_EQ(result["verification"]["round"], 1);
  ASSERT_EQ(result["verification"]["rounds"].size(), 2u);
  EXPECT_EQ(result["verification"]["rounds"][0]["points_added"], first.points_added);
  EXPECT_EQ(result["verification"]["runs"], second.ran);
  EXPECT_EQ(result["points"].back()["added_in_round"], 1);
  // Every run is counted once.
  long simulations = 0;
  for (const BoundaryPoint& p : run.points) simulations += p.simulations;
  for (const VerificationRound& v : run.verification_rounds) {
    for (const VerificationCase& c : v.cases) simulations += c.outcome.simulations;
  }
  EXPECT_EQ(run.simulations, simulations);
}

TEST(BoundaryStudy, CensoredPointIsReportedNotFaked) {
  // With H_max = 5 N·m·s nothing saturates below 12 deg/s: the point is censored (above_range).
  json doc = SmallStudy();
  doc["actuators"]["wheel_momentum_max_Nms"] = 5.0;
  doc["boundary"]["coordinates"]["misalignment_mm"] = {{"min", 0}, {"max", 1}, {"points", 1}};
  doc["boundary"]["spin_deg_s"] = {{"initial_lower", 5}, {"initial_upper", 10}, {"min", 0},
                                   {"max", 12}, {"tolerance", 0.5}};
  doc["boundary"]["fit"] = {{"model", "polynomial"}, {"degree", 0}, {"cv_folds", 0}};
  doc["boundary"]["verification"] = {{"points", 0}};
  const study::Study s = study::LoadStudyFromJson(doc, "censored.json");
  BoundaryOptions options;
  const BoundaryRun run = RunBoundaryStudy(s.BoundaryJob(), options);
  ASSERT_EQ(run.points.size(), 1u);
  EXPECT_EQ(run.points[0].root.status, RootStatus::kAboveRange) << run.points[0].root.message;
  EXPECT_FALSE(run.fit.has_value());
  const json result = report::BoundaryResultJson(s.BoundaryJob(), run, json::object());
  EXPECT_TRUE(result["points"][0]["omega_crit"].is_null());
  EXPECT_EQ(result["points"][0]["status"], "above_range");
  EXPECT_EQ(result["fit"]["status"], "not_fitted");
}

}  // namespace
}  // namespace tumbledock::boundary
