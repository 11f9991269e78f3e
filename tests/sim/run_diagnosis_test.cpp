// Why a run did not capture (sim/run_diagnosis.h): each reason produced by a closed-loop run of
// the MODEL.md nominal case whose physics forces it, plus the fixed-memory trend windows and the
// law-reported limit path. Runs are the nominal SDRE loop (10 Hz, one RK4 step per period),
// ≈ 0.3–1 s of wall time each.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "control/sdre_controller.h"
#include "core/constants.h"
#include "sim/run_diagnosis.h"
#include "sim/simulation.h"
#include "support/nominal_case.h"

namespace tumbledock {
namespace {

using sim::NonCaptureReason;
using test_support::NominalInitialState;
using test_support::NominalPlantModel;

// The nominal case captures at ≈ 269 s (reports/paper-nominal); 400 s leaves margin.
constexpr double kCaptureDuration = 400.0;  // [s]
// A limit "far too small" is active on most steps: the grip point must be held by ≈ 6.5 N of
// thrust all the way, and the misalignment torque d×F (≈ 0.013 N·m) never stops; more than half
// of the steps leaves room for the initial transient in which the demand passes through zero.
constexpr double kMostSteps = 0.5;

struct Case {
  dynamics::PlantModel model = NominalPlantModel();
  control::SdreSettings sdre = control::DefaultSdreSettings(NominalPlantModel());
  sim::SimulationSettings run;
  Case() { run.duration = kCaptureDuration; }
};

sim::RunMetrics RunCase(const Case& c) {
  const dynamics::Plant plant(c.model);
  dynamics::PlantModel believed = c.model;
  const control::SdreController controller(believed, c.sdre);
  const sim::ControlLaw law = [&controller](double t, const dynamics::PlantState& state,
                                            const control::ControlStep* previous) {
    return controller.Compute(t, state, previous);
  };
  const sim::RunMetrics m = sim::Simulate(plant, NominalInitialState(plant), law, c.run);
  const sim::NonCaptureDiagnosis& d = m.diagnosis;
  std::printf("%s (%s): torque %.3f, thrust %.3f, momentum %.3f of %ld steps; demanded "
              "%.4g N·m, %.4g N; %s\n",
              sim::ToString(d.reason), sim::ToString(m.status), d.wheel_torque_fraction,
              d.thrust_fraction, d.wheel_momentum_fraction, d.steps,
              d.peak_demanded_wheel_torque, d.peak_demanded_thrust, d.message.c_str());
  return m;
}

TEST(RunDiagnosis, NominalCaptureHasNoReason) {
  const Case c;
  const double c_period = c.run.control_period;
  const sim::RunMetrics m = RunCase(c);
  ASSERT_TRUE(m.captured) << m.message;
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kNone);
  EXPECT_EQ(m.diagnosis.message, "");
  // No limits: nothing can be active; the demand is the applied command (the controller sets no
  // limit of its own), so the demanded peaks equal the applied ones exactly.
  EXPECT_EQ(m.diagnosis.wheel_torque_fraction, 0.0);
  EXPECT_EQ(m.diagnosis.thrust_fraction, 0.0);
  EXPECT_EQ(m.diagnosis.wheel_momentum_fraction, 0.0);
  EXPECT_EQ(m.diagnosis.peak_demanded_thrust, m.peak_thrust);
  EXPECT_EQ(m.diagnosis.peak_demanded_wheel_torque, m.peak_wheel_torque);
  // The fractions cover the approach [0, capture_time] only (not the 5 s dwell).
  EXPECT_EQ(m.diagnosis.steps, std::lround(m.capture_time / c_period));
  EXPECT_TRUE(m.diagnosis.distance.Converged());
}

TEST(RunDiagnosis, ThrustFarBelowTheHoldingForceIsTheThrustLimit) {
  // 1 N per axis against the ≈ 6.5 N that circling the debris' centre of mass needs.
  constexpr double kThrustLimit = 1.0;  // [N]
  Case c;
  c.model.limits.thrust_per_axis = kThrustLimit;
  const sim::RunMetrics m = RunCase(c);
  EXPECT_FALSE(m.captured);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kThrustLimit) << m.diagnosis.message;
  EXPECT_GT(m.diagnosis.thrust_fraction, kMostSteps);
  EXPECT_LE(m.peak_thrust, kThrustLimit);
  EXPECT_GT(m.diagnosis.peak_demanded_thrust, 6.0 * kThrustLimit);  // needs ≥ 6.5 N to hold
  EXPECT_FALSE(m.diagnosis.distance.Converged());
  EXPECT_NE(m.diagnosis.message.find("thrust limit"), std::string::npos);
  EXPECT_NE(m.diagnosis.message.find("grip distance"), std::string::npos);
  EXPECT_EQ(std::string(sim::ToString(m.diagnosis.reason)), "thrust_limit");
}

