// Closed-loop behaviour of the SDRE docking, checked against physics rather than golden numbers:
// the full controller captures, pure feedback cannot (the grip point moves at x = 0), the wheel
// momentum obeys the steady tracking law, and a saturated wheel never exceeds its envelope.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "math/rotation.h"
#include "sim/simulation.h"
#include "study/study.h"
#include "support/studies.h"
#include "support/tolerances.h"

namespace tumbledock {
namespace {

using nlohmann::json;
using test_support::kHalfControlPeriod;
using test_support::NominalSimulationStudy;
using test_support::RecordedRun;
using test_support::RecordStudy;

TEST(ClosedLoop, FullControllerCapturesTheNominalCase) {
  const RecordedRun run = RecordStudy(NominalSimulationStudy());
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

// The nominal study sampled at every control instant (one RK4 step per period, so the observer
// sees every state the metrics see, and the command held over each step).
json EverySampleStudy() {
  json study = NominalSimulationStudy();
  study["simulation"]["output_step_s"] = 0.1;
  study["simulation"]["integration_substeps"] = 1;
  return study;
}

double MaxMomentumOf(const std::vector<sim::TrajectorySample>& samples, double from, double to) {
  double peak = 0.0;
  for (const sim::TrajectorySample& s : samples) {
    if (s.t > from && s.t <= to) peak = std::max(peak, s.state.h_w_C.norm());
  }
  return peak;
}

TEST(ClosedLoop, PeaksCoverTheApproachUntilCaptureNotTheConfirmationDwell) {
  const RecordedRun run = RecordStudy(EverySampleStudy());
  const sim::RunMetrics& m = run.metrics;
  ASSERT_TRUE(m.captured) << m.message;
  const double Tc = 0.1;                 // [s] 10 Hz
  constexpr double kChaserMass = 50.0;   // [kg] MODEL.md
  const double until_capture = m.capture_time + kHalfControlPeriod;
  // Independent of the metrics code: the trajectory samples themselves.
  const double samples_until_capture = MaxMomentumOf(run.samples, -1.0, until_capture);
  const double samples_whole_run = MaxMomentumOf(run.samples, -1.0, 1e9);
  double delta_v = 0.0, peak_thrust = 0.0, peak_torque = 0.0;
  for (const sim::TrajectorySample& s : run.samples) {
    if (s.t > m.capture_time - kHalfControlPeriod) continue;  // steps ending after capture_time
    delta_v += s.command.F_C.norm() / kChaserMass * Tc;
    peak_thrust = std::max(peak_thrust, s.command.F_C.cwiseAbs().maxCoeff());
    peak_torque = std::max(peak_torque, s.command.tau_w_C.cwiseAbs().maxCoeff());
  }
  std::cout << "nominal: capture at " << m.capture_time << " s, peak until capture "
            << m.peak_wheel_momentum << ", over the whole run (with the dwell) " << samples_whole_run
            << " N m s; delta-v " << m.delta_v << " m/s\n";
  // The same doubles through the same norm: equal, not close.
  EXPECT_EQ(m.peak_wheel_momentum, samples_until_capture);
  EXPECT_EQ(m.post_capture_peak_wheel_momentum, MaxMomentumOf(run.samples, until_capture, 1e9));
  // The dwell raises the peak in the nominal case (the misalignment keeps loading the wheels
  // while the grip point is held: ≈ 0.02 N·m·s over the 5 s); the reported peak excludes it.
  constexpr double kDwellLoad = 0.01;  // [N·m·s], half the nominal dwell's growth
  EXPECT_GT(samples_whole_run, m.peak_wheel_momentum + kDwellLoad);
  // The step metrics cover the steps ending at or before capture_time. The sum runs in the same
  // order as the simulation's; a few ulps of the ≈ 40 m/s total allow for a fused multiply.
  constexpr double kSumRounding = 1e-12;  // relative
  EXPECT_NEAR(m.delta_v, delta_v, kSumRounding * delta_v);
  EXPECT_EQ(m.peak_thrust, peak_thrust);
  EXPECT_EQ(m.peak_wheel_torque, peak_torque);
}

TEST(ClosedLoop, ADwellThatBreaksKeepsItsPeaks) {
  // First the nominal capture time t_c; then the same run with a 0.1 s thrust kick 2 s into that
  // dwell, which breaks the speed tolerance (20 N on 50 kg for 0.1 s: 4 cm/s against 5 mm/s).
  const RecordedRun nominal = RecordStudy(EverySampleStudy());
  ASSERT_TRUE(nominal.metrics.captured) << nominal.metrics.message;
  const double t_c = nominal.metrics.capture_time;
  const double t_kick = t_c + 2.0;

  const study::Study s = test_support::LoadTestStudy(EverySampleStudy());
  const dynamics::Plant plant(s.simulation.plant);
  const sim::ControlLaw sdre = scenario::MakeControlLaw(s.simulation, plant);
  const sim::ControlLaw kicked = [&](double t, const dynamics::PlantState& state,
                                     const control::ControlStep* previous) {
    control::ControlStep step = sdre(t, state, previous);
    if (std::abs(t - t_kick) < kHalfControlPeriod) step.command.F_C += Vector3d(20.0, 0.0, 0.0);
    return step;
  };
  RecordedRun run;
  run.metrics = sim::Simulate(plant, scenario::InitialPlantState(s.simulation, plant), kicked,
                              s.simulation.settings,
                              [&run](const sim::TrajectorySample& x) { run.samples.push_back(x); });
  const sim::RunMetrics& m = run.metrics;
  EXPECT_TRUE(!m.captured || m.capture_time > t_kick) << "the kick did not break the dwell";
  const double until = (m.captured ? m.capture_time : m.end_time) + kHalfControlPeriod;
  EXPECT_EQ(m.peak_wheel_momentum, MaxMomentumOf(run.samples, -1.0, until));
  // The broken dwell's samples count: the peak is above the unbroken run's peak until t_c.
  EXPECT_GE(m.peak_wheel_momentum, MaxMomentumOf(run.samples, t_c, t_kick));
  EXPECT_GT(m.peak_wheel_momentum, nominal.metrics.peak_wheel_momentum);
  std::cout << "kicked dwell: " << (m.captured ? "recaptured at " : "not captured, ended at ")
            << (m.captured ? m.capture_time : m.end_time) << " s, peak " << m.peak_wheel_momentum
            << " N m s (unbroken: " << nominal.metrics.peak_wheel_momentum << ")\n";
}

TEST(ClosedLoop, PureFeedbackLeavesAStandingOffset) {
  json study = NominalSimulationStudy();
  study["control"]["sdre"]["feedforward"] = false;
  const RecordedRun run = RecordStudy(study);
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
  json study = NominalSimulationStudy();
  study["chaser"]["misalignment"]["magnitude_mm"] = 0;
  study["simulation"]["stop_at_capture"] = false;
  study["simulation"]["duration_s"] = 450;
  const RecordedRun run = RecordStudy(study);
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
  json study = NominalSimulationStudy();
  study["actuators"]["wheel_momentum_max_Nms"] = 0.5;
  study["simulation"]["duration_s"] = 200;
  const RecordedRun run = RecordStudy(study);
  EXPECT_TRUE(run.metrics.saturated);
  EXPECT_GT(run.metrics.saturation_time, 0.0);
  // The radial projection onto the ball is exact up to the rounding of one normalisation.
  constexpr double kEnvelope = 0.5 * (1.0 + 4e-16);
  EXPECT_LE(run.metrics.peak_wheel_momentum, kEnvelope);
  for (const sim::TrajectorySample& s : run.samples) EXPECT_LE(s.state.h_w_C.norm(), kEnvelope);
}

}  // namespace
}  // namespace tumbledock
