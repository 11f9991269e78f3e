// Numerical trouble is a result, not a broken report (issue 17): a run whose state becomes
// non-finite (a debris spin of 1e300 deg/s overflows the first step) ends with status diverged,
// the errors it cannot measure are null, and report.json passes its own schema (the run would
// exit 2 with the schema's complaints otherwise), with report.html beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_tool.h"

namespace tumbledock::testing {
namespace {

using nlohmann::json;

TEST(NonFiniteRun, IsRecordedAsDivergedInAReportThatPassesItsSchema) {
  const std::string dir = FreshDir("non-finite-run");
  const json study = {{"schema_version", 1},
                      {"kind", "simulation"},
                      {"name", "non-finite-run"},
                      {"debris", {{"inertia_kg_m2", {1.1, 1.1, 1.1}}, {"spin_deg_s", {0, 0, 1e300}}}},
                      {"control", {{"sdre", {{"weights", "paper"}}}}},
                      {"simulation", {{"duration_s", 20}, {"output_step_s", 1}}}};
  std::ofstream(dir + "/study.json") << study.dump();
  const ToolResult r = RunTool("run '" + dir + "/study.json' --quiet --out '" + dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json result = json::parse(ReadText(dir + "/out/report.json")).at("result");
  EXPECT_EQ(result.at("status"), "diverged");
  EXPECT_NE(result.at("message").get<std::string>().find("non-finite"), std::string::npos);
  EXPECT_TRUE(result.at("final_errors").at("speed_m_s").is_null()) << result.at("final_errors");
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/report.html"));
}

}  // namespace
}  // namespace tumbledock::testing