TEST(RunDiagnosis, TinyWheelTorqueIsTheWheelTorqueLimit) {
  // 10 mN·m per wheel: below the misalignment torque d×F ≈ 2 mm × 6.5 N = 13 mN·m the wheels must
  // absorb all the time, and 15× below the unlimited run's 0.148 N·m peak.
  constexpr double kTorqueLimit = 0.01;  // [N·m]
  Case c;
  c.model.limits.wheel_torque = kTorqueLimit;
  const sim::RunMetrics m = RunCase(c);
  EXPECT_FALSE(m.captured);
  EXPECT_EQ(m.status, sim::RunStatus::kNotCaptured);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kWheelTorqueLimit) << m.diagnosis.message;
  EXPECT_GT(m.diagnosis.wheel_torque_fraction, kMostSteps);
  EXPECT_LE(m.peak_wheel_torque, kTorqueLimit);
  EXPECT_GT(m.diagnosis.peak_demanded_wheel_torque, 10.0 * kTorqueLimit);
  EXPECT_FALSE(m.diagnosis.attitude.Converged());
}

TEST(RunDiagnosis, DivergenceWinsOverALimitAndTheMessageNamesTheLimit) {
  // 1 mN·m per wheel, clipped by the actuators (the controller unaware of it): the attitude loop
  // loses control and the run diverges (the state blows up within ≈ 160 s). Precedence: diverged
  // is the reason; the limit is named beside it. (Scaled into the limit by the controller, the
  // same run stays bounded: 256 m off at 400 s, a wheel_torque_limit.)
  Case c;
  c.model.limits.wheel_torque = 1e-3;
  c.sdre.scale_into_limits = false;
  const sim::RunMetrics m = RunCase(c);
  EXPECT_EQ(m.status, sim::RunStatus::kDiverged);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kDiverged);
  EXPECT_GT(m.diagnosis.wheel_torque_fraction, kMostSteps);
  EXPECT_NE(m.diagnosis.message.find("wheel torque limit active on"), std::string::npos)
      << m.diagnosis.message;
}

TEST(RunDiagnosis, SmallEnvelopeIsWheelMomentumSaturated) {
  // H_max = 0.1 N·m·s against |I_C·w_DI| ≈ 0.96 N·m·s needed to turn with the debris.
  Case c;
  c.model.limits.wheel_momentum = 0.1;
  const sim::RunMetrics m = RunCase(c);
  EXPECT_FALSE(m.captured);
  EXPECT_TRUE(m.saturated);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kWheelMomentumSaturated) << m.diagnosis.message;
  EXPECT_GT(m.diagnosis.wheel_momentum_fraction, kMostSteps);
}

TEST(RunDiagnosis, ShortTimeLimitWithShrinkingErrorsIsTimeLimitConverging) {
  // 150 s: the grip point is still ≈ metres away and closing (time constant ≈ 35 s).
  Case c;
  c.run.duration = 150.0;
  const sim::RunMetrics m = RunCase(c);
  EXPECT_FALSE(m.captured);
  EXPECT_EQ(m.status, sim::RunStatus::kNotCaptured);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kTimeLimitConverging) << m.diagnosis.message;
  EXPECT_FALSE(m.diagnosis.distance.Converged());
  EXPECT_EQ(m.diagnosis.distance.trend, sim::ErrorTrend::kShrinking);
  EXPECT_LT(m.diagnosis.distance.last_window_max,
            sim::kShrinkingRatio * m.diagnosis.distance.previous_window_max);
}

TEST(RunDiagnosis, PureFeedbackStallsIsNotConverging) {
  // Without the feedforward the grip point settles at a standing offset (capture_test): the
  // distance stops shrinking and no limit is set.
  Case c;
  c.sdre.feedforward = false;
  const sim::RunMetrics m = RunCase(c);
  EXPECT_FALSE(m.captured);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kNotConverging) << m.diagnosis.message;
  EXPECT_EQ(m.diagnosis.distance.trend, sim::ErrorTrend::kNotShrinking);
}

TEST(RunDiagnosis, DivergenceLimitBelowTheStartIsDiverged) {
  // The grip points start ≈ 115 m apart: a 1 m divergence limit ends the run at t = 0.
  Case c;
  c.run.divergence_distance = 1.0;
  const sim::RunMetrics m = RunCase(c);
  EXPECT_EQ(m.status, sim::RunStatus::kDiverged);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kDiverged);
  EXPECT_NE(m.diagnosis.message.find("diverged"), std::string::npos);
}

