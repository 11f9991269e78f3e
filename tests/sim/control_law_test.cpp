// The runner owns the per-run controller memory (sim/simulation.h, ControlLaw): a law is a pure
// function of (t, state, previous step), so one law object, or copies of it, serve consecutive,
// interleaved and concurrent runs with exactly the numbers of a fresh law; and given the
// previous step the law warm-starts and reuses its gain as SdreController::Compute documents.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <thread>
#include <vector>

#include "core/constants.h"
#include "math/rotation.h"
#include "scenario/simulation_spec.h"
#include "sim/simulation.h"
#include "support/studies.h"

namespace tumbledock {
namespace {

using test_support::LoadTestStudy;
using test_support::NominalSimulationStudy;

// Warm start against a cold solve of the same CARE: both are the unique stabilising solution,
// the warm start stopping at a step ≤ 1e-14 of ‖P‖ (docs/riccati.md); 1e-12 leaves two decades.
constexpr double kWarmColdAgreement = 1e-12;  // relative to ‖P‖

// Bit for bit: the same doubles through the same operations.
void ExpectSameRun(const sim::RunMetrics& a, const sim::RunMetrics& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.captured, b.captured);
  EXPECT_EQ(a.capture_time, b.capture_time);
  EXPECT_EQ(a.end_time, b.end_time);
  EXPECT_EQ(a.peak_wheel_momentum, b.peak_wheel_momentum);
  EXPECT_EQ(a.peak_wheel_momentum_axes, b.peak_wheel_momentum_axes);
  EXPECT_EQ(a.delta_v, b.delta_v);
  EXPECT_EQ(a.peak_thrust, b.peak_thrust);
  EXPECT_EQ(a.peak_wheel_torque, b.peak_wheel_torque);
  EXPECT_EQ(a.final_distance, b.final_distance);
  EXPECT_EQ(a.final_wheel_momentum_C, b.final_wheel_momentum_C);
  EXPECT_EQ(a.control_steps, b.control_steps);
  EXPECT_EQ(a.riccati_failures, b.riccati_failures);
  EXPECT_EQ(a.riccati_fallbacks, b.riccati_fallbacks);
  EXPECT_EQ(a.riccati_warm_start_rejections, b.riccati_warm_start_rejections);
  EXPECT_EQ(a.max_riccati_residual, b.max_riccati_residual);
}

// The nominal approach and a second one for the same law (same plant and controller) from
// another start, so that its steps' P and gains are far from the nominal run's.
struct TwoApproaches {
  scenario::SimulationSpec spec = LoadTestStudy(NominalSimulationStudy()).simulation;
  dynamics::Plant plant{spec.plant};
  dynamics::PlantState nominal = scenario::InitialPlantState(spec, plant);
  dynamics::PlantState other = [this] {
    dynamics::PlantState s = nominal;
    s.w_DI_D = Vector3d(-15.0, 5.0, 10.0) * kDegToRad;
    s.r_CD_O = Vector3d(-80.0, 40.0, -30.0);
    s.v_CD_O = Vector3d(0.5, 0.0, -0.5);
    return s;
  }();
  sim::RunMetrics Fresh(const dynamics::PlantState& initial,
                        const sim::SimulationSettings& settings) const {
    return sim::Simulate(plant, initial, scenario::MakeControlLaw(spec, plant), settings);
  }
};

TEST(ControlLaw, OneLawForConsecutiveRunsGivesTheNumbersOfFreshLaws) {
  const TwoApproaches c;
  const sim::ControlLaw law = scenario::MakeControlLaw(c.spec, c.plant);
  const sim::RunMetrics other = sim::Simulate(c.plant, c.other, law, c.spec.settings);
  const sim::RunMetrics nominal = sim::Simulate(c.plant, c.nominal, law, c.spec.settings);
  const sim::RunMetrics again = sim::Simulate(c.plant, c.nominal, law, c.spec.settings);
  const sim::RunMetrics fresh = c.Fresh(c.nominal, c.spec.settings);
  ASSERT_TRUE(fresh.captured) << fresh.message;
  ExpectSameRun(nominal, fresh);
  ExpectSameRun(again, fresh);
  ExpectSameRun(other, c.Fresh(c.other, c.spec.settings));
}

TEST(ControlLaw, ACopyRunInsideARunChangesNeitherRun) {
  // At every sample (1 s) of the nominal run, a copy of its law runs a 0.3 s approach from the
  // other start. A law holding the run's memory would hand the nominal run's next step the
  // other approach's last step (its P as warm start, its gain to reuse).
  const TwoApproaches c;
  const sim::ControlLaw law = scenario::MakeControlLaw(c.spec, c.plant);
  const sim::ControlLaw copy = law;
  sim::SimulationSettings short_settings = c.spec.settings;
  short_settings.duration = 0.3;
  const sim::RunMetrics short_fresh = c.Fresh(c.other, short_settings);
  int inner_runs = 0;
  const sim::RunMetrics nominal =
      sim::Simulate(c.plant, c.nominal, law, c.spec.settings, [&](const sim::TrajectorySample&) {
        const sim::RunMetrics inner = sim::Simulate(c.plant, c.other, copy, short_settings);
        EXPECT_EQ(inner.peak_wheel_momentum, short_fresh.peak_wheel_momentum);
        EXPECT_EQ(inner.final_distance, short_fresh.final_distance);
        ++inner_runs;
      });
  const sim::RunMetrics fresh = c.Fresh(c.nominal, c.spec.settings);
  ASSERT_TRUE(fresh.captured) << fresh.message;
  EXPECT_GT(inner_runs, 100);
  ExpectSameRun(nominal, fresh);
}

TEST(ControlLaw, OneLawServesConcurrentRuns) {
  const TwoApproaches c;
  const sim::ControlLaw law = scenario::MakeControlLaw(c.spec, c.plant);
  const std::vector<const dynamics::PlantState*> starts = {&c.nominal, &c.other, &c.nominal,
                                                            &c.other};
  std::vector<sim::RunMetrics> runs(starts.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    threads.emplace_back([&, i] { runs[i] = sim::Simulate(c.plant, *starts[i], law, c.spec.settings); });
  }
  for (std::thread& t : threads) t.join();
  const sim::RunMetrics fresh_nominal = c.Fresh(c.nominal, c.spec.settings);
  const sim::RunMetrics fresh_other = c.Fresh(c.other, c.spec.settings);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    SCOPED_TRACE(i);
    ExpectSameRun(runs[i], starts[i] == &c.nominal ? fresh_nominal : fresh_other);
  }
}

