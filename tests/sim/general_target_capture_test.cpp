// Any target: a triaxial debris tumbling near its intermediate axis (the unstable one: it flips)
// and an eccentric target orbit (e = 0.3), each captured by the automatic weights. Checked
// against references that do not use the controller's coordinates: the debris' angular momentum
// in I and its kinetic energy stay constant along the closed-loop run (it is uncontrolled), and at
// the reported capture the two grip points, rebuilt in I from the trajectory's quaternions and
// positions, coincide and move together within the tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/constants.h"
#include "math/rotation.h"
#include "support/studies.h"

namespace tumbledock {
namespace {

using nlohmann::json;

// Rebuilt from MODEL.md's conventions only: R(q_XI) maps I to X components, r_CD_O in O, and the
// O frame at t from the plant's orbit (R_OI), so p = r_CD + R_IC·P_C − R_ID·P_D in I.
struct GripCheck {
  double distance = 0.0;  // [m]
  double attitude = 0.0;  // angle of R_CI·R_DIᵀ [rad]
};

GripCheck RebuiltAt(const sim::TrajectorySample& s, const scenario::SimulationSpec& spec) {
  const dynamics::Plant plant(spec.plant);
  const Matrix3d R_OI = plant.orbit().StateAt(s.t).R_OI;
  const Matrix3d R_CI = math::RotationFromQuaternion(s.state.q_CI);
  const Matrix3d R_DI = math::RotationFromQuaternion(s.state.q_DI);
  const Vector3d p_I = R_OI.transpose() * s.state.r_CD_O + R_CI.transpose() * spec.plant.chaser.grip_C -
                       R_DI.transpose() * spec.plant.debris.grip_D;
  const Matrix3d R_CD = R_CI * R_DI.transpose();
  const double cos_angle = std::clamp(0.5 * (R_CD.trace() - 1.0), -1.0, 1.0);
  return GripCheck{p_I.norm(), std::acos(cos_angle)};
}

// Runs the document and checks it (file comment); returns the run for a test's own checks.
test_support::RecordedRun ExpectCapturedAndConsistent(const json& document) {
  const study::Study s = test_support::LoadTestStudy(document);
  EXPECT_TRUE(s.simulation.control.auto_weights.has_value());
  const test_support::RecordedRun run = test_support::RecordSpec(s.simulation);
  EXPECT_TRUE(run.metrics.captured) << run.metrics.message;
  if (!run.metrics.captured || run.samples.empty()) return run;
  // The uncontrolled debris: |H| in I and T constant (RK4 at 0.1 s over ≈ 10³ s keeps both to
  // ≈ 1e-10 for these rates; 1e-8 leaves room and still catches any coupling into the debris).
  const Matrix3d I_D = s.simulation.plant.debris.inertia_D;
  const dynamics::PlantState& first = run.samples.front().state;
  const Vector3d H0 = math::RotationFromQuaternion(first.q_DI).transpose() * (I_D * first.w_DI_D);
  const double T0 = 0.5 * first.w_DI_D.dot(I_D * first.w_DI_D);
  for (const sim::TrajectorySample& x : run.samples) {
    const dynamics::PlantState& st = x.state;
    const Vector3d H = math::RotationFromQuaternion(st.q_DI).transpose() * (I_D * st.w_DI_D);
    EXPECT_LT((H - H0).norm(), 1e-8 * H0.norm()) << "t = " << x.t;
    EXPECT_NEAR(0.5 * st.w_DI_D.dot(I_D * st.w_DI_D), T0, 1e-8 * T0) << "t = " << x.t;
  }
  // At the end of the confirmation dwell, rebuilt independently: within the capture tolerances.
  const GripCheck end = RebuiltAt(run.samples.back(), s.simulation);
  EXPECT_LE(end.distance, s.simulation.settings.capture.distance);
  EXPECT_LE(end.attitude, s.simulation.settings.capture.attitude);
  std::printf("[ measured ] %s: captured at %.1f s, grip distance %.2e m and attitude %.2e deg "
              "at the end of the dwell (rebuilt in I)\n", document["name"].get<std::string>().c_str(),
              run.metrics.capture_time, end.distance, end.attitude / kDegToRad);
  return run;
}

TEST(GeneralTargetCapture, TriaxialDebrisTumblingNearItsIntermediateAxis) {
  json d = test_support::NominalSimulationStudy("intermediate-axis");
  d["control"]["sdre"] = {{"weights", "auto"}};
  d["debris"]["inertia_kg_m2"] = {0.8, 1.1, 1.7};  // I1 < I2 < I3
  d["debris"]["spin_deg_s"] = {0.5, 12.0, 0.5};    // near the intermediate axis: it flips
  d["simulation"]["duration_s"] = 900;
  const test_support::RecordedRun run = ExpectCapturedAndConsistent(d);
  ASSERT_FALSE(run.samples.empty());
  // The tumble is really unstable over the approach (else the case tests nothing new).
  double flip = 0.0;
  const Vector3d w0 = run.samples.front().state.w_DI_D.normalized();
  for (const sim::TrajectorySample& x : run.samples) {
    flip = std::max(flip, std::acos(std::clamp(x.state.w_DI_D.normalized().dot(w0), -1.0, 1.0)));
  }
  EXPECT_GT(flip, 30.0 * kDegToRad);
}

TEST(GeneralTargetCapture, EccentricTargetOrbit) {
  json d = test_support::NominalSimulationStudy("eccentric");
  d["control"]["sdre"] = {{"weights", "auto"}};
  d["orbit"] = {{"semi_major_axis_m", 1.0e7}, {"eccentricity", 0.3},
                {"true_anomaly_deg", 0}};  // at perigee: the fastest-changing orbital rate
  d["simulation"]["duration_s"] = 900;
  ExpectCapturedAndConsistent(d);
}

}  // namespace
}  // namespace tumbledock
