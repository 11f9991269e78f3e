// Outputs stay where they are told (issue 17, app/output_folder.h, core/safe_file.h): a symbolic
// link planted inside an output folder is never written through, a folder another run is using is
// refused, a foreign non-empty folder is refused without --force, a fresh run removes the previous
// report before it starts, what a killed run left is removed, a failing write leaves no temporary file and says why, a read-only
// folder is refused before any simulation, `report DIR` embeds only figures inside DIR, and an
// output path that is a file is refused. Each runs the real tool on small studies.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>

#include "run_tool.h"

namespace tumbledock::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kPrecious = "precious: must never be overwritten by tumbledock\n";

json Common(const std::string& kind, const std::string& name) {
  return {{"schema_version", 1},
          {"kind", kind},
          {"name", name},
          {"seed", 5},
          {"debris", {{"inertia_kg_m2", {1.1, 1.1, 1.1}}, {"spin_deg_s", {0, 0, 3}}}},
          {"actuators", {{"wheel_momentum_max_Nms", 1.0}}},
          {"simulation", {{"duration_s", 20}, {"output_step_s", 1}}}};
}

json Campaign(long seed, long cases, double duration_s = 20) {
  json s = Common("montecarlo", "folder-campaign");
  s["seed"] = seed;
  s["simulation"]["duration_s"] = duration_s;
  s["campaign"] = {
      {"cases", cases},
      {"parameters", {{"misalignment_mm", {{"distribution", "uniform"}, {"min", 0}, {"max", 2}}}}}};
  return s;
}

json WorstCase(long max_evaluations) {
  json s = Common("worstcase", "folder-worstcase");
  s["search"] = {{"uncertain", {{"debris_spin_direction", {{"range", "sphere"}}}}},
                 {"optimiser",
                  {{"algorithm", "DIRECT_L"}, {"local_algorithm", "none"},
                   {"max_evaluations", max_evaluations}, {"random_comparison", false}}}};
  return s;
}

std::string WriteStudy(const json& study, const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << study.dump(2);
  return path;
}

