// The wheel-momentum threshold and early stop of sim::SimulationSettings, and the equivalence the
// worst-case search rests on (search/worst_case.h): a run with envelope H_max saturates iff the
// same run with the envelope lifted exceeds H_max, at the lifted run's first crossing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/simulation.h"
#include "study/study.h"
#include "support/studies.h"
#include "support/tolerances.h"

namespace tumbledock {
namespace {

using nlohmann::json;
using test_support::kHalfControlPeriod;
using test_support::LoadTestStudy;
using test_support::NominalSimulationStudy;
using test_support::RunSpec;

constexpr double kHmax = 0.5;  // [N·m·s]

// Paper nominal case; with H_max = 0.5 N·m·s its wheels saturate within the first minute.
json SaturatingStudy() {
  json study = NominalSimulationStudy("test-saturating");
  study["actuators"]["wheel_momentum_max_Nms"] = kHmax;
  study["simulation"]["duration_s"] = 120;
  return study;
}

TEST(WheelMomentumEvents, LiftedRunFirstCrossingIsTheLimitedRunsSaturationTime) {
  const study::Study s = LoadTestStudy(SaturatingStudy());
  const sim::RunMetrics limited = RunSpec(s.simulation);
  ASSERT_TRUE(limited.saturated);

  scenario::SimulationSpec lifted = s.simulation;
  lifted.plant.limits.wheel_momentum.reset();
  lifted.settings.wheel_momentum_threshold = kHmax;
  const sim::RunMetrics demand = RunSpec(lifted);
  EXPECT_FALSE(demand.saturated);
  ASSERT_TRUE(demand.threshold_exceeded);
  EXPECT_GT(demand.peak_wheel_momentum, kHmax);
  // Identical trajectories until the first contact; the limited run flags contact at the step end
  // whose |h_w| reaches H_max(1 − 1e-12), the lifted one at the first step end above H_max. An RK4
  // stage inside that step may already touch the envelope, so they may differ by one step h.
  const double h = s.simulation.settings.control_period / s.simulation.settings.integration_substeps;
  EXPECT_NEAR(demand.threshold_time, limited.saturation_time, h + 1e-12);
}

TEST(WheelMomentumEvents, EarlyStopEndsTheRunAtTheFirstCrossing) {
  const study::Study s = LoadTestStudy(SaturatingStudy());
  scenario::SimulationSpec lifted = s.simulation;
  lifted.plant.limits.wheel_momentum.reset();
  lifted.settings.wheel_momentum_threshold = kHmax;
  const sim::RunMetrics full = RunSpec(lifted);
  lifted.settings.stop_above_wheel_momentum = kHmax;
  const sim::RunMetrics stopped = RunSpec(lifted);
  EXPECT_EQ(stopped.status, sim::RunStatus::kStoppedAboveWheelMomentum) << stopped.message;
  EXPECT_EQ(std::string(sim::ToString(stopped.status)), "stopped_above_wheel_momentum");
  EXPECT_EQ(stopped.end_time, full.threshold_time);  // same arithmetic up to the crossing
  EXPECT_EQ(stopped.threshold_time, full.threshold_time);
  EXPECT_GT(stopped.peak_wheel_momentum, kHmax);
  EXPECT_LT(stopped.peak_wheel_momentum, full.peak_wheel_momentum);
  EXPECT_FALSE(stopped.captured);
}

TEST(WheelMomentumEvents, UnreachedThresholdChangesNothing) {
  json doc = SaturatingStudy();
  doc["simulation"]["duration_s"] = 20;
  const study::Study s = LoadTestStudy(doc);
  scenario::SimulationSpec spec = s.simulation;
  spec.plant.limits.wheel_momentum.reset();
  const sim::RunMetrics plain = RunSpec(spec);
  spec.settings.wheel_momentum_threshold = 100.0;
  spec.settings.stop_above_wheel_momentum = 100.0;
  const sim::RunMetrics watched = RunSpec(spec);
  EXPECT_FALSE(watched.threshold_exceeded);
  EXPECT_EQ(watched.status, plain.status);
  EXPECT_EQ(watched.peak_wheel_momentum, plain.peak_wheel_momentum);
  EXPECT_EQ(watched.end_time, plain.end_time);
}

// The paper's nominal case, wheels unlimited: it captures at ≈ 270 s, and the misalignment keeps
// loading the wheels during the 5 s confirmation dwell (2.43 → 2.45 N·m·s), which lets a limit sit
// between the peak until capture and the peak of the whole run.
json CapturingStudy() {
  json study = NominalSimulationStudy("test-capturing");
  study["simulation"]["output_step_s"] = 0.1;
  return study;
}

TEST(WheelMomentumEvents, ACrossingOnlyInTheConfirmationDwellNeitherStopsNorCounts) {
  const study::Study s = LoadTestStudy(CapturingStudy());
  const sim::RunMetrics plain = RunSpec(s.simulation);
  ASSERT_TRUE(plain.captured) << plain.message;
  ASSERT_GT(plain.post_capture_peak_wheel_momentum, plain.peak_wheel_momentum);
  const double limit = 0.5 * (plain.peak_wheel_momentum + plain.post_capture_peak_wheel_momentum);

  scenario::SimulationSpec watched = s.simulation;
  watched.settings.wheel_momentum_threshold = limit;
  watched.settings.stop_above_wheel_momentum = limit;
  const sim::RunMetrics m = RunSpec(watched);
  EXPECT_EQ(m.status, sim::RunStatus::kOk) << m.message;
  EXPECT_TRUE(m.captured);
  EXPECT_FALSE(m.threshold_exceeded);
  EXPECT_EQ(m.capture_time, plain.capture_time);
  EXPECT_EQ(m.end_time, plain.end_time);
  EXPECT_EQ(m.peak_wheel_momentum, plain.peak_wheel_momentum);
  EXPECT_EQ(m.post_capture_peak_wheel_momentum, plain.post_capture_peak_wheel_momentum);
  EXPECT_EQ(m.delta_v, plain.delta_v);
}

TEST(WheelMomentumEvents, ACrossingBeforeCaptureStillStopsTheRun) {
  const study::Study s = LoadTestStudy(CapturingStudy());
  const sim::RunMetrics plain = RunSpec(s.simulation);
  ASSERT_TRUE(plain.captured) << plain.message;
  // Just below the peak until capture: crossed in the approach.
  const double limit = plain.peak_wheel_momentum * (1.0 - 1e-4);
  scenario::SimulationSpec watched = s.simulation;
  watched.settings.wheel_momentum_threshold = limit;
  const sim::RunMetrics full = RunSpec(watched);
  EXPECT_TRUE(full.captured);
  ASSERT_TRUE(full.threshold_exceeded);
  EXPECT_LE(full.threshold_time, full.capture_time);
  watched.settings.stop_above_wheel_momentum = limit;
  const sim::RunMetrics stopped = RunSpec(watched);
  EXPECT_EQ(stopped.status, sim::RunStatus::kStoppedAboveWheelMomentum) << stopped.message;
  EXPECT_FALSE(stopped.captured);
  EXPECT_EQ(stopped.end_time, full.threshold_time);
  EXPECT_GT(stopped.peak_wheel_momentum, limit);
}

TEST(WheelMomentumEvents, ACrossingInADwellThatBreaksStopsTheRun) {
  // The crossing happens 0–1.5 s into the nominal dwell; a thrust kick 2 s into it breaks the
  // speed tolerance (20 N on 50 kg for 0.1 s: 4 cm/s against 5 mm/s), so the dwell never
  // confirms: the crossing was part of the approach and the run stops, at the crossing.
  const study::Study s = LoadTestStudy(CapturingStudy());
  const dynamics::Plant plant(s.simulation.plant);
  const dynamics::PlantState initial = scenario::InitialPlantState(s.simulation, plant);
  const test_support::RecordedRun recorded = test_support::RecordSpec(s.simulation);
  const sim::RunMetrics& plain = recorded.metrics;
  ASSERT_TRUE(plain.captured) << plain.message;
  const double t_c = plain.capture_time;
  const double t_kick = t_c + 2.0;
  double early_dwell_peak = 0.0;  // max |h_w| over (t_c, t_c + 1.5 s]
  for (const sim::TrajectorySample& x : recorded.samples) {
    if (x.t > t_c + kHalfControlPeriod && x.t <= t_c + 1.5) early_dwell_peak = std::max(early_dwell_peak, x.state.h_w_C.norm());
  }
  ASSERT_GT(early_dwell_peak, plain.peak_wheel_momentum);
  const double limit = 0.5 * (plain.peak_wheel_momentum + early_dwell_peak);

  scenario::SimulationSpec watched = s.simulation;
  watched.settings.wheel_momentum_threshold = limit;
  watched.settings.stop_above_wheel_momentum = limit;
  const sim::ControlLaw sdre = scenario::MakeControlLaw(watched, plant);
  const sim::ControlLaw kicked = [&](double t, const dynamics::PlantState& state,
                                     const control::ControlStep* previous) {
    control::ControlStep step = sdre(t, state, previous);
    if (std::abs(t - t_kick) < kHalfControlPeriod) step.command.F_C += Vector3d(20.0, 0.0, 0.0);
    return step;
  };
  const sim::RunMetrics m = sim::Simulate(plant, initial, kicked, watched.settings);
  EXPECT_EQ(m.status, sim::RunStatus::kStoppedAboveWheelMomentum) << m.message;
  EXPECT_FALSE(m.captured);
  EXPECT_GT(m.end_time, t_c);
  EXPECT_LE(m.end_time, t_c + 1.5);
  ASSERT_TRUE(m.threshold_exceeded);
  EXPECT_EQ(m.threshold_time, m.end_time);
  EXPECT_GT(m.peak_wheel_momentum, limit);
  EXPECT_LE(m.peak_wheel_momentum, early_dwell_peak);  // as at the crossing, not after the kick
}

}  // namespace
}  // namespace tumbledock