TEST(ControlLaw, WithoutAPreviousStepItStartsColdWithOneItWarmStartsAndReusesTheGain) {
  const TwoApproaches c;
  const sim::ControlLaw law = scenario::MakeControlLaw(c.spec, c.plant);
  // The state one control period into the nominal run.
  sim::SimulationSettings one_period = c.spec.settings;
  one_period.duration = one_period.control_period;
  one_period.output_step = one_period.control_period;
  std::vector<sim::TrajectorySample> samples;
  sim::Simulate(c.plant, c.nominal, law, one_period,
                [&](const sim::TrajectorySample& s) { samples.push_back(s); });
  ASSERT_EQ(samples.size(), 2u);
  const double t1 = samples[1].t;
  const dynamics::PlantState& s1 = samples[1].state;

  const control::ControlStep first = law(0.0, c.nominal, nullptr);
  ASSERT_TRUE(first.P_valid);
  ASSERT_TRUE(first.gain_valid);
  EXPECT_FALSE(first.P_change_valid);  // nothing to extrapolate from
  EXPECT_FALSE(first.care_warm_start_rejected);  // no warm start tried

  const control::ControlStep cold = law(t1, s1, nullptr);
  const control::ControlStep warm = law(t1, s1, &first);
  ASSERT_TRUE(cold.P_valid);
  ASSERT_TRUE(warm.P_valid);
  EXPECT_FALSE(cold.P_change_valid);
  EXPECT_FALSE(warm.care_warm_start_rejected);
  // The warm start ran (another path through the solver) and reached the same P.
  EXPECT_NE(warm.care_iterations, cold.care_iterations);
  EXPECT_LE((warm.P - cold.P).norm(), kWarmColdAgreement * cold.P.norm());
  std::cout << "warm vs cold: " << warm.care_iterations << " vs " << cold.care_iterations
            << " iterations, ‖ΔP‖/‖P‖ = " << (warm.P - cold.P).norm() / cold.P.norm() << "\n";
  // The step carries its change for the next warm start's extrapolation.
  ASSERT_TRUE(warm.P_change_valid);
  EXPECT_EQ(warm.P_change, Matrix12d(warm.P - first.P));
  // A pure function: the same arguments, the same step.
  const control::ControlStep warm_again = law(t1, s1, &first);
  EXPECT_EQ(warm_again.P, warm.P);
  EXPECT_EQ(warm_again.command.F_C, warm.command.F_C);
  EXPECT_EQ(warm_again.command.tau_w_C, warm.command.tau_w_C);

  // At a 180° attitude error no stabilising solution exists (sdre_controller_test): alone the law
  // commands the feedforward only; with a previous step it reuses that step's gain.
  dynamics::PlantState s180 = s1;
  s180.q_CI = math::QuaternionMultiply(Vector4d(1.0, 0.0, 0.0, 0.0), s1.q_DI);
  const control::ControlStep alone = law(t1, s180, nullptr);
  EXPECT_NE(alone.care_status, riccati::CareStatus::kSuccess);
  EXPECT_FALSE(alone.gain_valid);
  const control::ControlStep reused = law(t1, s180, &warm);
  EXPECT_NE(reused.care_status, riccati::CareStatus::kSuccess);
  EXPECT_TRUE(reused.gain_from_previous);
  EXPECT_EQ(reused.gain, warm.gain);
}

}  // namespace
}  // namespace tumbledock
