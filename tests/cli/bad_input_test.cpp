// Every malformed study of the gallery (tests/cli/bad_studies) must make the tool exit with
// code 2 and name where the problem is (JSON pointer or line/column) — never crash, never run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_tool.h"

namespace tumbledock::testing {
namespace {

struct BadStudy {
  std::string file;
  std::vector<std::string> expect;
};

std::vector<BadStudy> Gallery() {
  const nlohmann::json manifest =
      nlohmann::json::parse(ReadText(SourcePath("tests/cli/bad_studies/manifest.json")));
  std::vector<BadStudy> cases;
  for (const nlohmann::json& c : manifest.at("cases")) {
    cases.push_back({c.at("file").get<std::string>(), c.at("expect").get<std::vector<std::string>>()});
  }
  return cases;
}

class BadStudyTest : public ::testing::TestWithParam<BadStudy> {};

TEST_P(BadStudyTest, ValidateExitsWithTwoAndNamesTheLocation) {
  const BadStudy& c = GetParam();
  const std::string path = SourcePath("tests/cli/bad_studies/" + c.file);
  const ToolResult r = RunTool("validate '" + path + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.file), std::string::npos) << "message must name the file:\n" << r.output;
  for (const std::string& e : c.expect) {
    EXPECT_NE(r.output.find(e), std::string::npos) << "expected \"" << e << "\" in:\n" << r.output;
  }
}

TEST_P(BadStudyTest, RunRefusesWithTwoAndWritesNoReport) {
  const BadStudy& c = GetParam();
  const std::string dir = FreshDir("bad-" + c.file);
  const ToolResult r =
      RunTool("run '" + SourcePath("tests/cli/bad_studies/" + c.file) + "' --quiet --out '" + dir + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/report.json"));
}

INSTANTIATE_TEST_SUITE_P(Gallery, BadStudyTest, ::testing::ValuesIn(Gallery()),
                         [](const ::testing::TestParamInfo<BadStudy>& info) {
                           std::string name = info.param.file.substr(0, info.param.file.find('.'));
                           for (char& ch : name) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// Without --out the output folder is reports/<name> beside the study's studies/ folder; a name
// that is a path must be refused before anything is written, never followed out of reports/.
TEST(CommandLine, StudyNameThatIsAPathWritesNothingAnywhere) {
  const std::filesystem::path root = FreshDir("name-escape");
  std::filesystem::create_directories(root / "repo" / "studies");
  const std::vector<std::pair<std::string, std::filesystem::path>> names = {
      {"../../escaped-up", root / "escaped-up"},          // reports/../../x = root/x
      {(root / "escaped-abs").string(), root / "escaped-abs"},
      {"..", root / "repo"},                               // reports/.. = the repository root
  };
  for (const auto& [name, target] : names) {
    const std::filesystem::path study = root / "repo" / "studies" / "s.json";
    std::ofstream(study) << nlohmann::json{{"schema_version", 1}, {"kind", "simulation"},
                                           {"name", name}, {"simulation", {{"duration_s", 5}}}}
                                .dump();
    const ToolResult r = RunTool("run '" + study.string() + "' --quiet");
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.output;
    EXPECT_NE(r.output.find("/name"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(target / "report.json")) << name;
    EXPECT_FALSE(std::filesystem::exists(root / "repo" / "reports")) << name;
  }
}

// A search budget that is legal but thin for its dimension runs, with a warning naming the
// pointer (below 4 per coordinate it is refused: the gallery's search_budget_too_small).
TEST(CommandLine, ThinSearchBudgetIsWarnedAbout) {
  const std::filesystem::path dir = FreshDir("thin-budget");
  const std::filesystem::path study = dir / "thin.json";
  std::ofstream(study) << R"({"schema_version": 1, "kind": "worstcase", "name": "thin",
    "search": {"uncertain": {"debris_spin_direction": {"range": "sphere"}},
               "optimiser": {"algorithm": "DIRECT_L", "local_algorithm": "none", "max_evaluations": 20}}})";
  const ToolResult r = RunTool("validate '" + study.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + study.string() + ": /search/optimiser: 20 evaluations"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("give at least 30"), std::string::npos) << r.output;
}

TEST(CommandLine, UnknownOptionIsInvalidInput) {
  EXPECT_EQ(RunTool("run --no-such-flag").exit_code, 2);
  EXPECT_EQ(RunTool("frobnicate").exit_code, 2);
  EXPECT_EQ(RunTool("--help").exit_code, 0);
}

TEST(CommandLine, EveryCommittedStudyValidates) {
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("studies"))) {
    if (entry.path().extension() != ".json") continue;
    const ToolResult r = RunTool("validate '" + entry.path().string() + "'");
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
  }
}

// A report's `study` is the study with every default filled in; it must load again as it is
// (what `rerun` and resume rely on). Checked on every committed top-level report.
TEST(CommandLine, EveryCommittedReportsResolvedStudyLoadsAgain) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("reports"))) {
    const std::filesystem::path report = entry.path() / "report.json";
    if (!std::filesystem::exists(report)) continue;
    const nlohmann::json study = nlohmann::json::parse(ReadText(report.string())).at("study");
    const std::string path = FreshDir("resolved-" + entry.path().filename().string()) + "/study.json";
    std::ofstream(path) << study.dump(2);
    const ToolResult r = RunTool("validate '" + path + "'");
    EXPECT_EQ(r.exit_code, 0) << report << "\n" << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace tumbledock::testing
