// Automatic weights in the closed loop (scenario/auto_weights.h, read from a study): the same
// scenario stated in scaled units gets weights that give the same closed-loop response — the test
// of a rule that derives the weights from the scenario's scales. The paper's fixed weights fail
// it (checked too, so the comparison has the power to fail).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "math/rotation.h"
#include "support/studies.h"

namespace tumbledock {
namespace {

using nlohmann::json;
using test_support::RecordedRun;

// The paper's nominal docking with capacities (0.2 N·m, 20 N) and automatic weights, 150 s.
json Scenario() {
  json s = test_support::NominalSimulationStudy("auto-weights");
  s["control"]["sdre"] = {{"weights", "auto"}};
  s["actuators"] = {{"wheel_torque_max_Nm", 0.2}, {"thrust_max_N", 20.0}};
  s["simulation"]["duration_s"] = 150;
  s["simulation"]["stop_at_capture"] = false;  // compare the hold after capture too
  s["chaser"]["mass_kg"] = 50;
  s["chaser"]["inertia_kg_m2"] = {2.2, 2.2, 2.2};
  return s;
}

// Masses ×λ: chaser mass and both inertias, and the capacities (forces and torques).
json ScaleMasses(json s, double lambda) {
  s["chaser"]["mass_kg"] = 50 * lambda;
  s["chaser"]["inertia_kg_m2"] = {2.2 * lambda, 2.2 * lambda, 2.2 * lambda};
  s["debris"]["inertia_kg_m2"] = {1.1 * lambda, 1.1 * lambda, 1.1 * lambda};
  s["actuators"] = {{"wheel_torque_max_Nm", 0.2 * lambda}, {"thrust_max_N", 20.0 * lambda}};
  return s;
}

// Lengths ×λ: positions, velocities, grip points, misalignment, inertias (λ²), the capacities
// (thrust λ, torque λ²) and the length tolerances; angles and time unchanged.
json ScaleLengths(json s, double lambda) {
  s["initial"]["position_m"] = {50 * lambda, 27 * lambda, 100 * lambda};
  s["initial"]["velocity_m_s"] = {0, -2 * lambda, 0};
  s["chaser"]["grip_point_m"] = {lambda, lambda, 0};
  s["debris"]["grip_point_m"] = {lambda, 0, lambda};
  s["chaser"]["misalignment"]["magnitude_mm"] = 2 * lambda;
  const double l2 = lambda * lambda;
  s["chaser"]["inertia_kg_m2"] = {2.2 * l2, 2.2 * l2, 2.2 * l2};
  s["debris"]["inertia_kg_m2"] = {1.1 * l2, 1.1 * l2, 1.1 * l2};
  s["actuators"] = {{"wheel_torque_max_Nm", 0.2 * l2}, {"thrust_max_N", 20.0 * lambda}};
  s["simulation"]["capture"] = {{"distance_m", 0.01 * lambda}, {"speed_m_s", 0.005 * lambda}};
  s["simulation"]["divergence_distance_m"] = 1e5 * lambda;
  return s;
}

struct Deviation {
  double attitude = 0.0;  // max |Δ attitude error| [rad]
  double rate = 0.0;      // max |Δ relative rate| [rad/s]
  double distance = 0.0;  // max |Δ grip distance| relative to the largest distance [-]
  double momentum = 0.0;  // max |Δ h_w| relative to the largest |h_w| [-]
};

// The response of b in a's units: b's lengths ÷ length_scale, b's momentum ÷ momentum_scale.
Deviation Compare(const RecordedRun& a, const RecordedRun& b, double length_scale,
                  double momentum_scale) {
  EXPECT_EQ(a.samples.size(), b.samples.size());
  const size_t n = std::min(a.samples.size(), b.samples.size());
  double max_distance = 0.0, max_momentum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    max_distance = std::max(max_distance, a.samples[i].points.r_pts_O.norm());
    max_momentum = std::max(max_momentum, a.samples[i].state.h_w_C.norm());
  }
  Deviation d;
  for (size_t i = 0; i < n; ++i) {
    const sim::TrajectorySample& x = a.samples[i];
    const sim::TrajectorySample& y = b.samples[i];
    d.attitude = std::max(d.attitude, std::abs(math::RotationAngle(x.q_CD) -
                                               math::RotationAngle(y.q_CD)));
    d.rate = std::max(d.rate, (x.w_CD_D - y.w_CD_D).norm());
    d.distance = std::max(d.distance,
                          (x.points.r_pts_O - y.points.r_pts_O / length_scale).norm() / max_distance);
    d.momentum = std::max(d.momentum,
                          (x.state.h_w_C - y.state.h_w_C / momentum_scale).norm() / max_momentum);
  }
  return d;
}

TEST(AutoWeights, MassScaledScenarioHasTheSameResponse) {
  const RecordedRun a = test_support::RecordStudy(Scenario());
  const RecordedRun b = test_support::RecordStudy(ScaleMasses(Scenario(), 10.0));
  ASSERT_GT(a.samples.size(), 100u);
  // The scaled loop is the same loop up to rounding (Q equal, R/λ², the same CARE in other
  // units): 1e-7 leaves the rounding of 1500 Riccati solves, integrated, far below it.
  const Deviation d = Compare(a, b, 1.0, 10.0);
  EXPECT_LT(d.attitude, 1e-7);
  EXPECT_LT(d.rate, 1e-7);
  EXPECT_LT(d.distance, 1e-7);
  EXPECT_LT(d.momentum, 1e-7);
}

TEST(AutoWeights, LengthScaledScenarioHasTheSameResponse) {
  const RecordedRun a = test_support::RecordStudy(Scenario());
  const RecordedRun b = test_support::RecordStudy(ScaleLengths(Scenario(), 10.0));
  // Not exact: the relative gravity is nonlinear in the separation, by ≈ 3·|ρ|/r_orbit ≈ 4e-4 of
  // its gravity-gradient terms at 1 km, themselves ≈ n²·|ρ| ≈ 1e-3 of the commanded
  // accelerations: 1e-4 of the largest distance bounds it with a decade to spare.
  const Deviation d = Compare(a, b, 10.0, 100.0);
  EXPECT_LT(d.attitude, 1e-5);
  EXPECT_LT(d.rate, 1e-6);
  EXPECT_LT(d.distance, 1e-4);
  EXPECT_LT(d.momentum, 1e-4);
}

TEST(AutoWeights, FixedWeightsDoNotScale) {
  // The same comparison with the paper's weights: a 10× heavier chaser with the same R responds
  // differently (its bandwidths fall by 10^(1/2)), so the checks above can fail.
  json a = Scenario();
  a["control"]["sdre"] = {{"weights", "paper"}};
  json b = ScaleMasses(a, 10.0);
  const Deviation d =
      Compare(test_support::RecordStudy(a), test_support::RecordStudy(b), 1.0, 10.0);
  EXPECT_GT(d.distance, 1e-2);
  EXPECT_GT(d.attitude, 1e-2);
}

}  // namespace
}  // namespace tumbledock
