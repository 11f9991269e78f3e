// The MPI backend end to end (engine/ranks.h, issue 16): `mpirun -np 3` gives the same journals
// and the same numbers as the plain threaded run for every kind whose evaluations it spreads, and a worker rank killed mid-run leaves a journal
// that `--resume` (without MPI) completes to the same bytes.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "report_compare.h"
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

std::string WriteStudy(const json& study, const std::string& dir) {
  const std::string file = dir + "/study.json";
  std::ofstream(file) << study.dump(1);
  return file;
}

/// Runs `study` threaded (2 threads) and over 3 ranks (1 thread each) and expects the same
/// result (times aside) and the same bytes in each of `journals` (paths inside the output).
void ExpectRanksGiveTheThreadedRun(const json& study, const std::vector<std::string>& journals) {
  const std::string dir = FreshDir(study.at("name").get<std::string>());
  const std::string file = WriteStudy(study, dir);
  const ToolResult plain = RunTool("run '" + file + "' --quiet --threads 2 --out '" + dir + "/plain'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const ToolResult mpi = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + file +
                                    "' --quiet --threads 1 --out '" + dir + "/mpi'");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  for (const std::string& journal : journals) {
    const std::string text = ReadText(dir + "/plain/" + journal);
    EXPECT_FALSE(text.empty()) << journal;
    EXPECT_EQ(ReadText(dir + "/mpi/" + journal), text) << journal;
  }
  EXPECT_EQ(ResultWithoutTimes(dir + "/mpi"), ResultWithoutTimes(dir + "/plain"));
  // Rank 0 alone wrote the folder; the other ranks' private folders are gone.
  EXPECT_TRUE(fs::is_empty(dir + "/tmp"));
}

TEST(Mpi, ThreeRanksGiveTheThreadedRunsJournalAndNumbers) {
  ExpectRanksGiveTheThreadedRun(test_support::SmallCampaignStudy("mpi-campaign", 40), {"cases.jsonl"});
}

// Every parallel phase of a search crosses ranks: warm starts none, the screening and its
// principal-axis twin, the polish starts, the random comparison; the global phase runs on every
// rank (NLopt's algorithms ask for one point at a time).
TEST(Mpi, AWorstCaseSearchOverRanksGivesTheThreadedHistory) {
  ExpectRanksGiveTheThreadedRun(test_support::SmallSearchStudy("worstcase", "mpi-worstcase"), {"evaluations.jsonl"});
}

// The sizing table's rows are worst-case searches warm-started from the main one.
TEST(Mpi, ASizingOverRanksGivesTheThreadedWheel) {
  json s = test_support::SmallSearchStudy("sizing", "mpi-sizing");
  s["search"]["sizing"] = {{"margin", 1.2}, {"spin_max_deg_s", {8, 20}}};
  ExpectRanksGiveTheThreadedRun(s, {"evaluations.jsonl"});
}

// The design's curve and outer polish are sequential (each inner search warm-starts the next);
// the inner searches spread.
TEST(Mpi, ADesignOverRanksGivesTheThreadedWeights) {
  json s = test_support::SmallSearchStudy("design", "mpi-design");
  s["search"]["design"] = {{"R_wheel", {{"min", 30}, {"max", 1000}}},
                           {"R_thrust", {{"min", 100}, {"max", 100}}},
                           {"capture_time_limit_s", 150},
                           {"capture_penalty_Nms", 10},
                           {"curve_points", 3},
                           {"outer_evaluations", 2}};
  ExpectRanksGiveTheThreadedRun(s, {"evaluations.jsonl"});
}

// Boundary points, their independent checks and the verification cases cross ranks whole
// (boundary/point_record.h); each point's inner search stops at its first saturating run.
TEST(Mpi, ABoundaryOverRanksGivesTheThreadedPointsAndFit) {
  ExpectRanksGiveTheThreadedRun(test_support::SmallBoundaryStudy("mpi-boundary"), {});
}

