// End to end: the probabilistic kinds run as a user runs them give the same report on one and two
// threads (OpenTURNS' generator on the calling thread, every batch on the engine), and their
// reports say what their files promise: failure points beyond the threshold, a crude comparison
// of the same cost, a direction's index bounds from its coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_tool.h"

namespace tumbledock::testing {
namespace {

using nlohmann::json;

/// The paper's debris and chaser over a short approach (100 s: cheap, most runs do not capture,
/// the peaks still differ from run to run), limits given so the default thresholds exist.
json Base(const std::string& kind, const std::string& name) {
  return json{{"schema_version", 1},
              {"kind", kind},
              {"name", name},
              {"seed", 11},
              {"actuators", {{"wheel_momentum_max_Nms", 1.0}, {"thrust_max_N", 20}}},
              {"control", {{"sdre", {{"R_wheel", 150}, {"R_thrust", 100}}}}},
              {"simulation", {{"duration_s", 100}, {"output_step_s", 10}}},
              {"campaign",
               {{"parameters",
                 {{"debris_spin_deg_s", {{"distribution", "normal"}, {"mean", 20}, {"sigma", 2}}},
                  {"debris_spin_direction", {{"distribution", "sphere"}}},
                  {"misalignment_mm", {{"distribution", "uniform"}, {"min", 0}, {"max", 4}}}}}}}};
}

/// Runs `study` into a fresh folder with `threads` and returns report.json's result, its
/// wall-clock time removed.
json RunStudy(const json& study, const std::string& folder, int threads) {
  const std::string dir = FreshDir(folder);
  const std::string file = dir + "/study.json";
  std::ofstream(file) << study.dump(1);
  const ToolResult r = RunTool("run '" + file + "' --quiet --threads " + std::to_string(threads) +
                               " --out '" + dir + "/out'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  json result = json::parse(ReadText(dir + "/out/report.json")).at("result");
  result.erase("wall_time_s");
  return result;
}

TEST(ReliabilityStudy, SameReportOnOneAndTwoThreadsAndFailurePointsFail) {
  json study = Base("reliability", "reliability-e2e");
  study["reliability"] = {{"samples_per_level", 100}, {"threshold", 0.9}, {"failure_points", 3}};
  const json one = RunStudy(study, "reliability-e2e-1", 1);
  const json two = RunStudy(study, "reliability-e2e-2", 2);
  EXPECT_EQ(one, two);
  const double threshold = one.at("threshold");
  EXPECT_EQ(threshold, 0.9);
  // Each level is N runs; the crude comparison has the same cost.
  EXPECT_EQ(one.at("simulations").get<long>(), 100 * static_cast<long>(one.at("levels").size()));
  EXPECT_EQ(one.at("crude").at("samples"), one.at("simulations"));
  ASSERT_FALSE(one.at("most_likely_failures").empty());
  double previous = 0.0;
  for (const json& f : one.at("most_likely_failures")) {
    EXPECT_GT(f.at("value").get<double>(), threshold);
    EXPECT_GE(f.at("distance_standard_normal").get<double>(), previous);
    previous = f.at("distance_standard_normal");
    EXPECT_TRUE(f.at("parameters").contains("misalignment_mm"));
  }
}

TEST(SensitivityStudy, SameReportOnOneAndTwoThreadsAndADirectionIsBoundedByItsCoordinates) {
  json study = Base("sensitivity", "sensitivity-e2e");
  study["sensitivity"] = {{"base_samples", 16}, {"bootstrap", 20},
                          {"outputs", {"peak_wheel_momentum_Nms", "peak_thrust_N"}}};
  const json one = RunStudy(study, "sensitivity-e2e-1", 1);
  const json two = RunStudy(study, "sensitivity-e2e-2", 2);
  EXPECT_EQ(one, two);
  // D = 4 coordinates (spin, direction polar and azimuth, misalignment): N(D + 2) runs.
  EXPECT_EQ(one.at("inputs").size(), 4u);
  EXPECT_EQ(one.at("simulations"), 16 * 6);
  const json& o = one.at("outputs").at("peak_wheel_momentum_Nms");
  ASSERT_TRUE(o.at("defined").get<bool>());
  const json& total = o.at("total_order");
  const double polar = total.at("debris_spin_direction[polar]").at("value");
  const double azimuth = total.at("debris_spin_direction[azimuth]").at("value");
  const json& bounds = o.at("parameters").at("debris_spin_direction");
  EXPECT_EQ(bounds.at("total_at_least").get<double>(), std::max(polar, azimuth));
  EXPECT_EQ(bounds.at("total_at_most").get<double>(), std::min(1.0, polar + azimuth));
  EXPECT_FALSE(o.at("parameters").contains("misalignment_mm")) << "a scalar has no bounds";
  EXPECT_EQ(one.at("drivers").size(), 4u);  // two per output
}

}  // namespace
}  // namespace tumbledock::testing
