// Every studies/*.json against schemas/study.schema.json and every committed reports/**/report.json
// against schemas/report.schema.json, twice: with our valijson path (schema::ValidateWithSchema,
// what the tool uses) and with Debian's python3-jsonschema (an independent implementation, run by
// tests/schemas/validate_with_jsonschema.py, which also checks that every study key is described).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/input_limits.h"
#include "schema/json_io.h"
#include "schema/schema_validation.h"

namespace tumbledock {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> Files(const fs::path& dir, const std::string& name_or_ext, bool recursive) {
  std::vector<fs::path> out;
  const auto take = [&](const fs::directory_entry& e) {
    if (!e.is_regular_file()) return;
    if (e.path().filename() == name_or_ext || e.path().extension() == name_or_ext) out.push_back(e.path());
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) take(e);
  } else {
    for (const auto& e : fs::directory_iterator(dir)) take(e);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const fs::path kRoot = TUMBLEDOCK_SOURCE_DIR;

TEST(SchemaCrossCheck, EveryStudyValidatesWithValijson) {
  const std::vector<fs::path> studies = Files(kRoot / "studies", ".json", false);
  ASSERT_FALSE(studies.empty());
  for (const fs::path& p : studies) {
    const std::vector<ConfigIssue> issues =
        schema::ValidateWithSchema(schema::ReadJsonFile(p.string(), kMaxStudyFileBytes), schema::StudySchema(), p.string());
    EXPECT_TRUE(issues.empty()) << FormatIssues(issues);
  }
}

TEST(SchemaCrossCheck, EveryCommittedReportValidatesWithValijson) {
  const std::vector<fs::path> reports = Files(kRoot / "reports", "report.json", true);
  ASSERT_FALSE(reports.empty());
  for (const fs::path& p : reports) {
    const std::vector<ConfigIssue> issues =
        schema::ValidateWithSchema(schema::ReadJsonFile(p.string(), kMaxReportFileBytes), schema::ReportSchema(), p.string());
    EXPECT_TRUE(issues.empty()) << FormatIssues(issues);
  }
}

TEST(SchemaCrossCheck, PythonJsonschemaAgrees) {
  const std::string python = TUMBLEDOCK_PYTHON3;
  const std::string probe = python + " -c 'import jsonschema' 2>/dev/null";
  if (python.empty() || std::system(probe.c_str()) != 0) {
    GTEST_SKIP() << "python3 with jsonschema not found (Debian: python3-jsonschema, installed by "
                    "scripts/install-deps.sh)";
  }
  const std::string command = python + " " + (kRoot / "tests/schemas/validate_with_jsonschema.py").string() +
                              " " + kRoot.string() + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = ::pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(output.find(" 0 problems"), std::string::npos) << output;
}

}  // namespace
}  // namespace tumbledock
