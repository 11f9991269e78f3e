// Closed-loop behaviour of the SDRE docking, checked against physics rather than golden numbers:
// the full controller captures, pure feedback cannot (the grip point moves at x = 0), the wheel
// momentum obeys the steady tracking law, and a saturated wheel never exceeds its envelope.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "math/rotation.h"
#include "sim/simulation.h"
#include "study/study.h"

namespace tumbledock {
namespace {

using nlohmann::json;

json NominalStudy() {
  return json::parse(R"({
    "schema_version": 1, "kind": "simulation", "name": "test-nominal",
    "debris": {"inertia_kg_m2": [1.1, 1.1, 1.1], "spin_deg_s": [10, -10, 20]},
    "chaser": {"misalignment": {"magnitude_mm": 2, "direction_C": [1, 1, 1]}},
    "control": {"mode": "sdre", "rate_hz": 10},
    "simulation": {"duration_s": 600, "output_step_s": 1}
  })");
}

struct RunOutput {
  sim::RunMetrics metrics;
  std::vector<sim::TrajectorySample> samples;
};

RunOutput Simulate(const json& document) {
  const study::Study s = study::LoadStudyFromJson(document, "test");
  const dynamics::Plant plant(s.simulation.plant);
  RunOutput run;
  run.metrics = sim::Simulate(plant, study::InitialPlantState(s.simulation, plant),
                              study::MakeControlLaw(s.simulation, plant), s.simulation.settings,
                              [&run](const sim::TrajectorySample& x) { run.samples.push_back(x); });
  return run;
}

TEST(ClosedLoop, FullControllerCapturesTheNominalCase) {
  const RunOutput run = Simulate(NominalStudy());
  EXPECT_EQ(run.metrics.status, sim::RunStatus::kOk) << run.metrics.message;
  EXPECT_TRUE(run.metrics.captured);
  EXPECT_LT(run.metrics.capture_time, 600.0);
  EXPECT_EQ(run.metrics.riccati_failures, 0);
  // Every step after the first started from the previous step's P, and every warm start
  // converged (the extrapolated guess is ≈ 6e-5 of ‖P‖ off: docs/sdre.md).
  EXPECT_EQ(run.metrics.riccati_warm_start_rejections, 0);
  // Every Riccati solve met the solver's acceptance residual.
  EXPECT_LT(run.metrics.max_riccati_residual, 1e-10);
  std::cout << "nominal: captured at " << run.metrics.capture_time << " s, peak |h_w| "
            << run.metrics.peak_wheel_momentum << " N m s\n";
}

TEST(ClosedLoop, ALawUsedForASecondRunStartsItCold) {
  // The SDRE law carries the previous step's Riccati solution as the next warm start. A second
  // run with the same law must not inherit the first run's last P: same study, same numbers,
  // bit for bit, as a fresh law (what reproducibility and `rerun` rely on).
  const study::Study s = study::LoadStudyFromJson(NominalStudy(), "test");
  const dynamics::Plant plant(s.simulation.plant);
  const dynamics::PlantState initial = study::InitialPlantState(s.simulation, plant);
  const sim::ControlLaw reused = study::MakeControlLaw(s.simulation, plant);
  sim::Simulate(plant, initial, reused, s.simulation.settings);
  const sim::RunMetrics second = sim::Simulate(plant, initial, reused, s.simulation.settings);
  const sim::RunMetrics fresh = sim::Simulate(
      plant, initial, study::MakeControlLaw(s.simulation, plant), s.simulation.settings);
  ASSERT_TRUE(fresh.captured);
  EXPECT_EQ(second.capture_time, fresh.capture_time);
  EXPECT_EQ(second.peak_wheel_momentum, fresh.peak_wheel_momentum);
  EXPECT_EQ(second.delta_v, fresh.delta_v);
  EXPECT_EQ(second.final_wheel_momentum_C, fresh.final_wheel_momentum_C);
  EXPECT_EQ(second.final_distance, fresh.final_distance);
}

TEST(ClosedLoop, PureFeedbackLeavesAStandingOffset) {
  json study = NominalStudy();
  study["control"]["sdre"]["feedforward"] = false;
  const RunOutput run = Simulate(study);
  EXPECT_FALSE(run.metrics.captured);
  // Holding the grip point takes ≈ 6.5 N; without feedforward only an error can produce it,
  // so the grip points stay apart by far more than the 1 cm capture tolerance.
  double min_late_distance = 1e9;
  for (const sim::TrajectorySample& s : run.samples) {
    if (s.t > 400.0) min_late_distance = std::min(min_late_distance, s.points.r_pts_O.norm());
  }
  std::cout << "pure feedback: grip distance after 400 s stays above " << min_late_distance
            << " m\n";
  EXPECT_GT(min_late_distance, 0.05);
}

TEST(ClosedLoop, WheelMomentumFollowsTheSteadyTrackingLaw) {
  // No misalignment: thrust exerts no torque, the chaser's total angular momentum stays at its
  // initial value H_I(0) (zero: at rest, empty wheels), and once the chaser tracks the debris
  // h_w_C = R_CI·H_I − I_C·w_CI_C (MODEL.md).
  json study = NominalStudy();
  study["chaser"]["misalignment"]["magnitude_mm"] = 0;
  study["simulation"]["stop_at_capture"] = false;
  study["simulation"]["duration_s"] = 450;
  const RunOutput run = Simulate(study);
  ASSERT_TRUE(run.metrics.captured) << run.metrics.message;
  const Matrix3d I_C = 2.2 * Matrix3d::Identity();
  const dynamics::PlantState& s0 = run.samples.front().state;
  const Vector3d H_I = math::RotationFromQuaternion(s0.q_CI).transpose() * (I_C * s0.w_CI_C + s0.h_w_C);
  // RK4 conserves the momentum to ~1e-11 relative over the run (dynamics tests); the law holds
  // to that level times the ≈ 1 N·m·s momentum.
  constexpr double kTrackingLawTolerance = 1e-8;  // [N·m·s]
  double max_error = 0.0;
  for (const sim::TrajectorySample& s : run.samples) {
    if (s.t < run.metrics.capture_time) continue;
    const Vector3d expected = math::RotationFromQuaternion(s.state.q_CI) * H_I - I_C * s.state.w_CI_C;
    max_error = std::max(max_error, (s.state.h_w_C - expected).norm());
  }
  std::cout << "tracking law: max |h_w − (R_CI·H − I_C·w)| = " << max_error << " N m s\n";
  EXPECT_LT(max_error, kTrackingLawTolerance);
  // And the tracked momentum is the physical bound |I_C·w_DI| (spherical chaser).
  const double bound = 2.2 * run.samples.back().state.w_DI_D.norm();
  EXPECT_NEAR(run.samples.back().state.h_w_C.norm(), bound, 1e-3 * bound);
}

TEST(ClosedLoop, SaturatedWheelNeverExceedsItsEnvelope) {
  json study = NominalStudy();
  study["actuators"]["wheel_momentum_max_Nms"] = 0.5;
  study["simulation"]["duration_s"] = 200;
  const RunOutput run = Simulate(study);
  EXPECT_TRUE(run.metrics.saturated);
  EXPECT_GT(run.metrics.saturation_time, 0.0);
  // The radial projection onto the ball is exact up to the rounding of one normalisation.
  constexpr double kEnvelope = 0.5 * (1.0 + 4e-16);
  EXPECT_LE(run.metrics.peak_wheel_momentum, kEnvelope);
  for (const sim::TrajectorySample& s : run.samples) EXPECT_LE(s.state.h_w_C.norm(), kEnvelope);
}

}  // namespace
}  // namespace tumbledock
