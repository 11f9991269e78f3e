// Every kind resumable (issue 17): a search, design, sizing, boundary or feasibility run killed
// with SIGKILL part-way, then `--resume`d, gives the uninterrupted run's report and journals, and
// the evaluations its killed run had made are replayed from restart.jsonl, not simulated again.
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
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

long Lines(const std::string& path) {
  std::ifstream in(path);
  long n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

/// The pid of the tumbledock process writing into `out` (not the shell that started it).
long ToolPid(const std::string& out) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (ReadText(e.path().string() + "/comm") != "tumbledock\n") continue;
    if (ReadText(e.path().string() + "/cmdline").find(out) != std::string::npos) return std::stol(name);
  }
  return -1;
}

/// Runs `tumbledock run study --out out` and sends it `signal` (SIGKILL: as a node failure or the
/// OOM killer would) once out/`journal` has `lines` lines. The run, and whether the signal went
/// before it finished.
struct Stopped {
  ToolResult run;
  bool signalled = false;
};
Stopped RunAndStop(const std::string& study, const std::string& out, const std::string& journal,
                   long lines, int signal = SIGKILL) {
  std::atomic<bool> signalled{false}, ended{false};
  std::thread stopper([&] {
    while (!ended.load() && !signalled.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (Lines(out + "/" + journal) < lines) continue;
      const long pid = ToolPid(out);
      if (pid > 0 && ::kill(static_cast<pid_t>(pid), signal) == 0) signalled.store(true);
    }
  });
  Stopped s;
  s.run = RunTool("run '" + study + "' --quiet --threads 2 --out '" + out + "'");
  ended.store(true);
  stopper.join();
  s.signalled = signalled.load() && s.run.exit_code != 0;
  return s;
}

std::string WriteStudy(const json& study, const std::string& dir) {
  const std::string file = dir + "/study.json";
  std::ofstream(file) << study.dump(1);
  return file;
}

/// The number in "N evaluations replayed" of a resumed run's output (−1: none said).
long Replayed(const std::string& output) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex("([0-9]+) evaluations replayed"))) return -1;
  return std::stol(m[1]);
}

