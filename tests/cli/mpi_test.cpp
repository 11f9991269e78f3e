// The MPI backend end to end (engine/ranks.h, issue 16): `mpirun -np 3` gives the same journal and
// the same numbers as the plain threaded run, and a worker rank killed mid-run leaves a journal
// that `--resume` (without MPI) completes to the same bytes.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "run_tool.h"
#include "support/studies.h"

namespace tumbledock::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// mpirun as root on one machine with more ranks than cores (Open MPI's documented switches),
/// the ranks' temporary folders under `tmp` (created) so a test sees only its own.
std::string Mpirun(int ranks, const std::string& tmp) {
  fs::create_directories(tmp);
  return "TMPDIR='" + tmp + "' OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
         std::string(TUMBLEDOCK_MPIEXEC) + " --oversubscribe -x TMPDIR -np " +
         std::to_string(ranks) + " " + ToolPath();
}

/// A campaign of short runs over spin and misalignment (saturating and converging ones).
json Campaign(long cases, double duration_s = 200) {
  return json{{"schema_version", 1},
              {"kind", "montecarlo"},
              {"name", "mpi-campaign"},
              {"seed", 3},
              {"actuators", {{"wheel_momentum_max_Nms", 1.0}}},
              {"control", {{"sdre", {{"R_wheel", 150}, {"R_thrust", 100}}}}},
              {"simulation", {{"duration_s", duration_s}, {"output_step_s", 10}}},
              {"campaign",
               {{"cases", cases},
                {"sampling", "random"},
                {"parameters",
                 {{"debris_spin_deg_s", {{"distribution", "uniform"}, {"min", 0}, {"max", 25}}},
                  {"misalignment_mm", {{"distribution", "uniform"}, {"min", 0}, {"max", 4}}}}}}}};
}

std::string WriteStudy(const json& study, const std::string& dir) {
  const std::string file = dir + "/study.json";
  std::ofstream(file) << study.dump(1);
  return file;
}

/// `j` without its wall-clock times (every key that holds one), recursively.
json WithoutTimes(json j) {
  if (j.is_object()) {
    for (const char* key : {"wall_time_s", "cases_per_second", "evaluations_per_second"}) j.erase(key);
    for (auto& [key, value] : j.items()) value = WithoutTimes(value);
  } else if (j.is_array()) {
    for (json& value : j) value = WithoutTimes(value);
  }
  return j;
}

/// report.json's result of a run folder, without its wall-clock times.
json ResultWithoutTimes(const std::string& dir) {
  return WithoutTimes(json::parse(ReadText(dir + "/report.json")).at("result"));
}

TEST(Mpi, ThreeRanksGiveTheThreadedRunsJournalAndNumbers) {
  const std::string dir = FreshDir("mpi-campaign");
  const std::string study = WriteStudy(Campaign(40), dir);
  const ToolResult plain = RunTool("run '" + study + "' --quiet --threads 2 --out '" + dir + "/plain'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const ToolResult mpi = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + study +
                               "' --quiet --threads 1 --out '" + dir + "/mpi'");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  EXPECT_EQ(ReadText(dir + "/mpi/cases.jsonl"), ReadText(dir + "/plain/cases.jsonl"));
  EXPECT_EQ(ResultWithoutTimes(dir + "/mpi"), ResultWithoutTimes(dir + "/plain"));
  // Rank 0 alone wrote the folder; the other ranks' private folders are gone.
  EXPECT_TRUE(fs::is_empty(dir + "/tmp"));
}

TEST(Mpi, ASensitivityStudyOverRanksGivesTheSameIndices) {
  const std::string dir = FreshDir("mpi-sensitivity");
  json s = Campaign(1);
  s["kind"] = "sensitivity";
  s["name"] = "mpi-sensitivity";
  s["campaign"].erase("cases");
  s["campaign"].erase("sampling");
  s["sensitivity"] = {{"base_samples", 16}, {"bootstrap", 20}};
  const std::string study = WriteStudy(s, dir);
  const ToolResult plain = RunTool("run '" + study + "' --quiet --threads 2 --out '" + dir + "/plain'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const ToolResult mpi = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + study +
                               "' --quiet --threads 1 --out '" + dir + "/mpi'");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  EXPECT_EQ(ResultWithoutTimes(dir + "/mpi"), ResultWithoutTimes(dir + "/plain"));
}

