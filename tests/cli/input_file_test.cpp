// Study files that cannot live in the gallery (tests/cli/bad_studies): a NUL byte, a FIFO,
// /dev/zero, a file above the size limit, and command-line resource bombs (--threads). Each must
// be refused with exit 2 and a message naming the file and the limit, before anything is read
// at length or run: every command here runs under `timeout`, so a hang fails the test instead of
// stalling the suite.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/input_limits.h"
#include "run_tool.h"

namespace tumbledock::testing {
namespace {

namespace fs = std::filesystem;

/// A command that hangs (a FIFO read) or runs away (/dev/zero) is cut off after this long; a
/// refusal takes milliseconds.
constexpr int kTimeoutSeconds = 20;
/// `timeout` exits with 124 when it had to stop the command.
constexpr int kTimedOut = 124;

ToolResult RunToolWithTimeout(const std::string& arguments) {
  return RunCommand("timeout " + std::to_string(kTimeoutSeconds) + " " + ToolPath() + " " +
                    arguments);
}

const std::string kValidStudy =
    R"({"schema_version": 1, "kind": "simulation", "name": "input-file", "simulation": {"duration_s": 5}})";

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

/// validate and run both refuse `path` with exit 2, name it and say each of `expect`; run writes
/// no report.
void ExpectRefused(const std::string& path, const std::vector<std::string>& expect) {
  const ToolResult validate = RunToolWithTimeout("validate '" + path + "'");
  EXPECT_NE(validate.exit_code, kTimedOut) << "validate hung on " << path;
  EXPECT_EQ(validate.exit_code, 2) << validate.output;
  EXPECT_NE(validate.output.find(path), std::string::npos) << validate.output;
  for (const std::string& e : expect) {
    EXPECT_NE(validate.output.find(e), std::string::npos) << "expected \"" << e << "\" in:\n"
                                                          << validate.output;
  }
  const std::string out = FreshDir("input-file-run");
  const ToolResult run = RunToolWithTimeout("run '" + path + "' --quiet --out '" + out + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_FALSE(fs::exists(out + "/report.json"));
}

TEST(InputFile, NulByteAfterAValidStudyIsRefusedWithItsPosition) {
  const std::string dir = FreshDir("input-nul");
  // nlohmann's parser takes a NUL for the end of the input: without the check this validated.
  const std::string path =
      WriteFile(dir, "nul.json", kValidStudy + std::string(" \0 garbage", 10));
  ExpectRefused(path, {"NUL byte", "line 1, column " + std::to_string(kValidStudy.size() + 2)});
}

TEST(InputFile, NulByteInsideAStringIsRefused) {
  const std::string dir = FreshDir("input-nul-string");
  const std::string path = WriteFile(
      dir, "nul-string.json",
      std::string(R"({"schema_version": 1, "kind": "simulation", "description": "a)") +
          std::string(1, '\0') + R"(b"})");
  ExpectRefused(path, {"NUL byte"});
}

TEST(InputFile, FifoIsRefusedWithoutWaitingForAWriter) {
  const std::string dir = FreshDir("input-fifo");
  const std::string path = dir + "/study.json";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  ExpectRefused(path, {"not a regular file", "FIFO"});
}

TEST(InputFile, CharacterDeviceIsRefusedBeforeItIsRead) {
  // /dev/zero never ends: read, it grew past 8 GB.
  ExpectRefused("/dev/zero", {"not a regular file", "character device"});
}

TEST(InputFile, FileAboveTheSizeLimitIsRefusedBeforeItIsRead) {
  const std::string dir = FreshDir("input-size");
  // A valid study padded with spaces to one byte past the limit: only its size is wrong.
  std::string text = kValidStudy;
  text.resize(static_cast<std::size_t>(kMaxStudyFileBytes) + 1, ' ');
  const std::string path = WriteFile(dir, "large.json", text);
  // Appended, not concatenated with +: GCC 12 reports a false -Warray-bounds on the latter here.
  std::string size = std::to_string(kMaxStudyFileBytes + 1);
  size.append(" bytes");
  std::string limit = "limit of ";
  limit.append(std::to_string(kMaxStudyFileBytes)).append(" bytes (16 MiB)");
  ExpectRefused(path, {size, limit});
}

TEST(InputFile, FileAtTheSizeLimitIsRead) {
  const std::string dir = FreshDir("input-size-limit");
  std::string text = kValidStudy;
  text.resize(static_cast<std::size_t>(kMaxStudyFileBytes), ' ');
  const std::string path = WriteFile(dir, "at-limit.json", text);
  const ToolResult r = RunToolWithTimeout("validate '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(InputFile, SymlinkToAStudyIsFollowed) {
  const std::string dir = FreshDir("input-symlink");
  const std::string target = WriteFile(dir, "study.json", kValidStudy);
  fs::create_symlink(target, dir + "/link.json");
  const ToolResult r = RunToolWithTimeout("validate '" + dir + "/link.json'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// --threads above the limit is a usage error (exit 2) naming the limit; 100000 crashed in the
// OpenMP runtime and 50000 exited 1 after 2.2 GB.
TEST(CommandLineLimits, ThreadsAboveTheLimitAreRefused) {
  const std::string dir = FreshDir("threads-limit");
  const std::string study = WriteFile(dir, "s.json", kValidStudy);
  for (const std::string threads : {"100000", "1025", "4294967297", "2.5", "x"}) {
    const ToolResult r =
        RunToolWithTimeout("run '" + study + "' --quiet --threads " + threads + " --out '" + dir + "/out'");
    EXPECT_EQ(r.exit_code, 2) << threads << "\n" << r.output;
    EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out/report.json")) << threads;
  }
  const ToolResult r = RunToolWithTimeout("run '" + study + "' --quiet --threads 100000");
  EXPECT_NE(r.output.find("0.." + std::to_string(kMaxThreads)), std::string::npos) << r.output;
}

// The limit itself must work: a campaign on kMaxThreads threads (far more than the cases).
TEST(CommandLineLimits, ThreadsAtTheLimitRun) {
  const std::string dir = FreshDir("threads-at-limit");
  const std::string study = WriteFile(
      dir, "mc.json",
      R"({"schema_version": 1, "kind": "montecarlo", "name": "threads", "simulation": {"duration_s": 2},
          "campaign": {"cases": 3, "parameters": {"misalignment_mm": {"distribution": "uniform", "min": 0, "max": 5}}}})");
  const ToolResult r = RunToolWithTimeout("run '" + study + "' --quiet --threads " +
                                          std::to_string(kMaxThreads) + " --out '" + dir + "/out'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/out/report.json"));
}

}  // namespace
}  // namespace tumbledock::testing