std::string RunArgs(const std::string& study, const std::string& out, const std::string& flags = "") {
  return "run '" + study + "' --quiet --threads 2 --out '" + out + "' " + flags;
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// Replaces `link` (whatever it is) by a symbolic link to `target`.
void PlantLink(const std::string& target, const std::string& link) {
  fs::remove(link);
  fs::create_symlink(target, link);
}

/// A folder tumbledock recognises as its own without running anything into it first.
std::string MarkedFolder(const std::string& path) {
  fs::create_directories(path);
  WriteText(path + "/.tumbledock", "");
  return path;
}

bool IsPng(const std::string& path) { return ReadText(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

long Lines(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  long n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

std::set<std::string> Entries(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// Starts the tool on `arguments` (argv, no shell) and returns its pid; `before_exec` runs in the
/// child first (its pid is the tool's).
template <class BeforeExec>
pid_t Spawn(const std::vector<std::string>& arguments, BeforeExec before_exec) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    before_exec();
    std::vector<char*> argv;
    const std::string tool = ToolPath();
    argv.push_back(const_cast<char*>(tool.c_str()));
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(tool.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Probe 1: gnuplot's PNGs, report.json and report.html, the data and the script are written under
// fresh names and renamed into place, so links planted at their names (and at the temporary
// names the tool used to derive from its pid) are replaced, never written through.
TEST(OutputFolder, LinksPlantedInsideTheFolderAreReplacedNeverWrittenThrough) {
  const std::string dir = FreshDir("folder-links");
  const std::string study = WriteStudy(Common("simulation", "folder-links"), dir, "study");
  const std::string out = MarkedFolder(dir + "/out");
  const std::vector<std::string> names = {"quaternion.png", "report.json", "report.html",
                                          "trajectory.csv", "plots.gp", "gnuplot.log"};
  for (const std::string& name : names) {
    WriteText(dir + "/victim-" + name, kPrecious);
    PlantLink(dir + "/victim-" + name, out + "/" + name);
  }
  // The child plants links at report.json.tmp.<its pid> before it becomes the tool.
  const pid_t pid = Spawn({"run", study, "--quiet", "--threads", "2", "--out", out}, [&] {
    for (const char* name : {"report.json", "report.html"}) {
      const std::string temp = out + "/" + name + ".tmp." + std::to_string(::getpid());
      WriteText(dir + "/victim-" + name + ".tmp", kPrecious);
      std::error_code ignored;
      fs::create_symlink(dir + "/victim-" + name + ".tmp", temp, ignored);
    }
  });
  ASSERT_EQ(Wait(pid), 0);
  for (const std::string& name : names) {
    EXPECT_EQ(ReadText(dir + "/victim-" + name), kPrecious) << name << " was written through";
  }
  for (const char* name : {"report.json", "report.html"}) {
    EXPECT_EQ(ReadText(dir + "/victim-" + std::string(name) + ".tmp"), kPrecious)
        << name << "'s temporary name was predictable";
  }
  EXPECT_TRUE(IsPng(out + "/quaternion.png"));
  EXPECT_FALSE(fs::is_symlink(out + "/quaternion.png"));
  EXPECT_FALSE(fs::is_symlink(out + "/report.json"));
  EXPECT_EQ(json::parse(ReadText(out + "/report.json"))["kind"], "simulation");
}

// Probe 1: a search's journal (evaluations.jsonl) is created afresh, not truncated through a link.
TEST(OutputFolder, ASearchJournalLinkIsReplacedNeverTruncated) {
  const std::string dir = FreshDir("folder-search-link");
  const std::string study = WriteStudy(WorstCase(12), dir, "study");
  const std::string out = MarkedFolder(dir + "/out");
  WriteText(dir + "/victim", kPrecious);
  PlantLink(dir + "/victim", out + "/evaluations.jsonl");
  const ToolResult r = RunTool(RunArgs(study, out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadText(dir + "/victim"), kPrecious);
  EXPECT_FALSE(fs::is_symlink(out + "/evaluations.jsonl"));
  EXPECT_GE(Lines(out + "/evaluations.jsonl"), 1);
}

// Probe 1: --resume continues the journal in place, so a link there is refused (exit 2) and its
// target is neither truncated nor appended to.
TEST(OutputFolder, ResumeRefusesAJournalThatIsALink) {
  const std::string dir = FreshDir("folder-resume-link");
  const std::string study = WriteStudy(Campaign(3, 3), dir, "study");
  const std::string out = dir + "/out";
  ASSERT_EQ(RunTool(RunArgs(study, out, "--stop-after 1")).exit_code, 1);
  WriteText(dir + "/victim", kPrecious);
  PlantLink(dir + "/victim", out + "/cases.jsonl");
  const ToolResult r = RunTool(RunArgs(study, out, "--resume"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(out + "/cases.jsonl"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("symbolic link"), std::string::npos) << r.output;
  EXPECT_EQ(ReadText(dir + "/victim"), kPrecious);
}

// Probe 2: a second run into a folder another run holds is refused at once (exit 2), naming the
// folder and the holder; once the holder is gone the folder is free again.
TEST(OutputFolder, ASecondRunIntoAFolderInUseIsRefused) {
  const std::string dir = FreshDir("folder-lock");
  const std::string slow = WriteStudy(Campaign(3, 400, 200), dir, "slow");
  const std::string other = WriteStudy(Campaign(7, 2), dir, "other");
  const std::string out = dir + "/out";
  const pid_t first = Spawn({"run", slow, "--quiet", "--threads", "1", "--out", out}, [] {});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(out + "/cases.jsonl") || Lines(out + "/cases.jsonl") < 1)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const ToolResult second = RunTool(RunArgs(other, out));
  const ToolResult resumed = RunTool(RunArgs(other, out, "--resume"));
  ::kill(first, SIGKILL);
  Wait(first);
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find(out + ": "), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("in use by another tumbledock run (pid " + std::to_string(first)),
            std::string::npos)
      << second.output;
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  EXPECT_NE(resumed.output.find("in use"), std::string::npos) << resumed.output;
  // The killed holder's lock went with it.
  const ToolResult after = RunTool(RunArgs(other, out));
  EXPECT_EQ(after.exit_code, 0) << after.output;
}

// Probe 2: the study check of --resume also covers the journal itself: records whose parameters
// are not the ones this study draws (another seed) are refused, not counted as resumed.
TEST(OutputFolder, ResumeRefusesAJournalOfAnotherSeed) {
  const std::string dir = FreshDir("folder-other-seed");
  const std::string seed3 = WriteStudy(Campaign(3, 4), dir, "seed3");
  const std::string seed7 = WriteStudy(Campaign(7, 4), dir, "seed7");
  ASSERT_EQ(RunTool(RunArgs(seed3, dir + "/a")).exit_code, 0);
  ASSERT_EQ(RunTool(RunArgs(seed7, dir + "/b", "--stop-after 1")).exit_code, 1);
  fs::copy_file(dir + "/a/cases.jsonl", dir + "/b/cases.jsonl",
                fs::copy_options::overwrite_existing);
  const ToolResult r = RunTool(RunArgs(seed7, dir + "/b", "--resume"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another study or seed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/b/report.json"));
  // Its own seed's study stored beside it is refused as before (the study check).
  const ToolResult changed = RunTool(RunArgs(seed3, dir + "/b", "--resume"));
  EXPECT_EQ(changed.exit_code, 2) << changed.output;
  EXPECT_NE(changed.output.find("the study has changed"), std::string::npos) << changed.output;
}

// Probe 3: a non-empty folder that is not a tumbledock output is refused without --force and
// nothing is added to it; with --force the run writes beside the files, deleting none.
TEST(OutputFolder, AForeignFolderIsRefusedUnlessForced) {
  const std::string dir = FreshDir("folder-foreign");
  const std::string study = WriteStudy(Common("simulation", "folder-foreign"), dir, "study");
  const std::string out = dir + "/thesis";
  fs::create_directories(out);
  WriteText(out + "/thesis.tex", kPrecious);
  const ToolResult r = RunTool(RunArgs(study, out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(out + ": "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is not a tumbledock output folder"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(Entries(out), std::set<std::string>{"thesis.tex"});

  const ToolResult forced = RunTool(RunArgs(study, out, "--force"));
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(ReadText(out + "/thesis.tex"), kPrecious);
  EXPECT_TRUE(fs::exists(out + "/report.json"));
  EXPECT_TRUE(fs::exists(out + "/.tumbledock"));
  // Marked now: the next run needs no --force.
  EXPECT_EQ(RunTool(RunArgs(study, out)).exit_code, 0);
  EXPECT_EQ(ReadText(out + "/thesis.tex"), kPrecious);
}

// Probe 4: a fresh run removes the previous run's report before it starts, so a run that ends
// early (here a campaign stopped after one case, as a kill would) leaves no old report beside its
// new journal, and `report DIR` has nothing stale to rebuild from.
TEST(OutputFolder, AFreshRunRemovesThePreviousReportFirst) {
  const std::string dir = FreshDir("folder-leftovers");
  const std::string simulation = WriteStudy(Common("simulation", "folder-leftovers"), dir, "sim");
  const std::string campaign = WriteStudy(Campaign(3, 3), dir, "campaign");
  const std::string out = dir + "/out";
  ASSERT_EQ(RunTool(RunArgs(simulation, out)).exit_code, 0);
  ASSERT_TRUE(fs::exists(out + "/report.json"));
  ASSERT_TRUE(fs::exists(out + "/report.html"));
  EXPECT_EQ(RunTool(RunArgs(campaign, out, "--stop-after 1")).exit_code, 1);
  EXPECT_EQ(Lines(out + "/cases.jsonl"), 1);
  EXPECT_FALSE(fs::exists(out + "/report.json"));
  EXPECT_FALSE(fs::exists(out + "/report.html"));
  EXPECT_EQ(RunTool("report '" + out + "' --quiet").exit_code, 2);
}

// What only a killed run leaves — gnuplot's staging folders, temporary files never renamed, here
// and in a part's subfolder — is gone after the next run into the folder; look-alikes, a link with
// a staging folder's name and what it points to are not touched.
TEST(OutputFolder, WhatAKilledRunLeftIsRemovedAndNothingElse) {
  const std::string dir = FreshDir("folder-killed-leftovers");
  const std::string study = WriteStudy(Common("simulation", "folder-killed-leftovers"), dir, "sim");
  const std::string out = MarkedFolder(dir + "/out");
  fs::create_directories(out + "/.gnuplot-a1B2c3");
  WriteText(out + "/.gnuplot-a1B2c3/peak.png", "half a figure");
  WriteText(out + "/report.json.tmp.0123456789ab", "{\"half\":");
  fs::create_directories(out + "/boundary/.gnuplot-Zz9yY8");
  WriteText(out + "/boundary/cases.jsonl.tmp.abcdef012345", "{");
  // Not leftovers: other names, a link named like a staging folder, and its target outside.
  const std::string outside = dir + "/outside";
  fs::create_directories(outside);
  WriteText(outside + "/keep.txt", kPrecious);
  PlantLink(outside, out + "/.gnuplot-LINK00");
  WriteText(out + "/notes.tmp.txt", kPrecious);
  WriteText(out + "/report.json.tmp.0123456789abX", kPrecious);
  fs::create_directories(out + "/.gnuplot-keep");

  ASSERT_EQ(RunTool(RunArgs(study, out)).exit_code, 0);
  EXPECT_FALSE(fs::exists(out + "/.gnuplot-a1B2c3"));
  EXPECT_FALSE(fs::exists(out + "/report.json.tmp.0123456789ab"));
  EXPECT_FALSE(fs::exists(out + "/boundary/.gnuplot-Zz9yY8"));
  EXPECT_FALSE(fs::exists(out + "/boundary/cases.jsonl.tmp.abcdef012345"));
  EXPECT_TRUE(fs::is_symlink(out + "/.gnuplot-LINK00"));
  EXPECT_EQ(ReadText(outside + "/keep.txt"), kPrecious);
  EXPECT_EQ(ReadText(out + "/notes.tmp.txt"), kPrecious);
  EXPECT_EQ(ReadText(out + "/report.json.tmp.0123456789abX"), kPrecious);
  EXPECT_TRUE(fs::is_directory(out + "/.gnuplot-keep"));
  EXPECT_TRUE(fs::exists(out + "/report.json"));
}

// Probe 4: a write that fails (the file-size limit stands in for a full disk) names the file and
// the system's reason, and leaves no temporary file behind.
TEST(OutputFolder, AFailedWriteSaysWhyAndLeavesNoTemporaryFile) {
  const std::string dir = FreshDir("folder-full");
  const std::string study = WriteStudy(Common("simulation", "folder-full"), dir, "study");
  const std::string out = dir + "/out";
  // SIGXFSZ ignored, so write(2) returns EFBIG instead of the signal ending the process.
  const ToolResult r = RunCommand("trap '' XFSZ; ulimit -f 4; exec " + ToolPath() + " " +
                                  RunArgs(study, out));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  for (const std::string& name : Entries(out)) {
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "left behind: " << name;
  }
}

// Probe 5: a folder that cannot be written is refused before the search spends its budget.
TEST(OutputFolder, AReadOnlyFolderIsRefusedBeforeAnySimulation) {
  const std::string dir = FreshDir("folder-read-only");
  const std::string study = WriteStudy(WorstCase(60), dir, "study");
  const std::string out = dir + "/out";
  fs::create_directories(out);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  // Root writes anywhere: run the tool as nobody then, for whom the folder is read-only.
  std::string prefix;
  if (::geteuid() == 0) {
    if (!fs::exists("/usr/bin/setpriv")) GTEST_SKIP() << "root without setpriv";
    prefix = "/usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  const auto start = std::chrono::steady_clock::now();
  const ToolResult r = RunCommand(prefix + ToolPath() + " " + RunArgs(study, out));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::permissions(out, fs::perms::owner_all, fs::perm_options::add);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(out + ": "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the output folder cannot be written"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Permission denied"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(out));
  RecordProperty("seconds", std::to_string(seconds));
}

// Probe 6: `report DIR` embeds only figures inside DIR: an absolute path, a "../" path and a link
// out of the folder named in report.json are left out with a note, and the page is still written.
TEST(OutputFolder, ReportEmbedsOnlyFiguresInsideTheFolder) {
  const std::string dir = FreshDir("folder-report-paths");
  const std::string study = WriteStudy(Common("simulation", "folder-report-paths"), dir, "study");
  const std::string out = dir + "/out";
  ASSERT_EQ(RunTool(RunArgs(study, out)).exit_code, 0);
  const auto figures = [&] {
    const std::string html = ReadText(out + "/report.html");
    long n = 0;
    for (std::size_t at = html.find("<figure>"); at != std::string::npos;
         at = html.find("<figure>", at + 1)) {
      ++n;
    }
    return n;
  };
  const long inside = figures();
  ASSERT_GT(inside, 0);
  // A PNG outside the folder, different from every figure inside it.
  WriteText(dir + "/outside.png", std::string("\x89PNG\r\n\x1a\n", 8) + "secret bytes outside");
  fs::create_symlink("../outside.png", out + "/link.png");
  json report = json::parse(ReadText(out + "/report.json"));
  report["result"]["files"]["escape_relative"] = "../outside.png";
  report["result"]["files"]["escape_absolute"] = fs::absolute(dir + "/outside.png").string();
  report["result"]["files"]["escape_link"] = "link.png";
  WriteText(out + "/report.json", report.dump(2));
  const ToolResult r = RunTool("report '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(figures(), inside);
  const std::string html = ReadText(out + "/report.html");
  for (const char* name : {"../outside.png", "link.png"}) {
    EXPECT_NE(html.find("figure " + std::string(name) + " was left out"), std::string::npos)
        << name;
  }
  EXPECT_NE(html.find("outside.png was left out: not a relative path"), std::string::npos);
}

// Probe 7: an output path that is an existing file is refused with exit 2; the file is untouched.
TEST(OutputFolder, AnOutputPathThatIsAFileIsRefused) {
  const std::string dir = FreshDir("folder-is-file");
  const std::string study = WriteStudy(Common("simulation", "folder-is-file"), dir, "study");
  const std::string out = dir + "/results.txt";
  WriteText(out, kPrecious);
  const ToolResult r = RunTool(RunArgs(study, out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(out + ": "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("names an existing file, not a folder"), std::string::npos) << r.output;
  EXPECT_EQ(ReadText(out), kPrecious);
}

}  // namespace
}  // namespace tumbledock::testing
