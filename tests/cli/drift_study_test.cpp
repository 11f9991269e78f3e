// End to end: `tumbledock run studies/uncontrolled-drift.json` writes a trajectory whose relative
// motion matches the closed-form truth (two independent Kepler orbits differenced in O).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/constants.h"
#include "csv.h"
#include "dynamics/kepler_orbit.h"
#include "run_tool.h"

namespace tumbledock::testing {
namespace {

using dynamics::KeplerOrbit;
using dynamics::OrbitElements;

// Issue 2's acceptance bound: relative position within 1 mm of the Kepler truth over one orbit.
constexpr double kPositionTolerance = 1e-3;  // [m]

TEST(DriftStudy, MatchesTwoKeplerOrbitsToOneMillimetre) {
  const std::string dir = FreshDir("drift");
  const ToolResult r =
      RunTool("run '" + SourcePath("studies/uncontrolled-drift.json") + "' --quiet --out '" + dir + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const nlohmann::json report = nlohmann::json::parse(ReadText(dir + "/report.json"));
  EXPECT_EQ(report.at("kind"), "simulation");
  EXPECT_EQ(report.at("result").at("status"), "ok");
  const nlohmann::json& orbit_json = report.at("study").at("orbit");

  OrbitElements debris;
  debris.semi_major_axis = orbit_json.at("semi_major_axis_m");
  debris.eccentricity = orbit_json.at("eccentricity");
  debris.inclination = orbit_json.at("inclination_deg").get<double>() * kDegToRad;
  debris.raan = orbit_json.at("raan_deg").get<double>() * kDegToRad;
  debris.argument_of_perigee = orbit_json.at("argument_of_perigee_deg").get<double>() * kDegToRad;
  debris.true_anomaly_at_epoch = orbit_json.at("true_anomaly_deg").get<double>() * kDegToRad;
  debris.mu = orbit_json.at("mu_m3_s2");
  const KeplerOrbit debris_orbit(debris);

  const Csv csv = ParseCsv(ReadText(dir + "/trajectory.csv"));
  const int t_col = csv.Column("t"), x_col = csv.Column("r_CD_O_x");
  ASSERT_GE(t_col, 0);
  ASSERT_GE(x_col, 0);
  ASSERT_GT(csv.rows.size(), 500u);
  EXPECT_NEAR(csv.rows.back()[t_col], debris_orbit.period(), 0.1);  // one orbit, on the 10 Hz grid

  // The chaser's own orbit from its initial inertial state.
  const dynamics::OrbitState d0 = debris_orbit.StateAt(0.0);
  const Vector3d r0_O(csv.rows[0][x_col], csv.rows[0][x_col + 1], csv.rows[0][x_col + 2]);
  const int v_col = csv.Column("v_CD_O_x");
  const Vector3d v0_O(csv.rows[0][v_col], csv.rows[0][v_col + 1], csv.rows[0][v_col + 2]);
  const Matrix3d R_IO = d0.R_OI.transpose();
  const Vector3d r_C = d0.r_I + R_IO * r0_O;
  const Vector3d v_C = d0.v_I + R_IO * (v0_O + d0.w_OI_O().cross(r0_O));
  const KeplerOrbit chaser_orbit(KeplerOrbit::CartesianToElements(r_C, v_C, debris.mu));

  double max_error = 0.0;
  for (const std::vector<double>& row : csv.rows) {
    const double t = row[t_col];
    const dynamics::OrbitState d = debris_orbit.StateAt(t);
    const Vector3d truth_O = d.R_OI * (chaser_orbit.StateAt(t).r_I - d.r_I);
    const Vector3d simulated_O(row[x_col], row[x_col + 1], row[x_col + 2]);
    max_error = std::max(max_error, (simulated_O - truth_O).norm());
  }
  RecordProperty("max_position_error_m", std::to_string(max_error));
  std::cout << "drift study: max |r_sim - r_Kepler| = " << max_error << " m over "
            << csv.rows.size() << " samples\n";
  EXPECT_LT(max_error, kPositionTolerance);
}

}  // namespace
}  // namespace tumbledock::testing