// One boundary point: its inner searches spread instead, and each stops at its first saturating
// screening point in index order although the ranks see only their own stops.
TEST(Mpi, AOnePointBoundaryStopsItsSearchesWhereTheThreadedRunDoes) {
  json s = test_support::SmallBoundaryStudy("mpi-boundary");
  s["name"] = "mpi-boundary-one-point";
  s["boundary"]["coordinates"]["misalignment_mm"] = {{"min", 2.5}, {"max", 3}, {"points", 1}};
  s["boundary"]["fit"] = {{"model", "polynomial"}, {"degree", 0}, {"cv_folds", 0}};
  s["boundary"]["verification"]["points"] = 0;
  ExpectRanksGiveTheThreadedRun(s, {});
}

TEST(Mpi, ASensitivityStudyOverRanksGivesTheSameIndices) {
  json s = test_support::SmallCampaignStudy("mpi-sensitivity", 1);
  s["kind"] = "sensitivity";
  s["name"] = "mpi-sensitivity";
  s["campaign"].erase("cases");
  s["campaign"].erase("sampling");
  s["sensitivity"] = {{"base_samples", 16}, {"bootstrap", 20}};
  ExpectRanksGiveTheThreadedRun(s, {});
}

// A feasibility study exercises every path at once: its Monte Carlo, worst-case and sensitivity
// parts are spread over the ranks, its nominal run runs on every rank, and each part writes its
// own folder (rank 0's; the others' private copies).
TEST(Mpi, AFeasibilityStudyOverRanksGivesTheThreadedVerdictAndEvidence) {
  json study = test_support::SmallFeasibilityStudy(true);
  study["name"] = "mpi-feasibility";
  study["sensitivity"] = {{"base_samples", 8}, {"bootstrap", 10}};
  ExpectRanksGiveTheThreadedRun(study, {"evidence.jsonl", "montecarlo/cases.jsonl"});
}

TEST(Mpi, AnInvalidStudyIsRefusedOnceWithTheExitCodeOfOneProcess) {
  const std::string dir = FreshDir("mpi-invalid");
  json s = test_support::SmallCampaignStudy("mpi-invalid", 10);
  s["campaign"]["cases"] = -3;
  const std::string file = WriteStudy(s, dir);
  const ToolResult mpi = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + file +
                                    "' --quiet --out '" + dir + "/out'");
  EXPECT_EQ(mpi.exit_code, 2) << mpi.output;
  const std::string::size_type first = mpi.output.find("error: invalid input");
  ASSERT_NE(first, std::string::npos) << mpi.output;
  EXPECT_EQ(mpi.output.find("error: invalid input", first + 1), std::string::npos)
      << "every rank said it: " << mpi.output;
  EXPECT_NE(mpi.output.find("/campaign/cases"), std::string::npos) << mpi.output;
}

// Only rank 0 claims the output folder (app/output_folder.h); when it cannot, the other ranks
// learn it and stop too (instead of waiting for rank 0 in a batch), and it is said once.
TEST(Mpi, AFolderRankZeroRefusesStopsEveryRankAndIsSaidOnce) {
  const std::string dir = FreshDir("mpi-foreign-folder");
  const std::string file = WriteStudy(test_support::SmallCampaignStudy("mpi-foreign-folder", 10), dir);
  const std::string out = dir + "/out";
  fs::create_directories(out);
  std::ofstream(out + "/notes.txt") << "not tumbledock's\n";
  const ToolResult mpi = RunCommand(Mpirun(3, dir + "/tmp") + " run '" + file +
                                    "' --quiet --out '" + out + "'");
  EXPECT_EQ(mpi.exit_code, 2) << mpi.output;
  const std::string said = "is not a tumbledock output folder";
  const std::string::size_type first = mpi.output.find(said);
  ASSERT_NE(first, std::string::npos) << mpi.output;
  EXPECT_EQ(mpi.output.find(said, first + 1), std::string::npos) << mpi.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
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
  const std::string study = WriteStudy(test_support::SmallCampaignStudy("mpi-kill", 300, 600), dir);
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
