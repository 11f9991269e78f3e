// Properties of the default report's numbers on small random feasibility studies, run as a user
// runs them (the built executable) and checked against the parts' own journals, read here
// independently of src/feasibility:
//   - the recommended wheel covers every captured demand of the run (nominal, every campaign
//     case, every worst-case and sizing evaluation) with the margin;
//   - the worst case found is at least the campaign's largest demand over the same set;
//   - the requirement table never cites a case that did not capture as a demand.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "../cli/run_tool.h"
#include "support/tolerances.h"

namespace tumbledock::testing {
namespace {

using nlohmann::json;
using test_support::kProductTolerance;

// The same point evaluated by campaign and search differs only by re-normalising a direction
// (v/|v|): a few ulp of the demand, relative.
constexpr double kSamePointTolerance = 1e-9;

/// A small random feasibility study: spin, misalignment and R̃ ranges drawn from the seed; short
/// runs (185 s, about the capture time from there) from a close start so some cases capture and others do not.
json RandomStudy(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double spin_lo = 2.0 + 4.0 * u(rng), spin_hi = spin_lo + 8.0 + 12.0 * u(rng);
  const double mis_hi = 2.0 + 8.0 * u(rng);
  const double r_lo = 120.0 + 30.0 * u(rng), r_hi = r_lo + 30.0 + 30.0 * u(rng);
  const json spin_range = {{"min", spin_lo}, {"max", spin_hi}};
  const json mis_range = {{"min", 0.0}, {"max", mis_hi}};
  const json r_range = {{"min", r_lo}, {"max", r_hi}};
  return json{
      {"schema_version", 1},
      {"kind", "feasibility"},
      {"name", "feasibility-property-" + std::to_string(seed)},
      {"seed", seed},
      {"debris", {{"inertia_kg_m2", {1.1, 1.1, 1.1}}, {"spin_deg_s", {0, 0, 0.5 * (spin_lo + spin_hi)}}}},
      {"initial", {{"position_m", {2.0, 1.0, 3.0}}, {"velocity_m_s", {0.0, 0.0, 0.0}}}},
      {"actuators", {{"wheel_momentum_max_Nms", 1.0}, {"wheel_torque_max_Nm", 1.0}, {"thrust_max_N", 50}}},
      {"simulation", {{"duration_s", 185}, {"output_step_s", 5}}},
      {"campaign",
       {{"cases", 5},
        {"sampling", "lhs"},
        {"parameters",
         {{"debris_spin_deg_s", {{"distribution", "uniform"}, {"min", spin_lo}, {"max", spin_hi}}},
          {"debris_spin_direction", {{"distribution", "sphere"}}},
          {"misalignment_mm", {{"distribution", "uniform"}, {"min", 0.0}, {"max", mis_hi}}},
          {"R_wheel", {{"distribution", "uniform"}, {"min", r_lo}, {"max", r_hi}}}}}}},
      {"search",
       {{"uncertain",
         {{"debris_spin_deg_s", spin_range},
          {"debris_spin_direction", {{"range", "sphere"}}},
          {"misalignment_mm", mis_range},
          {"R_wheel", r_range}}},
        {"optimiser",
         {{"algorithm", "DIRECT_L"}, {"local_algorithm", "none"}, {"max_evaluations", 12},
          {"screening", 12}, {"random_comparison", false}}},
        {"sizing", {{"margin", 1.3}}}}},
      {"feasibility",
       {{"requirements", {{"capture_time_max_s", 185}, {"margin_required", 0.1}}},
        {"parts", {{"boundary", false}}}}}};
}

std::vector<json> ReadLines(const std::string& path) {
  std::vector<json> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(json::parse(line));
  }
  return lines;
}

struct PartRun {
  std::string label;
  bool captured = false;
  double peak = 0.0;  ///< wheel momentum demand (ball envelope) [N·m·s]
};

/// Every run of the parts, from their own files.
std::vector<PartRun> RunsOf(const std::string& dir) {
  std::vector<PartRun> runs;
  const json nominal = json::parse(ReadText(dir + "/nominal/report.json"))["result"];
  runs.push_back({"nominal", nominal["captured"].get<bool>(), nominal["peak_wheel_momentum"].get<double>()});
  for (const json& c : ReadLines(dir + "/montecarlo/cases.jsonl")) {
    runs.push_back({"montecarlo case " + c["index"].dump(), c["metrics"]["captured"].get<bool>(),
                    c["metrics"]["peak_wheel_momentum"].get<double>()});
  }
  for (const std::string part : {"worstcase", "sizing"}) {
    for (const json& e : ReadLines(dir + "/" + part + "/evaluations.jsonl")) {
      runs.push_back({part + " evaluation " + e["index"].dump() + " (" + e["phase"].get<std::string>() + ")",
                      e["captured"].get<bool>(), e["peak_demanded_wheel_momentum"].get<double>()});
    }
  }
  return runs;
}

class FeasibilityProperties : public ::testing::TestWithParam<unsigned> {};

TEST_P(FeasibilityProperties, OneBodyOfEvidence) {
  const unsigned seed = GetParam();
  const std::string dir = FreshDir("feasibility-property-" + std::to_string(seed));
  const std::string study = dir + "/study.json";
  std::ofstream(study) << RandomStudy(seed).dump(2);
  const ToolResult run = RunTool("run '" + study + "' --quiet --threads 2 --out '" + dir + "/out'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string out = dir + "/out";
  const json result = json::parse(ReadText(out + "/report.json"))["result"];
  const std::vector<PartRun> runs = RunsOf(out);
  std::set<std::string> captured, not_captured;
  double largest_captured = -1.0;
  for (const PartRun& r : runs) {
    (r.captured ? captured : not_captured).insert(r.label);
    if (r.captured) largest_captured = std::max(largest_captured, r.peak);
  }
  SCOPED_TRACE("seed " + std::to_string(seed) + ": " + std::to_string(captured.size()) +
               " captured, " + std::to_string(not_captured.size()) + " not");

  // The requirement table cites only capturing cases as demands.
  for (const json& row : result["requirements"]) {
    const std::string set_by = row["set_by"].get<std::string>();
    if (row["name"] == "capture_time" || set_by.empty()) continue;
    EXPECT_TRUE(captured.count(set_by) == 1) << row["name"] << " set by " << set_by;
    EXPECT_EQ(not_captured.count(set_by), 0u) << row["name"] << " set by " << set_by;
  }
  EXPECT_EQ(result["not_captured"]["count"].get<long>(), static_cast<long>(not_captured.size()));

  // The recommended wheel covers every captured demand with the margin.
  const json& wheel = result["wheel_recommendation"];
  if (captured.empty()) {
    EXPECT_TRUE(wheel["recommended_wheel_momentum_Nms"].is_null());
  } else {
    const double recommended = wheel["recommended_wheel_momentum_Nms"].get<double>();
    for (const PartRun& r : runs) {
      if (r.captured) {
        EXPECT_GE(recommended, r.peak) << r.label;
      }
    }
    EXPECT_NEAR(recommended, 1.3 * largest_captured, kProductTolerance * recommended);
    EXPECT_TRUE(captured.count(wheel["set_by"].get<std::string>()) == 1) << wheel["set_by"];
    EXPECT_TRUE(wheel["verification"].is_object());
  }

  // The worst case found reaches the campaign's largest demand over the same set.
  double campaign_largest = 0.0;
  for (const PartRun& r : runs) {
    if (r.label.rfind("montecarlo", 0) == 0) campaign_largest = std::max(campaign_largest, r.peak);
  }
  const json worst = json::parse(ReadText(out + "/worstcase/report.json"))["result"]["worst"];
  EXPECT_GE(worst["peak_demanded_wheel_momentum"].get<double>(),
            campaign_largest * (1.0 - kSamePointTolerance));
  EXPECT_EQ(result["parts"]["worstcase"]["quality"]["status"], "ok")
      << result["parts"]["worstcase"]["quality"].dump();

  // report.html shows the confidence beside the verdict and each part's quality.
  const std::string html = ReadText(out + "/report.html");
  const bool low = result["confidence"] == "low";
  EXPECT_EQ(html.find("(low confidence)") != std::string::npos, low) << result["confidence"];
  for (auto it = result["parts"].begin(); it != result["parts"].end(); ++it) {
    if (it.value()["status"] != "ran") continue;
    EXPECT_NE(html.find("Part: " + it.key() + "</h2>\n<p class=\""), std::string::npos) << it.key();
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, FeasibilityProperties, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace tumbledock::testing