/// Kill at `lines` lines of `journal`, resume, and compare with the uninterrupted run.
void ExpectKilledRunResumesToTheSameResult(const json& study, const std::string& journal, long lines,
                                           const std::vector<std::string>& same_files) {
  const std::string dir = FreshDir(study.at("name").get<std::string>());
  const std::string file = WriteStudy(study, dir);
  const ToolResult plain = RunTool("run '" + file + "' --quiet --threads 2 --out '" + dir + "/plain'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const std::string out = dir + "/killed";
  ASSERT_TRUE(RunAndStop(file, out, journal, lines).signalled) << "the run ended before it could be killed";
  EXPECT_FALSE(fs::exists(out + "/report.json")) << "a killed run must not leave a report";
  const ToolResult resumed = RunTool("run '" + file + "' --threads 2 --resume --out '" + out + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_GT(Replayed(resumed.output), 0) << resumed.output;
  EXPECT_EQ(ResultWithoutTimes(out), ResultWithoutTimes(dir + "/plain"));
  for (const std::string& f : same_files) {
    EXPECT_EQ(ReadText(out + "/" + f), ReadText(dir + "/plain/" + f)) << f;
  }
}

TEST(Resume, AKilledWorstCaseResumesToTheSameWorstCase) {
  ExpectKilledRunResumesToTheSameResult(test_support::SmallSearchStudy("worstcase", "resume-worstcase"),
                                        "restart.jsonl", 20, {"evaluations.jsonl"});
}

TEST(Resume, AKilledSizingResumesToTheSameWheel) {
  json s = test_support::SmallSearchStudy("sizing", "resume-sizing");
  s["search"]["sizing"] = {{"margin", 1.2}, {"spin_max_deg_s", {8, 20}}};
  ExpectKilledRunResumesToTheSameResult(s, "restart.jsonl", 60, {"evaluations.jsonl"});
}

TEST(Resume, AKilledDesignResumesToTheSameWeights) {
  json s = test_support::SmallSearchStudy("design", "resume-design");
  s["search"]["design"] = {{"R_wheel", {{"min", 30}, {"max", 1000}}},
                           {"R_thrust", {{"min", 100}, {"max", 100}}},
                           {"capture_time_limit_s", 150},
                           {"capture_penalty_Nms", 10},
                           {"curve_points", 2},
                           {"outer_evaluations", 1}};
  ExpectKilledRunResumesToTheSameResult(s, "restart.jsonl", 60, {"evaluations.jsonl"});
}

TEST(Resume, AKilledBoundaryResumesToTheSamePointsAndFit) {
  json s = test_support::SmallBoundaryStudy("resume-boundary");
  s["boundary"]["coordinates"]["misalignment_mm"]["points"] = 3;
  s["boundary"]["verification"]["points"] = 1;
  ExpectKilledRunResumesToTheSameResult(s, "restart.jsonl", 100, {});
}

// Killed inside its worst-case part, after the Monte Carlo part: the finished part resumes
// whole from its journal, the worst case from its restart journal, the rest runs.
TEST(Resume, AKilledFeasibilityStudyResumesToTheSameVerdict) {
  json s = test_support::SmallFeasibilityStudy(true);
  s["name"] = "resume-feasibility";
  s["sensitivity"] = {{"base_samples", 8}, {"bootstrap", 10}};
  ExpectKilledRunResumesToTheSameResult(s, "worstcase/restart.jsonl", 6,
                                        {"evidence.jsonl", "montecarlo/cases.jsonl"});
}

// SIGINT (Ctrl-C) and SIGTERM (a scheduler's wall time) stop at once, say how to continue, and
// lose nothing that finished.
TEST(Resume, AnInterruptedRunSaysHowToContinueAndResumes) {
  const json study = test_support::SmallSearchStudy("worstcase", "resume-interrupted");
  const std::string dir = FreshDir("resume-interrupted");
  const std::string file = WriteStudy(study, dir);
  ASSERT_EQ(RunTool("run '" + file + "' --quiet --out '" + dir + "/plain'").exit_code, 0);
  for (const int signal : {SIGINT, SIGTERM}) {
    const std::string out = dir + "/stopped-" + std::to_string(signal);
    const Stopped s = RunAndStop(file, out, "restart.jsonl", 15, signal);
    ASSERT_TRUE(s.signalled) << "the run ended before the signal";
    EXPECT_EQ(s.run.exit_code, 128 + signal) << s.run.output;
    EXPECT_NE(s.run.output.find("with --resume to continue"), std::string::npos) << s.run.output;
    const ToolResult resumed = RunTool("run '" + file + "' --resume --out '" + out + "'");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_GE(Replayed(resumed.output), 14) << resumed.output;
    EXPECT_EQ(ResultWithoutTimes(out), ResultWithoutTimes(dir + "/plain"));
  }
}

TEST(Resume, ATornLastAnswerIsDroppedAndSimulatedAgain) {
  const json study = test_support::SmallSearchStudy("worstcase", "resume-torn");
  const std::string dir = FreshDir("resume-torn");
  const std::string file = WriteStudy(study, dir);
  ASSERT_EQ(RunTool("run '" + file + "' --quiet --out '" + dir + "/plain'").exit_code, 0);
  ASSERT_EQ(RunTool("run '" + file + "' --quiet --out '" + dir + "/torn'").exit_code, 0);
  // Cut the journal inside its 11th line, as a kill during that write() would.
  const std::string journal = dir + "/torn/restart.jsonl";
  std::string text = ReadText(journal);
  std::size_t at = 0;
  for (int k = 0; k < 11; ++k) at = text.find('\n', at) + 1;
  text.resize(at + 40);
  std::ofstream(journal, std::ios::trunc) << text;
  const ToolResult resumed = RunTool("run '" + file + "' --resume --out '" + dir + "/torn'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("1 torn line(s) dropped"), std::string::npos) << resumed.output;
  // The 10 whole answers, and any point the search asks for twice.
  EXPECT_GE(Replayed(resumed.output), 10) << resumed.output;
  EXPECT_EQ(ResultWithoutTimes(dir + "/torn"), ResultWithoutTimes(dir + "/plain"));
}

TEST(Resume, AChangedStudyIsRefusedAndItsJournalKept) {
  json study = test_support::SmallSearchStudy("worstcase", "resume-changed");
  const std::string dir = FreshDir("resume-changed");
  ASSERT_EQ(RunTool("run '" + WriteStudy(study, dir) + "' --quiet --out '" + dir + "/out'").exit_code, 0);
  const std::string before = ReadText(dir + "/out/restart.jsonl");
  study["seed"] = 4;
  const ToolResult r = RunTool("run '" + WriteStudy(study, dir) + "' --resume --out '" + dir + "/out'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the study has changed"), std::string::npos) << r.output;
  EXPECT_EQ(ReadText(dir + "/out/restart.jsonl"), before);
}

TEST(Resume, NothingToResumeIsAClearError) {
  const json study = test_support::SmallBoundaryStudy("resume-nothing");
  const std::string dir = FreshDir("resume-nothing");
  const ToolResult r = RunTool("run '" + WriteStudy(study, dir) + "' --resume --out '" + dir + "/out'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nothing to resume"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tumbledock::testing
