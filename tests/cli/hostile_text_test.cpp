// Text from a study file must never run anything (issue 17, critical): the study name goes into
// every figure title and the boundary's reference label into a key, and gnuplot evaluates
// backticks and system("…") inside double-quoted strings, and a newline starts a new command.
// Each study below carries payloads that would create a canary file in its output folder (the
// folder gnuplot runs in) if any reached gnuplot as code. The runs must succeed, draw their
// figures, and leave no canary; the page must show the name literally.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_tool.h"

namespace tumbledock::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// One payload per way into a gnuplot command line: a backtick command, a double quote closing the
// string followed by system(), a single quote doing the same for single-quoted strings, and a
// macro (@name). Each would `touch` a file whose name starts with "canary".
const std::string kHostileName =
    "n`touch canary_bt` \" . system(\"touch canary_dq\") . \" ' . system('touch canary_sq') . ' @x";
// A newline followed by a command: only possible in texts that are not path components (the name
// is one, and control characters are refused there), e.g. the boundary's reference label.
const std::string kHostileLabel = "ref\nsystem \"touch canary_nl\"\nprint 'x";

json Common(const std::string& kind) {
  return {{"schema_version", 1},
          {"kind", kind},
          {"name", kHostileName},
          {"seed", 5},
          {"debris", {{"inertia_kg_m2", {1.1, 1.1, 1.1}}, {"spin_deg_s", {0, 0, 3}}}},
          {"actuators", {{"wheel_momentum_max_Nms", 1.0}}},
          {"simulation", {{"duration_s", 20}, {"output_step_s", 1}}}};
}

json SearchSection() {
  return {{"uncertain", {{"debris_spin_direction", {{"range", "sphere"}}}}},
          {"optimiser",
           {{"algorithm", "DIRECT_L"}, {"local_algorithm", "none"}, {"max_evaluations", 12},
            {"random_comparison", false}}}};
}

std::vector<std::pair<std::string, json>> HostileStudies() {
  std::vector<std::pair<std::string, json>> studies;
  studies.emplace_back("simulation", Common("simulation"));
  json mc = Common("montecarlo");
  mc["campaign"] = {{"cases", 2},
                    {"parameters", {{"misalignment_mm", {{"distribution", "uniform"}, {"min", 0}, {"max", 2}}}}}};
  studies.emplace_back("montecarlo", mc);
  json wc = Common("worstcase");
  wc["search"] = SearchSection();
  studies.emplace_back("worstcase", wc);
  json bd = Common("boundary");
  bd["search"] = SearchSection();
  bd["boundary"] = {
      {"coordinates", {{"misalignment_mm", {{"min", 0}, {"max", 2}, {"points", 3}}}}},
      {"spin_deg_s",
       {{"initial_lower", 8}, {"initial_upper", 26}, {"min", 0}, {"max", 60}, {"tolerance", 0.5},
        {"max_evaluations", 12}}},
      {"fit", {{"model", "tracking_plus_misalignment"}, {"cv_folds", 0}}},
      {"verification", {{"points", 1}}},
      {"reference", {{"label", kHostileLabel}, {"spin_deg_s", 23.9}}}};
  studies.emplace_back("boundary", bd);
  // The probabilistic kinds draw their titles (study name, quantity) into their figures too.
  const json uncertainty = {
      {"parameters", {{"misalignment_mm", {{"distribution", "uniform"}, {"min", 0}, {"max", 2}}}}}};
  json rel = Common("reliability");
  rel["campaign"] = uncertainty;
  rel["reliability"] = {{"samples_per_level", 100}, {"max_levels", 1}, {"threshold", 1e-6}};
  studies.emplace_back("reliability", rel);
  json sen = Common("sensitivity");
  sen["campaign"] = uncertainty;
  sen["sensitivity"] = {{"base_samples", 8}, {"bootstrap", 5}};
  studies.emplace_back("sensitivity", sen);
  return studies;
}

std::vector<std::string> Canaries(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().rfind("canary", 0) == 0) found.push_back(e.path().string());
  }
  return found;
}

class HostileTextTest : public ::testing::TestWithParam<std::pair<std::string, json>> {};

TEST_P(HostileTextTest, NothingExecutesAndFiguresAreDrawn) {
  const auto& [kind, study] = GetParam();
  const std::string dir = FreshDir("hostile-" + kind);
  const std::string path = dir + "/study.json";
  std::ofstream(path) << study.dump(2);
  const ToolResult r = RunTool("run '" + path + "' --quiet --threads 2 --out '" + dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(Canaries(dir).empty()) << "a payload ran: " << Canaries(dir).front();
  // gnuplot drew the figures (a broken script would leave a gnuplot.log and no PNG).
  bool png = false;
  for (const auto& e : fs::directory_iterator(dir + "/out")) png |= e.path().extension() == ".png";
  EXPECT_TRUE(png) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/out/gnuplot.log")) << ReadText(dir + "/out/gnuplot.log");
  // The study name is carried through unchanged.
  const json report = json::parse(ReadText(dir + "/out/report.json"));
  EXPECT_EQ(report["study"]["name"], kHostileName);
}

INSTANTIATE_TEST_SUITE_P(Kinds, HostileTextTest, ::testing::ValuesIn(HostileStudies()),
                         [](const auto& info) { return info.param.first; });

}  // namespace
}  // namespace tumbledock::testing
