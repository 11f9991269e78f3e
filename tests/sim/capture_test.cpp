// Closed-loop capture of the MODEL.md nominal case with the default weights (Q = I12,
// R = diag(150·I3, R_F·I3)), 10 Hz zero-order hold, RK4 of the truth plant (sim::Simulate, two
// steps per period): the full controller (feedforward + SDRE feedback, misalignment compensated)
// captures; pure feedback leaves a standing offset and never captures (the debris' grip point
// keeps moving at x = 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/sdre_controller.h"
#include "core/constants.h"
#include "sim/simulation.h"
#include "support/nominal_case.h"

namespace tumbledock {
namespace {

using control::DefaultSdreSettings;
using control::SdreSettings;
using test_support::NominalInitialState;
using test_support::NominalPlantModel;

// The translational loop's time constant with R_F = kDefaultThrustWeight is ≈ 1/(ζ·ω_n) ≈ 35 s
// (docs/sdre.md): closing 115 m to 1 cm takes ≈ ln(1e4)·35 ≈ 330 s. Capture must come well
// within this limit.
constexpr double kCaptureDeadline = 600.0;  // [s]
// "A plausible few-newton level": the ≈ 6.5 N of circling the debris plus the approach.
constexpr double kMaxThrustAxis = 15.0;     // [N] per C axis
// Pure feedback: the grip point, left to drift by ≈ 0.13 m/s² at x = 0, stays this far away.
constexpr double kStandingOffset = 0.05;    // [m]

/// A run of sim::Simulate and what its metrics do not carry, from the samples at every control
/// instant (each with the command held from it until the next).
struct CaptureRun {
  sim::RunMetrics metrics;
  double peak_thrust_norm = 0.0;  ///< max |F_C| applied over the run [N]
  /// Over the last 10% of the run: min and max grip distance (a standing offset shows here) [m].
  double tail_min_distance = 1e300, tail_max_distance = 0.0;
};

/// The closed loop from the nominal initial state, until confirmed capture or kCaptureDeadline.
CaptureRun RunToDeadline(const dynamics::PlantModel& model, const SdreSettings& settings) {
  const dynamics::Plant plant(model);
  const control::SdreController controller(model, settings);
  const sim::ControlLaw law = [&controller](double t, const dynamics::PlantState& state,
                                            const control::ControlStep* previous) {
    return controller.Compute(t, state, previous);
  };
  sim::SimulationSettings run;
  run.duration = kCaptureDeadline;
  run.integration_substeps = 2;
  run.output_step = run.control_period;
  CaptureRun r;
  // The last sample's command is never held (the run ends there): a sample's command counts
  // once the next sample shows it was applied.
  double held_thrust = 0.0;
  r.metrics = sim::Simulate(plant, NominalInitialState(plant), law, run,
                            [&](const sim::TrajectorySample& s) {
                              r.peak_thrust_norm = std::max(r.peak_thrust_norm, held_thrust);
                              held_thrust = s.command.F_C.norm();
                              if (s.t < 0.9 * run.duration) return;
                              const double distance = s.points.r_pts_O.norm();
                              r.tail_min_distance = std::min(r.tail_min_distance, distance);
                              r.tail_max_distance = std::max(r.tail_max_distance, distance);
                            });
  return r;
}

TEST(Capture, FullControllerCapturesTheNominalCase) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  const CaptureRun run = RunToDeadline(model, DefaultSdreSettings(model));
  const sim::RunMetrics& r = run.metrics;
  std::printf("full controller: captured %d at %.1f s, peak |F_C,i| %.2f N (|F| %.2f N), "
              "peak |τ_w,i| %.3f N·m, peak |h_w| %.3f N·m·s, Δv %.2f m/s, CARE failures %d\n",
              r.captured ? 1 : 0, r.capture_time, r.peak_thrust, run.peak_thrust_norm,
              r.peak_wheel_torque, r.peak_wheel_momentum, r.delta_v, r.riccati_failures);
  std::printf("  final: distance %.3e m, speed %.3e m/s, attitude %.3e deg, rate %.3e deg/s\n",
              r.final_distance, r.final_speed, r.final_attitude_error * kRadToDeg,
              r.final_rate_error * kRadToDeg);
  EXPECT_NE(r.status, sim::RunStatus::kDiverged) << r.message;
  EXPECT_TRUE(r.captured) << "final distance " << r.final_distance << " m, speed "
                          << r.final_speed << " m/s, attitude "
                          << r.final_attitude_error * kRadToDeg << " deg, rate "
                          << r.final_rate_error * kRadToDeg << " deg/s";
  EXPECT_LT(r.capture_time, kCaptureDeadline);
  EXPECT_LT(r.peak_thrust, kMaxThrustAxis);
  EXPECT_EQ(r.riccati_failures, 0);
  std::printf("  wheel momentum at capture %.3f N·m·s (|I_C·w_DI| = %.3f: the rest is the "
              "misalignment torque's load)\n",
              r.final_wheel_momentum_C.norm(),
              (model.chaser.inertia_C * NominalInitialState(plant).w_DI_D).norm());
}

TEST(Capture, WithoutMisalignmentTheWheelsEndAtTheDebrisMomentum) {
  // No external torque: the chaser's total momentum stays zero, so once it turns with the debris
  // h_w = −I_C·w_CI and |h_w| = |I_C·w_DI| (MODEL.md's physical bound).
  const dynamics::PlantModel model = test_support::PlantModelWithoutMisalignment();
  const dynamics::Plant plant(model);
  const sim::RunMetrics r = RunToDeadline(model, DefaultSdreSettings(model)).metrics;
  ASSERT_TRUE(r.captured) << r.message;
  const double bound = (model.chaser.inertia_C * NominalInitialState(plant).w_DI_D).norm();
  // At capture the relative rate is < 0.05 deg/s: |Δh| ≤ |I_C|·0.05 deg/s ≈ 2e-3 N·m·s.
  const double tolerance = 2.2 * 0.05 * kDegToRad;
  EXPECT_NEAR(r.final_wheel_momentum_C.norm(), bound, tolerance);
  std::printf("no misalignment: captured at %.1f s, |h_w| %.4f vs |I_C·w_DI| %.4f, peak %.3f\n",
              r.capture_time, r.final_wheel_momentum_C.norm(), bound, r.peak_wheel_momentum);
}

TEST(Capture, PureFeedbackLeavesAStandingOffset) {
  const dynamics::PlantModel model = NominalPlantModel();
  SdreSettings settings = DefaultSdreSettings(model);
  settings.feedforward = false;
  const CaptureRun run = RunToDeadline(model, settings);
  const sim::RunMetrics& r = run.metrics;
  std::printf("pure feedback: captured %d, last 10%%: grip distance in [%.3f, %.3f] m, "
              "attitude %.3f deg, rate %.4f deg/s\n",
              r.captured ? 1 : 0, run.tail_min_distance, run.tail_max_distance,
              r.final_attitude_error * kRadToDeg, r.final_rate_error * kRadToDeg);
  EXPECT_NE(r.status, sim::RunStatus::kDiverged) << r.message;
  EXPECT_FALSE(r.captured);
  EXPECT_GT(run.tail_min_distance, kStandingOffset);
}

TEST(Capture, WarmStartedRiccatiReproducesTheColdRun) {
  // The warm start returns the same stabilising P as doubling to its tolerance (≈ 1e-14 of
  // ‖P‖); the closed loop is exponentially stable, so such perturbations do not grow and the
  // run's numbers agree far below anything reported. Bound: 6000 steps × 1e-14 ≈ 6e-11 per
  // quantity if every step's difference added up; 1e-9 leaves margin.
  constexpr double kRelativeAgreement = 1e-9;
  const dynamics::PlantModel model = NominalPlantModel();
  SdreSettings cold_settings = DefaultSdreSettings(model);
  cold_settings.warm_start = false;
  const CaptureRun warm = RunToDeadline(model, DefaultSdreSettings(model));
  const CaptureRun cold = RunToDeadline(model, cold_settings);
  const sim::RunMetrics& w = warm.metrics;
  const sim::RunMetrics& c = cold.metrics;
  ASSERT_TRUE(w.captured);
  ASSERT_TRUE(c.captured);
  EXPECT_EQ(w.capture_time, c.capture_time);
  EXPECT_EQ(w.riccati_failures, 0);
  const auto relative = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  EXPECT_LE(relative(w.peak_wheel_momentum, c.peak_wheel_momentum), kRelativeAgreement);
  EXPECT_LE(relative(warm.peak_thrust_norm, cold.peak_thrust_norm), kRelativeAgreement);
  EXPECT_LE(relative(w.delta_v, c.delta_v), kRelativeAgreement);
  EXPECT_LE((w.final_wheel_momentum_C - c.final_wheel_momentum_C).norm(),
            kRelativeAgreement * c.final_wheel_momentum_C.norm());
  std::printf("warm vs cold: peak |h_w| %.15g vs %.15g, Δv %.15g vs %.15g\n",
              w.peak_wheel_momentum, c.peak_wheel_momentum, w.delta_v, c.delta_v);
}

}  // namespace
}  // namespace tumbledock
