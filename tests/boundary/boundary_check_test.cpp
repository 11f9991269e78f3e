// The boundary's answer must not be optimistic (issue 12): checked against a brute-force inner
// maximum (a dense grid of spin directions, no optimiser), and the independent check must catch a
// deliberately weakened inner search and correct its points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "boundary/boundary_study.h"
#include "report/boundary_output.h"
#include "boundary/point_search.h"
#include "core/constants.h"
#include "search/worst_case.h"
#include "study/study.h"

namespace tumbledock::boundary {
namespace {

using nlohmann::json;

/// Root tolerance of the studies below [deg/s].
constexpr double kSpinTolerance = 0.1;
/// Directions of the brute-force grid (Fibonacci sphere): ≈ 10° apart.
constexpr int kGridDirections = 400;
/// How far below the grid's ω_crit the search's may lie [deg/s]: the search may find a direction
/// between grid nodes that is worse than every node; measured differences on this study were
/// within 0.15 deg/s, so three root tolerances.
constexpr double kBetweenNodesAllowance = 3 * kSpinTolerance;

/// Spherical debris, 3 mm misalignment along a fixed oblique direction, H_max = 1 N·m·s, a 120 s
/// approach: the inner worst case is over the spin direction only (3 search coordinates).
json CheckStudy() {
  return json::parse(R"({
    "schema_version": 1, "kind": "boundary", "name": "boundary-check-test", "seed": 11,
    "debris": {"inertia_kg_m2": [1.1, 1.1, 1.1], "spin_deg_s": [10, -10, 20]},
    "chaser": {"misalignment": {"magnitude_mm": 3, "direction_C": [1, -2, 3]}},
    "actuators": {"wheel_momentum_max_Nms": 1.0},
    "control": {"sdre": {"weights": "paper"}},
    "simulation": {"duration_s": 120},
    "search": {
      "uncertain": {"debris_spin_direction": {"range": "sphere"}},
      "optimiser": {"algorithm": "DIRECT_L", "max_evaluations": 0, "screening": 24,
                    "local_algorithm": "BOBYQA", "local_starts": 2, "local_evaluations": 15,
                    "random_comparison": false}
    },
    "boundary": {
      "coordinates": {"misalignment_mm": {"min": 2.5, "max": 3.5, "points": 2}},
      "spin_deg_s": {"initial_lower": 5, "initial_upper": 25, "min": 0, "max": 60,
                     "tolerance": 0.1, "max_evaluations": 20},
      "fit": {"model": "polynomial", "degree": 1, "cv_folds": 0},
      "verification": {"points": 0,
                       "independent": {"samples": 32, "polishes": 2, "polish_evaluations": 15}}
    }
  })");
}

/// Unit vectors spread evenly over the sphere (golden-angle spiral).
std::vector<std::vector<double>> FibonacciDirections(int n) {
  std::vector<std::vector<double>> out;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    out.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return out;
}

struct GridRoot {
  double omega_crit = 0.0;
  std::vector<double> worst_direction;  ///< at the lowest saturating spin evaluated
};

/// ω_crit of point z with the inner maximum taken over the grid (every node simulated).
GridRoot BruteForceRoot(const study::Study& s, const std::vector<double>& z) {
  const std::vector<std::vector<double>> grid = FibonacciDirections(kGridDirections);
  search::WorstCaseSettings ws;
  ws.stop_above_wheel_momentum = s.boundary.wheel_momentum_max * (1.0 + s.boundary.stop_margin);
  GridRoot out;
  double lowest_saturating = 1e300;
  const RootResult r = FindSignChange(
      [&](double spin) {
        search::UncertainSet set = s.search.uncertain;
        set.Fix(s.boundary.coordinates[0].name, {z[0]});
        set.Fix("debris_spin_deg_s", {spin});
        std::vector<double> peak(grid.size());
#pragma omp parallel for schedule(dynamic, 4)
        for (long k = 0; k < static_cast<long>(grid.size()); ++k) {
          peak[static_cast<std::size_t>(k)] =
              search::EvaluatePoint(s.simulation, set, grid[static_cast<std::size_t>(k)], ws)
                  .peak_demanded_wheel_momentum;
        }
        const auto worst = std::max_element(peak.begin(), peak.end());
        const double f = *worst - s.boundary.wheel_momentum_max;
        if (f >= 0 && spin < lowest_saturating) {
          lowest_saturating = spin;
          out.worst_direction = grid[static_cast<std::size_t>(worst - peak.begin())];
        }
        return f;
      },
      s.boundary.spin);
  EXPECT_TRUE(r.HasRoot()) << r.message;
  out.omega_crit = r.root;
  return out;
}

TEST(BoundaryCheck, RootMatchesABruteForceInnerMaximumWithTheWorstDirectionOffTheAxes) {
  const study::Study s = study::LoadStudyFromJson(CheckStudy(), "boundary-check-test.json");
  BoundaryOptions options;
  options.threads = 2;
  const BoundaryRun run = RunBoundaryStudy(s.BoundaryJob(), options);
  ASSERT_EQ(run.points.size(), 2u);
  for (const BoundaryPoint& p : run.points) {
    ASSERT_TRUE(p.HasRoot()) << p.error << " " << p.root.message;
    const GridRoot g = BruteForceRoot(s, p.coordinates);
    // Planted off the axes and the centre: the worst spin direction is at least 20° from every
    // ±axis, so the axis points DIRECT samples first cannot be what finds it.
    ASSERT_EQ(g.worst_direction.size(), 3u);
    const double largest = std::max({std::abs(g.worst_direction[0]), std::abs(g.worst_direction[1]),
                                     std::abs(g.worst_direction[2])});
    EXPECT_LT(largest, std::cos(20.0 * kDegToRad))
        << "worst direction " << g.worst_direction[0] << " " << g.worst_direction[1] << " "
        << g.worst_direction[2];
    // Not optimistic: never above the grid's root (beyond the root tolerance) ...
    EXPECT_LE(p.root.root, g.omega_crit + kSpinTolerance)
        << "misalignment " << p.coordinates[0] << " mm: search " << p.root.root << ", grid "
        << g.omega_crit;
    // ... and not far below it either (the grid is dense).
    EXPECT_GE(p.root.root, g.omega_crit - kBetweenNodesAllowance)
        << "misalignment " << p.coordinates[0] << " mm: search " << p.root.root << ", grid "
        << g.omega_crit;
    EXPECT_TRUE(p.Verified());
  }
}

TEST(BoundaryCheck, WeakenedInnerSearchIsCaughtAndItsPointsCorrected) {
  study::Study s = study::LoadStudyFromJson(CheckStudy(), "boundary-check-test.json");
  // Three evaluations over three coordinates: the centre and two DIRECT boxes. The reader
  // refuses such a study; set in memory, it is what a weak search produces.
  s.search.optimiser.algorithm = "DIRECT_L";
  s.search.optimiser.screening = 0;
  s.search.optimiser.max_evaluations = 3;
  s.search.optimiser.local_algorithm = "none";
  BoundaryOptions options;
  options.threads = 2;
  const BoundaryRun run = RunBoundaryStudy(s.BoundaryJob(), options);
  ASSERT_EQ(run.points_checked, 2);
  EXPECT_GE(run.points_corrected, 1) << "the weak search's roots were not caught";
  for (const BoundaryPoint& p : run.points) {
    if (!p.Corrected()) continue;
    ASSERT_TRUE(p.HasRoot()) << p.root.message;
    EXPECT_TRUE(p.checks.front().counterexample);
    // The counterexample proves saturation at the checked spin, so the corrected root is below it.
    EXPECT_LT(p.root.root, p.checks.front().spin_deg_s + 1e-12);
    EXPECT_LT(p.root.root, p.uncorrected_roots.front());
    EXPECT_TRUE(p.Verified()) << "the corrected point still has a counterexample";
  }
  const json result = report::BoundaryResultJson(s.BoundaryJob(), run, json::object());
  EXPECT_EQ(result["independent_check"]["points_corrected"], run.points_corrected);
}

TEST(BoundaryCheck, NeighboursAreTheNearestPointsInScaledCoordinates) {
  boundary::BoundarySpec b;
  b.coordinates = {{"misalignment_mm", 0.0, 4.0, 5}, {"R_wheel", 100.0, 200.0, 2}};
  std::vector<BoundaryPoint> points(4);
  points[0].coordinates = {0.0, 100.0};
  points[1].coordinates = {1.0, 100.0};   // 0.25 away in scaled coordinates
  points[2].coordinates = {0.0, 200.0};   // 1.0 away
  points[3].coordinates = {4.0, 200.0};   // √2 away
  const std::vector<long> n = Neighbours(b, points, points[0].coordinates, 0);
  ASSERT_EQ(n.size(), 3u);
  EXPECT_EQ(n[0], 1);
  EXPECT_EQ(n[1], 2);
  EXPECT_EQ(n[2], 3);
}

TEST(BoundaryCheck, StreamSeedsDiffer) {
  EXPECT_NE(StreamSeed(1, 2, 3), StreamSeed(1, 2, 4));
  EXPECT_NE(StreamSeed(1, 2, 3), StreamSeed(1, 3, 3));
  EXPECT_NE(StreamSeed(1, 2, 3), StreamSeed(2, 2, 3));
  EXPECT_EQ(StreamSeed(1, 2, 3), StreamSeed(1, 2, 3));
}

}  // namespace
}  // namespace tumbledock::boundary
