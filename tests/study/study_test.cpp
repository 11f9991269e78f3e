// Study loading: MODEL.md's defaults fill every omitted value (and appear in the resolved study),
// and every issue of a bad study is reported at once, each with its JSON pointer.
#include "study/study.h"

#include <gtest/gtest.h>

#include <string>

#include "core/constants.h"
#include "math/rotation.h"

namespace tumbledock::study {
namespace {

using nlohmann::json;

TEST(Study, DefaultsAreModelMdTableOne) {
  const Study s = LoadStudyFromJson(json::parse(R"({"schema_version": 1, "kind": "simulation"})"),
                                    "minimal.json");
  const scenario::SimulationSpec& spec = s.simulation;
  EXPECT_DOUBLE_EQ(spec.plant.orbit.semi_major_axis, 6378137.0 + 750e3);
  EXPECT_DOUBLE_EQ(spec.plant.orbit.eccentricity, 0.03);
  EXPECT_DOUBLE_EQ(spec.plant.orbit.inclination, 70.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(spec.plant.chaser.mass, 50.0);
  EXPECT_DOUBLE_EQ(spec.plant.chaser.inertia_C(0, 0), 2.2);
  EXPECT_DOUBLE_EQ(spec.plant.debris.inertia_D(2, 2), 1.1);
  EXPECT_NEAR(spec.plant.chaser.thrust_offset_C.norm(), 2e-3, 1e-15);
  EXPECT_NEAR(spec.initial.w_DI_D.y(), -10.0 * kDegToRad, 1e-15);
  EXPECT_EQ(spec.initial.r_CD_O, Vector3d(50, 27, 100));
  EXPECT_EQ(spec.initial.v_CD_O, Vector3d(0, -2, 0));
  EXPECT_DOUBLE_EQ(spec.settings.control_period, 0.1);
  // No weights given: the automatic rule's (docs/sdre.md §11), recorded with the spec.
  ASSERT_TRUE(spec.control.auto_weights.has_value());
  EXPECT_EQ(spec.control.sdre.R, spec.control.auto_weights->R);
  EXPECT_EQ(s.resolved.at("/control/sdre/weights"_json_pointer), "auto");
  // The resolved study names every default it used.
  EXPECT_EQ(s.resolved.at("/orbit/eccentricity"_json_pointer), 0.03);
  EXPECT_EQ(s.resolved.at("/simulation/capture/distance_m"_json_pointer), 0.01);
  EXPECT_EQ(s.resolved.at("/name"_json_pointer), "minimal");
}

TEST(Study, ExplicitWeightsTakeThePapersForTheRest) {
  auto load = [](const char* sdre) {
    return LoadStudyFromJson(json::parse(std::string(R"({"schema_version": 1, "kind": "simulation",
                                         "control": {"sdre": )") + sdre + "}}"), "w.json")
        .simulation.control;
  };
  const scenario::ControlSpec paper = load(R"({"weights": "paper"})");
  EXPECT_FALSE(paper.auto_weights.has_value());
  EXPECT_EQ(paper.sdre.Q, Matrix12d::Identity());
  EXPECT_EQ(paper.sdre.R.diagonal(), (Vector6d() << 150, 150, 150, 100, 100, 100).finished());
  const scenario::ControlSpec given = load(R"({"R_wheel": 120})");
  EXPECT_FALSE(given.auto_weights.has_value());
  EXPECT_EQ(given.sdre.Q, Matrix12d::Identity());
  EXPECT_EQ(given.sdre.R.diagonal(), (Vector6d() << 120, 120, 120, 100, 100, 100).finished());
  EXPECT_TRUE(given.sdre.scale_into_limits);
}

TEST(Study, CylinderRatioBuildsTheInertia) {
  const Study s = LoadStudyFromJson(
      json::parse(R"({"schema_version": 1, "kind": "simulation", "debris": {"inertia_ratio": 3}})"),
      "cyl.json");
  EXPECT_DOUBLE_EQ(s.simulation.plant.debris.inertia_D(0, 0), 3.3);
  EXPECT_DOUBLE_EQ(s.simulation.plant.debris.inertia_D(1, 1), 3.3);
  EXPECT_DOUBLE_EQ(s.simulation.plant.debris.inertia_D(2, 2), 1.1);
}

TEST(Study, CollectsEveryIssueNotJustTheFirst) {
  const json bad = json::parse(R"({"schema_version": 1, "kind": "simulation",
      "initial": {"attitude_q_CD": [0, 0, 0, 0]},
      "chaser": {"inertia_kg_m2": [1, 1, 5]},
      "simulation": {"output_step_s": 0.25}})");
  try {
    LoadStudyFromJson(bad, "bad.json");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    std::vector<std::string> pointers;
    for (const ConfigIssue& i : e.issues()) {
      EXPECT_EQ(i.file, "bad.json");
      pointers.push_back(i.json_pointer);
    }
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/initial/attitude_q_CD"), pointers.end());
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/chaser/inertia_kg_m2"), pointers.end());
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/simulation/output_step_s"), pointers.end());
  }
}

TEST(Study, InitialStateHasDebrisAlignedWithLvlh) {
  const Study s = LoadStudyFromJson(json::parse(R"({"schema_version": 1, "kind": "simulation"})"), "");
  const dynamics::Plant plant(s.simulation.plant);
  const dynamics::PlantState x0 = InitialPlantState(s.simulation, plant);
  const Matrix3d R_OI = plant.orbit().StateAt(0.0).R_OI;
  // q_DO = identity at t = 0 and q_CD = identity: R_DI = R_CI = R_OI to round-off.
  EXPECT_LT((math::RotationFromQuaternion(x0.q_DI) - R_OI).norm(), 1e-14);
  EXPECT_LT((math::RotationFromQuaternion(x0.q_CI) - R_OI).norm(), 1e-14);
}

}  // namespace
}  // namespace tumbledock::study
