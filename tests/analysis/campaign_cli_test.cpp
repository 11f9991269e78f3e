// Campaigns run as a user runs them (the built executable, real SDRE dockings, kept SMALL: 60 s
// simulated per case): byte-identical cases.jsonl for 1 and 2 threads, a kill -9 and a stop
// resumed to the uninterrupted report, rerun of a case equal to its record, numerically failing
// cases recorded, bad campaign sections refused with exit 2 and their JSON pointer, the throughput
// in the closing line and the report.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "../cli/run_tool.h"

namespace tumbledock::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json SmallMonteCarlo(long cases) {
  json study = json::parse(R"({
    "schema_version": 1, "kind": "montecarlo", "name": "small-mc", "seed": 11,
    "actuators": {"wheel_momentum_max_Nms": 1.0},
    "simulation": {"duration_s": 60, "output_step_s": 1},
    "campaign": {"cases": 4, "sampling": "lhs", "parameters": {
      "debris_spin_deg_s": {"distribution": "uniform", "min": 5, "max": 23.9},
      "debris_spin_direction": {"distribution": "sphere"},
      "misalignment_mm": {"distribution": "uniform", "min": 0, "max": 15},
      "R_wheel": {"distribution": "uniform", "min": 120, "max": 200}}}})");
  study["campaign"]["cases"] = cases;
  return study;
}

std::string WriteStudy(const std::string& dir, const json& study, const std::string& name) {
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << study.dump(2);
  return path;
}

json ReportResult(const std::string& dir) {
  return json::parse(ReadText(dir + "/report.json"))["result"];
}

