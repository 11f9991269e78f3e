// The wheel-momentum threshold and early stop of sim::SimulationSettings, and the equivalence the
// worst-case search rests on (search/worst_case.h): a run with envelope H_max saturates iff the
// same run with the envelope lifted exceeds H_max, at the lifted run's first crossing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/simulation.h"
#include "study/study.h"

namespace tumbledock {
namespace {

using nlohmann::json;

// Paper nominal case; with H_max = 0.5 N·m·s its wheels saturate within the first minute.
json SaturatingStudy() {
  return json::parse(R"({
    "schema_version": 1, "kind": "simulation", "name": "test-saturating",
    "debris": {"inertia_kg_m2": [1.1, 1.1, 1.1], "spin_deg_s": [10, -10, 20]},
    "chaser": {"misalignment": {"magnitude_mm": 2, "direction_C": [1, 1, 1]}},
    "actuators": {"wheel_momentum_max_Nms": 0.5},
    "control": {"mode": "sdre", "rate_hz": 10},
    "simulation": {"duration_s": 120, "output_step_s": 1}
  })");
}

sim::RunMetrics RunSpec(const study::SimulationSpec& spec) {
  const dynamics::Plant plant(spec.plant);
  return sim::Simulate(plant, study::InitialPlantState(spec, plant),
                       study::MakeControlLaw(spec, plant), spec.settings);
}

constexpr double kHmax = 0.5;

TEST(WheelMomentumEvents, LiftedRunFirstCrossingIsTheLimitedRunsSaturationTime) {
  const study::Study s = study::LoadStudyFromJson(SaturatingStudy(), "test");
  const sim::RunMetrics limited = RunSpec(s.simulation);
  ASSERT_TRUE(limited.saturated);

  study::SimulationSpec lifted = s.simulation;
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
  const study::Study s = study::LoadStudyFromJson(SaturatingStudy(), "test");
  study::SimulationSpec lifted = s.simulation;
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
  const study::Study s = study::LoadStudyFromJson(doc, "test");
  study::SimulationSpec spec = s.simulation;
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

}  // namespace
}  // namespace tumbledock