TEST(RunDiagnosis, EarlyStopIsStoppedAboveWheelMomentum) {
  Case c;
  c.run.stop_above_wheel_momentum = 0.5;  // the approach peaks at ≈ 2.4 N·m·s
  const sim::RunMetrics m = RunCase(c);
  EXPECT_EQ(m.status, sim::RunStatus::kStoppedAboveWheelMomentum);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kStoppedAboveWheelMomentum);
}

TEST(RunDiagnosis, NoLawIsUncontrolled) {
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  sim::SimulationSettings run;
  run.duration = 10.0;
  const sim::RunMetrics m = sim::Simulate(plant, NominalInitialState(plant), {}, run);
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kUncontrolled);
  EXPECT_EQ(m.diagnosis.steps, 0);
}

TEST(RunDiagnosis, LawReportedLimitsAndDemandsCount) {
  // A law that says it scaled its command into its own limits: the runner counts the flags (no
  // runner limit clips anything) and takes the demanded peak from demanded_command.
  const dynamics::PlantModel model = NominalPlantModel();
  const dynamics::Plant plant(model);
  const sim::ControlLaw law = [](double, const dynamics::PlantState&, const control::ControlStep*) {
    control::ControlStep step;
    step.command.tau_w_C = Vector3d(0.01, 0.0, 0.0);
    step.command.F_C = Vector3d(0.0, -1.0, 0.0);
    step.demanded_command.tau_w_C = Vector3d(0.03, 0.0, 0.0);
    step.demanded_command.F_C = Vector3d(0.0, -4.0, 0.0);
    step.wheel_torque_limited = true;
    step.thrust_limited = true;
    return step;
  };
  sim::SimulationSettings run;
  run.duration = 20.0;
  const sim::RunMetrics m = sim::Simulate(plant, NominalInitialState(plant), law, run);
  EXPECT_EQ(m.diagnosis.steps, 200);
  EXPECT_EQ(m.diagnosis.wheel_torque_fraction, 1.0);
  EXPECT_EQ(m.diagnosis.thrust_fraction, 1.0);
  EXPECT_EQ(m.diagnosis.peak_demanded_wheel_torque, 0.03);
  EXPECT_EQ(m.diagnosis.peak_demanded_thrust, 4.0);
  EXPECT_EQ(m.peak_wheel_torque, 0.01);
  // Equal fractions: the tie goes to the wheel torque (header order).
  EXPECT_EQ(m.diagnosis.reason, NonCaptureReason::kWheelTorqueLimit) << m.diagnosis.message;
}

TEST(TailMaxima, WindowsAreTheLastTenthsExactlyForShortRuns) {
  // 40 samples (no merge yet): windows are samples 37–40 and 33–36 (⌈40/10⌉ = 4 each).
  sim::TailMaxima t;
  for (int i = 1; i <= 40; ++i) t.Add({double(i), double(-i), 1.0, double(i % 7)});
  std::array<double, 4> last{}, previous{};
  ASSERT_TRUE(t.Windows(&last, &previous));
  EXPECT_EQ(last[0], 40.0);
  EXPECT_EQ(previous[0], 36.0);
  EXPECT_EQ(last[3], 5.0);      // 37..40 mod 7 = 2, 3, 4, 5
  EXPECT_EQ(previous[3], 6.0);  // 33..36 mod 7 = 5, 6, 0, 1
  EXPECT_EQ(last[2], previous[2]);
}

TEST(TailMaxima, DecayShrinksAndAPlateauDoesNotAfterManyMerges) {
  // 10 000 samples of e^{-t/35 s} at 10 Hz (a converging loop) and of a constant: the windows
  // (≈ 10 % = 100 s each) see a ratio e^{-100/35} ≈ 0.06 and exactly 1.
  sim::TailMaxima t;
  for (int k = 0; k < 10000; ++k) t.Add({std::exp(-0.1 * k / 35.0), 2.0, 0.0, 0.0});
  std::array<double, 4> last{}, previous{};
  ASSERT_TRUE(t.Windows(&last, &previous));
  EXPECT_LT(last[0], 0.1 * previous[0]);
  EXPECT_GT(last[0], 0.0);
  EXPECT_EQ(last[1], previous[1]);
  // The windows cover 10–14 % each: the last window's max is that at its first sample, between
  // e^{-0.9·1000/35} (exactly 10 %) and e^{-0.86·1000/35} (14 %).
  const double start_last = -std::log(last[0]) * 35.0 / 1000.0;  // fraction of the run elapsed
  EXPECT_GE(start_last, 0.86 - 1e-9);
  EXPECT_LE(start_last, 0.9 + 1e-9);
}

}  // namespace
}  // namespace tumbledock