long Lines(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  long n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

TEST(CampaignCli, OneAndTwoThreadsGiveByteIdenticalCasesAndSummary) {
  const std::string dir = FreshDir("mc-threads");
  json study = SmallMonteCarlo(4);
  const std::string path = WriteStudy(dir, study, "study");
  ASSERT_EQ(RunTool("run '" + path + "' --quiet --threads 1 --out '" + dir + "/t1'").exit_code, 0);
  ASSERT_EQ(RunTool("run '" + path + "' --quiet --threads 2 --out '" + dir + "/t2'").exit_code, 0);
  const std::string a = ReadText(dir + "/t1/cases.jsonl");
  EXPECT_EQ(Lines(dir + "/t1/cases.jsonl"), 4);
  EXPECT_EQ(a, ReadText(dir + "/t2/cases.jsonl"));
  EXPECT_EQ(ReportResult(dir + "/t1")["summary"].dump(), ReportResult(dir + "/t2")["summary"].dump());
  EXPECT_TRUE(fs::exists(dir + "/t1/peak_wheel_momentum_cases.png"));
}

TEST(CampaignCli, TheClosingLineAndTheReportGiveTheThroughput) {
  const std::string dir = FreshDir("mc-throughput");
  const std::string path = WriteStudy(dir, SmallMonteCarlo(2), "study");
  const ToolResult r = RunTool("run '" + path + "' --threads 2 --out '" + dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double rate = ReportResult(dir + "/out")["campaign"]["cases_per_second"].get<double>();
  EXPECT_GT(rate, 0.0);
  // The closing line (not a progress line: those count "k / n cases") ends its run with the rate.
  const std::size_t at = r.output.find("small-mc: 2 cases (0 resumed, 2 run in ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
  EXPECT_NE(line.find(" cases/s), feasible "), std::string::npos) << line;
}

TEST(CampaignCli, StopAndKillThenResumeEndWithTheUninterruptedReport) {
  const std::string dir = FreshDir("mc-resume");
  const std::string path = WriteStudy(dir, SmallMonteCarlo(6), "study");
  ASSERT_EQ(RunTool("run '" + path + "' --quiet --threads 2 --out '" + dir + "/whole'").exit_code, 0);

  // 1. A clean stop after 2 cases, then --resume.
  EXPECT_EQ(RunTool("run '" + path + "' --quiet --threads 1 --stop-after 2 --out '" + dir +
                    "/stopped'").exit_code, 1);
  EXPECT_FALSE(fs::exists(dir + "/stopped/report.json"));
  EXPECT_EQ(Lines(dir + "/stopped/cases.jsonl"), 2);
  ASSERT_EQ(RunTool("run '" + path + "' --quiet --threads 2 --resume --out '" + dir + "/stopped'")
                .exit_code, 0);
  EXPECT_EQ(ReadText(dir + "/whole/cases.jsonl"), ReadText(dir + "/stopped/cases.jsonl"));
  EXPECT_EQ(ReportResult(dir + "/whole")["summary"].dump(),
            ReportResult(dir + "/stopped")["summary"].dump());
  EXPECT_EQ(ReportResult(dir + "/stopped")["campaign"]["resumed_cases"], 2);

  // 2. kill -9 once at least one case is on disk, then --resume.
  const std::string killed = dir + "/killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(ToolPath().c_str(), "tumbledock", "run", path.c_str(), "--quiet", "--threads", "2",
            "--out", killed.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(killed + "/cases.jsonl") || Lines(killed + "/cases.jsonl") < 1)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_FALSE(fs::exists(killed + "/report.json"));
  ASSERT_EQ(RunTool("run '" + path + "' --quiet --resume --out '" + killed + "'").exit_code, 0);
  EXPECT_EQ(ReadText(dir + "/whole/cases.jsonl"), ReadText(killed + "/cases.jsonl"));
  EXPECT_EQ(ReportResult(dir + "/whole")["summary"].dump(),
            ReportResult(killed)["summary"].dump());

  // 3. A changed study is refused, saying why.
  json changed = SmallMonteCarlo(6);
  changed["seed"] = 12;
  const std::string changed_path = WriteStudy(dir, changed, "changed");
  const ToolResult r = RunTool("run '" + changed_path + "' --quiet --resume --out '" + killed + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("changed"), std::string::npos) << r.output;
}

TEST(CampaignCli, RerunOfACaseEqualsItsRecord) {
  const std::string dir = FreshDir("mc-rerun");
  const std::string path = WriteStudy(dir, SmallMonteCarlo(3), "study");
  ASSERT_EQ(RunTool("run '" + path + "' --quiet --out '" + dir + "/mc'").exit_code, 0);
  const ToolResult r = RunTool("rerun '" + dir + "/mc' --case 2 --quiet --out '" + dir + "/case2'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json result = ReportResult(dir + "/case2");
  EXPECT_TRUE(result["campaign_case"]["matches_record"].get<bool>());
  const json record = result["campaign_case"]["record"];
  EXPECT_EQ(record["index"], 2);
  EXPECT_EQ(result["peak_wheel_momentum"], record["metrics"]["peak_wheel_momentum"]);
  EXPECT_TRUE(fs::exists(dir + "/case2/trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir + "/case2/wheel_momentum.png"));
  EXPECT_EQ(RunTool("rerun '" + dir + "/mc' --case 3 --quiet").exit_code, 2);
}

TEST(CampaignCli, NumericallyFailingCasesAreRecordsAndTheCampaignCompletes) {
  // A sweep whose first point sets a divergence distance below the initial distance (≈ 115 m):
  // that case diverges at once; the other runs normally.
  const std::string dir = FreshDir("sweep-fail");
  const json study = json::parse(R"({
    "schema_version": 1, "kind": "sweep", "name": "failing-sweep",
    "simulation": {"duration_s": 30, "output_step_s": 1},
    "campaign": {"grid": {"divergence_distance_m": {"values": [1, 100000]}}}})");
  const std::string path = WriteStudy(dir, study, "study");
  const ToolResult r = RunTool("run '" + path + "' --quiet --threads 2 --out '" + dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json result = ReportResult(dir + "/out");
  EXPECT_EQ(result["summary"]["finished_cases"], 2);
  EXPECT_EQ(result["summary"]["status_counts"]["diverged"], 1);
  EXPECT_EQ(result["summary"]["sweep_curve"][0]["status"], "diverged");
  EXPECT_NE(result["summary"]["sweep_curve"][1]["status"], "diverged");
  EXPECT_TRUE(fs::exists(dir + "/out/sweep.png"));
  // A sweep's case reruns too (the stored resolved study loads again).
  const ToolResult rerun = RunTool("rerun '" + dir + "/out' --case 1 --quiet");
  EXPECT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_TRUE(ReportResult(dir + "/out/case-1")["campaign_case"]["matches_record"].get<bool>());
}

TEST(CampaignCli, BadCampaignSectionsExitWithTwoAndTheirPointer) {
  const std::string dir = FreshDir("mc-bad");
  struct Bad {
    json patch;
    std::string pointer;
  };
  const std::vector<Bad> bad = {
      {json::parse(R"({"campaign": {"parameters": {"R_wheel": {"distribution": "uniform", "min": 200, "max": 120}}}})"),
       "/campaign/parameters/R_wheel/min"},
      {json::parse(R"({"campaign": {"parameters": {"R_wheel": {"distribution": "lognormal"}}}})"),
       "/campaign/parameters/R_wheel/distribution"},
      {json::parse(R"({"campaign": {"cases": 0}})"), "/campaign/cases"},
      {json::parse(R"({"campaign": {"cases": -5}})"), "/campaign/cases"},
      {json::parse(R"({"campaign": {"parameters": {"spin_rate": {"distribution": "uniform", "min": 0, "max": 1}}}})"),
       "/campaign/parameters/spin_rate"},
      {json::parse(R"({"campaign": {"parameters": {"inertia_ratio": {"distribution": "uniform", "min": 0.1, "max": 3}}}})"),
       "/campaign/parameters/inertia_ratio/min"},
  };
  int k = 0;
  for (const Bad& b : bad) {
    json study = SmallMonteCarlo(4);
    study.merge_patch(b.patch);
    const std::string path = WriteStudy(dir, study, "bad" + std::to_string(k++));
    const ToolResult r = RunTool("run '" + path + "' --quiet --out '" + dir + "/out'");
    EXPECT_EQ(r.exit_code, 2) << b.pointer << "\n" << r.output;
    EXPECT_NE(r.output.find(b.pointer), std::string::npos) << b.pointer << "\n" << r.output;
  }
}

}  // namespace
}  // namespace tumbledock::testing
