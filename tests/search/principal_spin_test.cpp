// Spins about a principal axis (search/principal_spin.h): the projections against closed forms,
// and the physics they rest on (Euler: a spin about a principal axis is a pure rotation, so the
// chaser's task does not depend on the other moments). The optimiser's use of projections is
// tested in optimiser_test.cpp (a maximum on a set of measure zero).
#include "search/principal_spin.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "search/worst_case.h"
#include "study/study.h"

namespace tumbledock::search {
namespace {

using nlohmann::json;

Matrix3d Diagonal(double a, double b, double c) { return Vector3d(a, b, c).asDiagonal(); }

void ExpectDirection(const std::optional<Vector3d>& got, const Vector3d& expected) {
  ASSERT_TRUE(got.has_value());
  EXPECT_LT((*got - expected.normalized()).norm(), 1e-12) << got->transpose();
}

TEST(PrincipalSpin, ProjectsOntoEachEigenspaceOfTheInertia) {
  const Vector3d v(0.958, -0.285, 0.026);
  // Sphere: every direction is principal, nothing to project.
  for (int g = 0; g < 3; ++g) EXPECT_FALSE(PrincipalDirection(Diagonal(1.1, 1.1, 1.1), v, g));
  // Oblate cylinder, k = 0.5: the transverse plane (the smaller moment) is group 0, the axis 1.
  const Matrix3d oblate = Diagonal(0.55, 0.55, 1.1);
  ExpectDirection(PrincipalDirection(oblate, v, 0), Vector3d(0.958, -0.285, 0.0));
  ExpectDirection(PrincipalDirection(oblate, v, 1), Vector3d(0.0, 0.0, 1.0));
  EXPECT_FALSE(PrincipalDirection(oblate, v, 2));
  // Prolate, k = 3: the axis first. The sign of the component is kept.
  const Matrix3d prolate = Diagonal(3.3, 3.3, 1.1);
  ExpectDirection(PrincipalDirection(prolate, -v, 0), Vector3d(0.0, 0.0, -1.0));
  ExpectDirection(PrincipalDirection(prolate, v, 1), Vector3d(0.958, -0.285, 0.0));
  // Already in the plane, or without a component along the axis: nothing new.
  EXPECT_FALSE(PrincipalDirection(oblate, Vector3d(1, 2, 0), 0));
  EXPECT_FALSE(PrincipalDirection(oblate, Vector3d(1, 2, 0), 1));
  // Triaxial and rotated: I = R·diag(1, 2, 3)·Rᵀ has the columns of R as axes.
  const Matrix3d R = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Matrix3d triaxial = R * Diagonal(1, 2, 3) * R.transpose();
  const Vector3d w(0.3, -0.8, 0.5);
  for (int g = 0; g < 3; ++g) {
    const Vector3d axis = R.col(g);
    ExpectDirection(PrincipalDirection(triaxial, w, g), axis.dot(w) > 0 ? axis : Vector3d(-axis));
  }
}

/// The cylinder study's debris with inertia ratio k, spin `spin_deg_s` (a vector in D), 1.5 mm of
/// misalignment; 60 s (the attitude acquisition and the start of the misalignment's load).
double PeakDemand(double k, const Vector3d& spin_deg_s) {
  json doc = json::parse(R"({
    "schema_version": 1, "kind": "simulation", "name": "principal-spin-test",
    "debris": {"inertia_ratio": 2, "axial_inertia_kg_m2": 1.1, "spin_deg_s": [10, -10, 20]},
    "chaser": {"misalignment": {"magnitude_mm": 1.5, "direction_C": [0.249, 0.796, 0.552]}},
    "actuators": {"wheel_momentum_max_Nms": 1.0},
    "control": {"mode": "sdre", "rate_hz": 10, "sdre": {"R_wheel": 150}},
    "simulation": {"duration_s": 60, "output_step_s": 1}
  })");
  doc["debris"]["inertia_ratio"] = k;
  doc["debris"]["spin_deg_s"] = {spin_deg_s.x(), spin_deg_s.y(), spin_deg_s.z()};
  const study::Study s = study::LoadStudyFromJson(doc, "principal-spin-test.json");
  UncertainSet set;
  set.Fix("debris_spin_deg_s", {spin_deg_s.norm()});
  return EvaluatePoint(s.simulation, set, {}, WorstCaseSettings{}).peak_demanded_wheel_momentum;
}

TEST(PrincipalSpin, ASpinAboutAPrincipalAxisIsTheSameTaskForEveryInertiaRatio) {
  // About a transverse axis the debris turns rigidly whatever k: the demands agree to round-off.
  const Vector3d transverse = 9.0 * Vector3d(0.958, -0.285, 0.0).normalized();
  const double sphere = PeakDemand(1.0, transverse);
  for (double k : {0.5, 3.0}) EXPECT_NEAR(PeakDemand(k, transverse), sphere, 1e-9 * sphere) << k;
  // 1.5° off the plane the oblate and prolate debris precess and the tasks part (the test can
  // fail: it sees the inertia whenever the motion depends on it).
  const Vector3d tilted = 9.0 * Vector3d(0.958, -0.285, 0.026).normalized();
  EXPECT_GT(std::abs(PeakDemand(0.5, tilted) - PeakDemand(3.0, tilted)), 1e-4);
}

}  // namespace
}  // namespace tumbledock::search
