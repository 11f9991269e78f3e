// Graceful saturation (control/command_limits.h): every realised component within its limit, the
// parts scaled in priority order (feedforward, attitude, translation), each scale the largest
// that fits, and every part's direction kept.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "control/command_limits.h"
#include "control/relative_state.h"

namespace tumbledock {
namespace {

using control::CommandParts;
using control::LimitedInput;
using control::ScaleIntoLimits;

constexpr double kTorqueLimit = 0.1;  // [N·m]
constexpr double kThrustLimit = 5.0;  // [N]
// The scales are closed-form ratios of the limits: rounding is a few ulps of the limit.
constexpr double kRoundOff = 1e-12;

dynamics::ActuatorLimits Limits() {
  dynamics::ActuatorLimits limits;
  limits.wheel_torque = kTorqueLimit;
  limits.thrust_per_axis = kThrustLimit;
  return limits;
}

struct Realised {
  Vector3d tau_w_C, F_C;
};

Realised Realise(const Vector6d& u, const Matrix3d& R_OC, const Vector3d& d_C) {
  const Vector3d F_C = R_OC.transpose() * u.segment<3>(control::kInputForce);
  return Realised{u.segment<3>(control::kInputTorque) + d_C.cross(F_C), F_C};
}

bool Within(const Realised& r, double slack) {
  return r.tau_w_C.cwiseAbs().maxCoeff() <= kTorqueLimit * (1 + slack) &&
         r.F_C.cwiseAbs().maxCoeff() <= kThrustLimit * (1 + slack);
}

Vector6d Compose(const CommandParts& p, double ff, double att, double tr) {
  Vector6d u = ff * p.u_ff;
  u.segment<3>(control::kInputTorque) += att * p.tau_feedback_C;
  u.segment<3>(control::kInputForce) += att * p.F_coupling_O + tr * p.F_feedback_O;
  return u;
}

TEST(CommandLimits, ACommandWithinTheLimitsIsUnchanged) {
  CommandParts p;
  p.u_ff << 0.01, -0.02, 0.0, 1.0, 2.0, -1.5;
  p.tau_feedback_C = Vector3d(0.02, 0.01, -0.03);
  p.F_feedback_O = Vector3d(0.5, -0.5, 1.0);
  p.F_coupling_O = Vector3d(0.1, 0.0, 0.2);
  const LimitedInput out = ScaleIntoLimits(p, Matrix3d::Identity(), Vector3d(2e-3, 0, 0), Limits());
  EXPECT_EQ(out.feedforward_scale, 1.0);
  EXPECT_EQ(out.attitude_scale, 1.0);
  EXPECT_EQ(out.translation_scale, 1.0);
  EXPECT_TRUE(out.u.isApprox(Compose(p, 1, 1, 1), 1e-15));
}

TEST(CommandLimits, ScalesAreTheLargestThatFitInPriorityOrder) {
  std::mt19937 rng(20261223);
  std::normal_distribution<double> n(0.0, 1.0);
  auto vec = [&](double s) -> Vector3d { return Vector3d(n(rng), n(rng), n(rng)) * s; };
  int attitude_cut = 0, translation_cut = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE(trial);
    CommandParts p;
    p.u_ff << vec(0.02), vec(1.5);
    p.tau_feedback_C = vec(0.1);
    p.F_coupling_O = vec(2.0);
    p.F_feedback_O = vec(6.0);
    const Matrix3d R_OC = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized()
                              .toRotationMatrix();
    const Vector3d d_C = vec(2e-3);
    if (!Within(Realise(p.u_ff, R_OC, d_C), 0.0)) continue;  // the next test's case
    const LimitedInput out = ScaleIntoLimits(p, R_OC, d_C, Limits());
    EXPECT_EQ(out.feedforward_scale, 1.0);
    EXPECT_TRUE(Within(Realise(out.u, R_OC, d_C), kRoundOff));
    EXPECT_TRUE(out.u.isApprox(
        Compose(p, out.feedforward_scale, out.attitude_scale, out.translation_scale), 1e-14));
    // Maximal: a little more of a part that was cut breaks a limit (the later parts held at 0
    // for the attitude, as the priority gives the attitude first call on the capacity).
    if (out.attitude_scale < 1.0) {
      ++attitude_cut;
      EXPECT_FALSE(Within(Realise(Compose(p, 1, out.attitude_scale + 1e-6, 0), R_OC, d_C), 0.0));
    }
    if (out.translation_scale < 1.0) {
      ++translation_cut;
      EXPECT_FALSE(Within(Realise(Compose(p, 1, out.attitude_scale, out.translation_scale + 1e-6),
                                  R_OC, d_C), 0.0));
    }
  }
  // The draws must exercise both cuts, or the loop above checked nothing.
  EXPECT_GT(attitude_cut, 50);
  EXPECT_GT(translation_cut, 50);
}

TEST(CommandLimits, AFeedforwardBeyondTheLimitsGoesLastWithItsDirectionKept) {
  // Holding the grip point would need 12 N on one axis, more than the 5 N per axis: the capture
  // is out of reach, and the feedback, which keeps the chaser near, goes first.
  CommandParts p;
  p.u_ff << 0.0, 0.0, 0.0, 12.0, -3.0, 4.0;
  p.tau_feedback_C = Vector3d(0.05, 0, 0);
  p.F_feedback_O = Vector3d(1, 1, 1);
  const LimitedInput out = ScaleIntoLimits(p, Matrix3d::Identity(), Vector3d::Zero(), Limits());
  EXPECT_EQ(out.attitude_scale, 1.0);
  EXPECT_EQ(out.translation_scale, 1.0);
  EXPECT_NEAR(out.feedforward_scale, (5.0 - 1.0) / 12.0, 1e-15);  // x: 1 N of feedback, 4 left
  EXPECT_TRUE(out.u.isApprox(Compose(p, out.feedforward_scale, 1, 1), 1e-15));
}

}  // namespace
}  // namespace tumbledock
