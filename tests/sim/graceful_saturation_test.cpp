// Limits inside the loop (control/command_limits.h in SdreController::Compute): with the wheel
// torque and thrust limited to half the unlimited run's peaks, the nominal docking stays bounded
// and captures later; the applied command never leaves the limits, while the demanded one does.
#include <gtest/gtest.h>

#include <algorithm>

#include "support/studies.h"

namespace tumbledock {
namespace {

using nlohmann::json;
using test_support::RecordedRun;

json Limited(double torque, double thrust, bool scale) {
  json s = test_support::NominalSimulationStudy("graceful-saturation");
  s["actuators"] = {{"wheel_torque_max_Nm", torque}, {"thrust_max_N", thrust}};
  s["control"]["sdre"]["scale_into_limits"] = scale;
  s["simulation"]["duration_s"] = 900;
  return s;
}

double MaxDistance(const RecordedRun& run) {
  double d = 0.0;
  for (const sim::TrajectorySample& s : run.samples) d = std::max(d, s.points.r_pts_O.norm());
  return d;
}

TEST(GracefulSaturation, HalfThePeaksCapturesLaterAndStaysBounded) {
  json free = test_support::NominalSimulationStudy("unlimited");
  free["simulation"]["duration_s"] = 900;
  const RecordedRun unlimited = test_support::RecordStudy(free);
  ASSERT_TRUE(unlimited.metrics.captured);
  const double torque = 0.5 * unlimited.metrics.peak_wheel_torque;
  const double thrust = 0.5 * unlimited.metrics.peak_thrust;

  const RecordedRun limited = test_support::RecordStudy(Limited(torque, thrust, true));
  // Bounded: the grip point never gets farther than where it started (115 m; a runaway leaves it).
  const double start = unlimited.samples.front().points.r_pts_O.norm();
  EXPECT_LE(MaxDistance(limited), start * (1 + 1e-9));
  EXPECT_NE(limited.metrics.status, sim::RunStatus::kDiverged);
  ASSERT_TRUE(limited.metrics.captured) << limited.metrics.message;
  EXPECT_GT(limited.metrics.capture_time, unlimited.metrics.capture_time);
  // Applied within the limits (the controller's scaling; rounding of its closed form only).
  EXPECT_LE(limited.metrics.peak_wheel_torque, torque * (1 + 1e-12));
  EXPECT_LE(limited.metrics.peak_thrust, thrust * (1 + 1e-12));
  // The limits were really met: half the peaks bind for part of the approach.
  EXPECT_GT(limited.metrics.peak_thrust, thrust * (1 - 1e-9));
}

TEST(GracefulSaturation, ScalingIsInertWithoutLimits) {
  // No limit set: the controller's command is the unlimited SDRE command, bit for bit, with the
  // scaling on or off.
  json on = test_support::NominalSimulationStudy("on");
  on["simulation"]["duration_s"] = 60;
  json off = on;
  off["control"]["sdre"]["scale_into_limits"] = false;
  const RecordedRun a = test_support::RecordStudy(on);
  const RecordedRun b = test_support::RecordStudy(off);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].state.Pack(), b.samples[i].state.Pack()) << "sample " << i;
  }
}

}  // namespace
}  // namespace tumbledock