// A feasibility study exercises every path at once: its Monte Carlo and sensitivity parts are
// spread over the ranks, its nominal run and worst-case search run on every rank, and each part
// writes its own folder (rank 0's; the others' private copies).
TEST(Mpi, AFeasibilityStudyOverRanksGivesTheThreadedVerdictAndEvidence) {
  const std::string dir = FreshDir("mpi-feasibility");
  json study = test_support::SmallFeasibilityStudy(true);
  study["name"] = "mpi-feasibility";
  study["sensitivity"] = {{"base_samples", 8}, {"bootstrap", 10}};
  const std::string file = WriteStudy(study, dir);
  const ToolResult plain = RunTool("run '" + file + "' --quiet --threads 2 --out '" + dir + "/plain'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const ToolResult mpi = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + file +
                               "' --quiet --threads 1 --out '" + dir + "/mpi'");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  EXPECT_EQ(ReadText(dir + "/mpi/evidence.jsonl"), ReadText(dir + "/plain/evidence.jsonl"));
  EXPECT_EQ(ReadText(dir + "/mpi/montecarlo/cases.jsonl"),
            ReadText(dir + "/plain/montecarlo/cases.jsonl"));
  EXPECT_EQ(ResultWithoutTimes(dir + "/mpi"), ResultWithoutTimes(dir + "/plain"));
  EXPECT_TRUE(fs::is_empty(dir + "/tmp"));
}

/// The pid of rank `rank` of a running `mpirun … --out <out>` (its environment names the rank).
long RankPid(const std::string& out, int rank) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = ReadText(e.path().string() + "/cmdline");
    if (cmdline.find(out) == std::string::npos || cmdline.find("mpirun") != std::string::npos) continue;
    std::string environ = ReadText(e.path().string() + "/environ");
    for (char& c : environ) c = c == '\0' ? '\n' : c;
    if (environ.find("OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + "\n") != std::string::npos) {
      return std::stol(name);
    }
  }
  return -1;
}

TEST(Mpi, AKilledWorkerLeavesAJournalThatResumeCompletes) {
  const std::string dir = FreshDir("mpi-kill");
  const std::string study = WriteStudy(Campaign(300, 600), dir);
  const ToolResult plain = RunTool("run '" + study + "' --quiet --threads 2 --out '" + dir + "/plain'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const std::string out = dir + "/killed";
  std::thread killer([&] {
    // Once rank 0 has journalled some cases, kill rank 1 (as a node failure would).
    for (int k = 0; k < 600; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (!fs::exists(out + "/cases.jsonl") || fs::file_size(out + "/cases.jsonl") < 2000) continue;
      const long pid = RankPid(out, 1);
      if (pid > 0) {
        ::kill(static_cast<pid_t>(pid), SIGKILL);
        return;
      }
    }
  });
  const ToolResult killed = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + study +
                                  "' --quiet --threads 1 --out '" + out + "'");
  killer.join();
  EXPECT_NE(killed.exit_code, 0) << "the run must not pass for complete after losing a rank";
  const std::string partial = ReadText(out + "/cases.jsonl");
  EXPECT_FALSE(partial.empty());
  // Resumed under MPI (every rank reads the same journal: the others from copies taken before
  // rank 0 appends), then the remaining cases without: the same bytes as the uninterrupted run.
  const ToolResult under_mpi = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + study +
                                     "' --quiet --threads 1 --resume --stop-after 20 --out '" +
                                     out + "'");
  EXPECT_NE(under_mpi.exit_code, 0) << "stopped before its last case: " << under_mpi.output;
  EXPECT_GT(ReadText(out + "/cases.jsonl").size(), partial.size());
  const ToolResult resumed = RunTool("run '" + study + "' --quiet --threads 2 --resume --out '" + out + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(ReadText(out + "/cases.jsonl"), ReadText(dir + "/plain/cases.jsonl"));
}

}  // namespace
}  // namespace tumbledock::testing
