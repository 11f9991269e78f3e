// Actuator limits: per-axis clipping, the wheel torque the envelope lets through (ball and box),
// the envelope projection, and a closed-loop-like run driven into saturation in which the wheel
// momentum never exceeds H_max after each step's clamp.
#include "dynamics/actuators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.h"
#include "dynamics/plant.h"
#include "math/rk4.h"
#include "support/nominal_case.h"

namespace tumbledock::dynamics {
namespace {

constexpr double kRoundOff = 1e-15;  // products of O(1) numbers

ActuatorLimits Ball(double H) {
  ActuatorLimits l;
  l.wheel_momentum = H;
  l.envelope = WheelEnvelope::kBall;
  return l;
}

ActuatorLimits Box(double H) {
  ActuatorLimits l;
  l.wheel_momentum = H;
  l.envelope = WheelEnvelope::kBox;
  return l;
}

TEST(Actuators, CommandLimitsClipPerAxis) {
  ActuatorCommand c;
  c.tau_w_C = Vector3d(0.3, -0.05, -0.2);
  c.F_C = Vector3d(-3.0, 0.5, 2.0);
  const ActuatorCommand unlimited = ApplyCommandLimits(c, ActuatorLimits{});
  EXPECT_EQ(unlimited.tau_w_C, c.tau_w_C);
  EXPECT_EQ(unlimited.F_C, c.F_C);
  ActuatorLimits l;
  l.wheel_torque = 0.1;
  l.thrust_per_axis = 1.0;
  const ActuatorCommand out = ApplyCommandLimits(c, l);
  EXPECT_EQ(out.tau_w_C, Vector3d(0.1, -0.05, -0.1));
  EXPECT_EQ(out.F_C, Vector3d(-1.0, 0.5, 1.0));
}

TEST(Actuators, BallEnvelopeRemovesOnlyTheOutwardRadialPart) {
  const ActuatorLimits l = Ball(1.0);
  const Vector3d h = Vector3d(1.0, 2.0, -2.0) / 3.0;  // |h| = 1: on the envelope
  const Vector3d tau_out(0.1, 0.3, -0.1);             // τ·h > 0
  const Vector3d eff = EffectiveWheelTorque(h, tau_out, l);
  const Vector3d expected = tau_out - tau_out.dot(h) * h;  // tangential part (|h| = 1)
  EXPECT_LT((eff - expected).norm(), kRoundOff) << eff.transpose();
  EXPECT_LT(std::abs(eff.dot(h)), kRoundOff) << "radial rate " << eff.dot(h);
  const Vector3d tau_in = -tau_out;  // pulling momentum out of the wheels is always possible
  EXPECT_EQ(EffectiveWheelTorque(h, tau_in, l), tau_in);
  EXPECT_EQ(EffectiveWheelTorque(0.5 * h, tau_out, l), tau_out);  // inside: unchanged
  EXPECT_EQ(EffectiveWheelTorque(h, tau_out, ActuatorLimits{}), tau_out);  // no envelope
  // Within the 1e-12 relative "on the envelope" tolerance (the clamp's round-off) it is saturated.
  const Vector3d h_almost = h * (1.0 - 1e-13);
  EXPECT_LT(std::abs(EffectiveWheelTorque(h_almost, tau_out, l).dot(h)), kRoundOff);
  EXPECT_EQ(EffectiveWheelTorque(h * (1.0 - 1e-9), tau_out, l), tau_out);
}

TEST(Actuators, BoxEnvelopeZeroesOutwardSaturatedWheels) {
  const ActuatorLimits l = Box(1.0);
  const Vector3d h(1.0, 0.5, -1.0);  // wheels x and z saturated
  EXPECT_EQ(EffectiveWheelTorque(h, Vector3d(0.1, 0.2, -0.3), l), Vector3d(0.0, 0.2, 0.0));
  EXPECT_EQ(EffectiveWheelTorque(h, Vector3d(-0.1, 0.2, 0.3), l), Vector3d(-0.1, 0.2, 0.3));
  // Diagonal of the box: |h| = √3·H_max is allowed.
  const Vector3d corner(0.99, 0.99, 0.99);
  EXPECT_EQ(EffectiveWheelTorque(corner, Vector3d(0.1, 0.1, 0.1), l), Vector3d(0.1, 0.1, 0.1));
}

TEST(Actuators, ClampToEnvelopeProjects) {
  Vector3d h(0.6, 0.8, 0.0);
  EXPECT_FALSE(ClampToEnvelope(&h, Ball(2.0)));
  EXPECT_EQ(h, Vector3d(0.6, 0.8, 0.0));
  EXPECT_TRUE(ClampToEnvelope(&h, Ball(1.0)));  // exactly on: saturated, unchanged
  h = Vector3d(1.2, 1.6, 0.0);                  // |h| = 2 > 1: radial projection
  EXPECT_TRUE(ClampToEnvelope(&h, Ball(1.0)));
  EXPECT_LE(h.norm(), 1.0);
  EXPECT_LT((h - Vector3d(0.6, 0.8, 0.0)).norm(), kRoundOff) << h.transpose();
  h = Vector3d(1.5, -0.2, -3.0);
  EXPECT_TRUE(ClampToEnvelope(&h, Box(1.0)));
  EXPECT_EQ(h, Vector3d(1.0, -0.2, -1.0));
  h = Vector3d(0.5, -0.2, 0.3);
  EXPECT_FALSE(ClampToEnvelope(&h, Box(1.0)));
  EXPECT_FALSE(ClampToEnvelope(&h, ActuatorLimits{}));
}

// Drives the chaser's wheels into the envelope with a constant torque, then with a torque that
// keeps an outward and a tangential part; the runner's policy (RK4 step, then ClampToEnvelope)
// is reproduced. Returns the largest |h_w| (ball) or max_i |h_w,i| (box) seen after clamping.
struct SaturationRun {
  double max_after_clamp = 0.0;
  double max_overshoot = 0.0;  // before the clamp, relative to H_max
  double first_saturation_time = -1.0;
};

SaturationRun RunIntoSaturation(const ActuatorLimits& limits) {
  PlantModel model = test_support::PlantModelWithoutMisalignment();
  model.limits = limits;
  model.limits.wheel_torque = 0.05;  // [N·m] per wheel
  const Plant plant(model);
  const double H = *limits.wheel_momentum;
  const auto measure = [&](const Vector3d& h) {
    return limits.envelope == WheelEnvelope::kBall ? h.norm() : h.cwiseAbs().maxCoeff();
  };
  PlantState s;
  s.w_DI_D = Vector3d(10.0, -10.0, 20.0) * kDegToRad;
  s.r_CD_O = Vector3d(50.0, 27.0, 100.0);
  PlantVector x = s.Pack();
  ActuatorCommand cmd;
  constexpr double kStep = 0.1;  // [s]
  SaturationRun run;
  for (int k = 0; k < 1200; ++k) {  // 120 s
    const double t = k * kStep;
    cmd.tau_w_C = t < 60.0 ? Vector3d(0.08, 0.03, -0.02)  // first component above the torque limit
                           : Vector3d(0.02 * std::cos(0.2 * t), 0.04, 0.03 * std::sin(0.1 * t));
    const auto f = [&](double tt, const PlantVector& y) -> PlantVector {
      return plant.Derivative(tt, y, cmd);
    };
    x = math::Rk4Step(f, t, x, kStep);
    Vector3d h = x.segment<3>(14);
    run.max_overshoot = std::max(run.max_overshoot, measure(h) / H - 1.0);
    const bool saturated = ClampToEnvelope(&h, model.limits);
    x.segment<3>(14) = h;
    if (saturated && run.first_saturation_time < 0.0) run.first_saturation_time = t + kStep;
    run.max_after_clamp = std::max(run.max_after_clamp, measure(h));
  }
  return run;
}

TEST(Actuators, MomentumNeverExceedsEnvelopeInSaturatedRun) {
  for (const ActuatorLimits& limits : {Ball(1.0), Box(1.0)}) {
    const SaturationRun run = RunIntoSaturation(limits);
    const char* name = limits.envelope == WheelEnvelope::kBall ? "ball" : "box";
    std::printf(
        "[ measured ] %s H_max = 1 N m s, RK4 h = 0.1 s: first saturation at %.1f s, max after "
        "clamp %.17g, max overshoot before clamp %.2e (relative)\n",
        name, run.first_saturation_time, run.max_after_clamp, run.max_overshoot);
    EXPECT_GT(run.first_saturation_time, 0.0) << name << ": the run must reach the envelope";
    EXPECT_LE(run.max_after_clamp, *limits.wheel_momentum) << name;
  }
}

TEST(Actuators, PlantAppliesLimitsInsideDerivative) {
  PlantModel model = test_support::PlantModelWithoutMisalignment();
  model.limits = Ball(1.0);
  model.limits.wheel_torque = 0.05;
  const Plant plant(model);
  PlantState s;
  s.h_w_C = Vector3d(0.0, 0.0, 1.0);  // on the envelope
  ActuatorCommand cmd;
  cmd.tau_w_C = Vector3d(0.2, -0.01, 0.3);  // x clipped to 0.05, z outward: removed
  const PlantState d = PlantState::Unpack(plant.Derivative(0.0, s.Pack(), cmd));
  EXPECT_EQ(d.h_w_C, Vector3d(0.05, -0.01, 0.0));
  // The body feels exactly the torque the wheels absorb: I_C·ẇ = −τ_eff at w = 0.
  EXPECT_LT((model.chaser.inertia_C * d.w_CI_C + d.h_w_C).norm(), kRoundOff);
}

}  // namespace
}  // namespace tumbledock::dynamics
