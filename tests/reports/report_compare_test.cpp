// The comparison behind the report regression check (scripts/check-reports.sh): it must pass
// equal reports and reports within tolerance, and name every difference beyond it.
#include "report_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tumbledock::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Data(const std::string& name) { return std::string(TUMBLEDOCK_SOURCE_DIR) + "/tests/reports/testdata/" + name; }

json Load(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

std::vector<Mismatch> CompareWithCommitted(const std::string& name) {
  return CompareFiles(Data("committed.json"), Data(name), "report.json");
}

std::vector<std::string> Wheres(const std::vector<Mismatch>& mismatches) {
  std::vector<std::string> wheres;
  for (const Mismatch& m : mismatches) wheres.push_back(m.where);
  std::sort(wheres.begin(), wheres.end());
  return wheres;
}

std::string Describe(const std::vector<Mismatch>& mismatches) {
  std::ostringstream s;
  for (const Mismatch& m : mismatches) s << m.where << ": " << m.committed << " vs " << m.regenerated << " (" << m.what << ")\n";
  return s.str();
}

const Mismatch* Find(const std::vector<Mismatch>& mismatches, const std::string& where) {
  for (const Mismatch& m : mismatches)
    if (m.where == where) return &m;
  return nullptr;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(TUMBLEDOCK_BINARY_DIR) / "test-output" / "report_compare" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(NumbersAgree, RelativeWithAnAbsoluteFloor) {
  EXPECT_TRUE(NumbersAgree(1.0, 1.0));
  EXPECT_TRUE(NumbersAgree(1e5, 1e5 * (1.0 + 0.9 * kRelativeTolerance)));
  EXPECT_FALSE(NumbersAgree(1e5, 1e5 * (1.0 + 2.0 * kRelativeTolerance)));
  EXPECT_TRUE(NumbersAgree(0.0, 0.5 * kAbsoluteFloor));  // never relative to an exact zero
  EXPECT_FALSE(NumbersAgree(0.0, 2.0 * kAbsoluteFloor));
  EXPECT_TRUE(NumbersAgree(-0.0, 0.0));
  EXPECT_FALSE(NumbersAgree(1.0, -1.0));
}

TEST(PointerMatches, AStarIsOneSegmentAndAPatternSkipsItsSubtree) {
  EXPECT_TRUE(PointerMatches("/provenance", "/provenance"));
  EXPECT_TRUE(PointerMatches("/provenance", "/provenance/threads"));
  EXPECT_FALSE(PointerMatches("/provenance", "/provenance_note"));
  EXPECT_FALSE(PointerMatches("/provenance", "/result/provenance"));
  EXPECT_TRUE(PointerMatches("/result/parts/*/wall_time_s", "/result/parts/nominal/wall_time_s"));
  EXPECT_FALSE(PointerMatches("/result/parts/*/wall_time_s", "/result/parts/wall_time_s"));
  EXPECT_FALSE(PointerMatches("/result/wall_time_s", "/result/units/wall_time_s"));
}

TEST(CompareReports, EqualReportsAgreeWhateverTheProvenanceAndWallTimes) {
  const std::vector<Mismatch> m = CompareWithCommitted("equal.json");
  EXPECT_TRUE(m.empty()) << Describe(m);
}

TEST(CompareReports, NumbersWithinTheToleranceAgree) {
  const std::vector<Mismatch> m = CompareWithCommitted("within_tolerance.json");
  EXPECT_TRUE(m.empty()) << Describe(m);
  // ... but they are not the same numbers: the tolerance is what lets them pass.
  EXPECT_NE(Load(Data("committed.json"))["result"], Load(Data("within_tolerance.json"))["result"]);
}

TEST(CompareReports, NumbersBeyondTheToleranceAreEachReportedWithBothValues) {
  const std::vector<Mismatch> m = CompareWithCommitted("beyond_tolerance.json");
  EXPECT_EQ(Wheres(m), (std::vector<std::string>{"report.json#/result/axes/1", "report.json#/result/near_zero",
                                                 "report.json#/result/peak_thrust"}))
      << Describe(m);
  const Mismatch* thrust = Find(m, "report.json#/result/peak_thrust");
  ASSERT_NE(thrust, nullptr);
  EXPECT_EQ(thrust->committed, "13.241126797667102");  // every digit, as written
  EXPECT_EQ(thrust->regenerated, "13.241126797799513");
}

TEST(CompareReports, MissingAndExtraKeysLengthsTypesAndExactValuesAreAllReported) {
  const std::vector<Mismatch> m = CompareWithCommitted("missing_key.json");
  EXPECT_EQ(Wheres(m), (std::vector<std::string>{
                           "report.json#/result/axes",               // length 3 vs 2
                           "report.json#/result/capture_time_s",     // missing
                           "report.json#/result/captured",           // bool
                           "report.json#/result/control_steps",      // integer, exact
                           "report.json#/result/extra",              // not in the committed report
                           "report.json#/result/saturation_time_s",  // null vs number
                           "report.json#/result/status",             // string
                           "report.json#/result/units/wall_time_s",  // a unit, not the ignored time
                       }))
      << Describe(m);
  EXPECT_EQ(Find(m, "report.json#/result/capture_time_s")->regenerated, "(absent)");
  EXPECT_EQ(Find(m, "report.json#/result/extra")->committed, "(absent)");
  EXPECT_EQ(Find(m, "report.json#/result/axes")->regenerated, "2 elements");
}

TEST(CompareReports, OnlyTheListedNotReproducibleValuesAreIgnored) {
  const std::vector<Mismatch> m = CompareWithCommitted("ignored_key.json");
  EXPECT_TRUE(m.empty()) << Describe(m);
  // The same differences under another file name are not ignored: the rules name report.json.
  const std::vector<Mismatch> other = CompareFiles(Data("committed.json"), Data("ignored_key.json"), "other.json");
  EXPECT_EQ(Wheres(other), (std::vector<std::string>{"other.json#/provenance", "other.json#/result/campaign/cases_per_second",
                                                     "other.json#/result/parts/nominal/wall_time_s",
                                                     "other.json#/result/wall_time_s"}))
      << Describe(other);
}

TEST(CompareReports, JsonLinesCsvAndGnuplotTablesAreComparedCellByCell) {
  const fs::path a = FreshDir("tables_a"), b = FreshDir("tables_b");
  Write(a / "cases.jsonl", "{\"index\":0,\"peak\":1.5}\n{\"index\":1,\"peak\":2.5}\n");
  Write(b / "cases.jsonl", "{\"index\":0,\"peak\":1.5}\n{\"index\":1,\"peak\":2.6}\n");
  Write(a / "trajectory.csv", "t,x,y\n0,1.0,2\n0.5,1.25,3\n");
  Write(b / "trajectory.csv", "t,x,y\n0,1.0000000000001,2\n0.5,1.5,3\n");
  Write(a / "points.dat", "# k omega\n1 21.5\n\n2 8.25\n");
  Write(b / "points.dat", "# k omega\n1 21.5\n\n2 8.5\n3 1\n");
  const std::vector<Mismatch> m = CompareFolders(a, b).mismatches;
  EXPECT_EQ(Wheres(m), (std::vector<std::string>{"cases.jsonl:2#/peak", "points.dat", "points.dat:4 column 2",
                                                 "trajectory.csv:3 column x"}))
      << Describe(m);
}

TEST(CompareReports, AFileOnOneSideOnlyIsAMismatch) {
  const fs::path a = FreshDir("files_a"), b = FreshDir("files_b");
  Write(a / "report.json", "{}");
  Write(a / "sub" / "report.json", "{}");
  Write(a / "figure.png", "x");
  Write(b / "report.json", "{}");
  Write(b / "evidence.jsonl", "{}\n");
  const FolderComparison c = CompareFolders(a, b);
  EXPECT_EQ(Wheres(c.mismatches), (std::vector<std::string>{"evidence.jsonl", "figure.png", "sub/report.json"}))
      << Describe(c.mismatches);
}

// A run's resume cache and folder marker are not results: left beside a report regenerated in
// place, or written by the regeneration, on either side they are no mismatch (any other file is).
TEST(CompareReports, TheResumeCacheAndTheFolderMarkerAreNotResults) {
  const fs::path a = FreshDir("cache_a"), b = FreshDir("cache_b");
  Write(a / "report.json", "{}");
  Write(a / "restart.jsonl", "{\"key\": 1}\n");
  Write(a / ".tumbledock", "a");
  Write(a / "sub" / "restart.jsonl", "x\n");
  Write(b / "report.json", "{}");
  Write(b / ".tumbledock", "b");
  EXPECT_TRUE(CompareFolders(a, b).mismatches.empty()) << Describe(CompareFolders(a, b).mismatches);
  Write(a / "restart.json", "{}");  // a near name is still a file on one side only
  EXPECT_EQ(Wheres(CompareFolders(a, b).mismatches), (std::vector<std::string>{"restart.json"}));
}

// The check can fail on a real report: a copy of the committed paper-nominal folder with one
// number changed in its 10th significant digit is reported at that number and nowhere else.
TEST(CompareReports, APerturbedCommittedNumberIsFound) {
  const fs::path committed = fs::path(TUMBLEDOCK_SOURCE_DIR) / "reports" / "paper-nominal";
  const fs::path copy = FreshDir("perturbed") / "paper-nominal";
  fs::copy(committed, copy, fs::copy_options::recursive);
  json report = Load((copy / "report.json").string());
  const double thrust = report["result"]["peak_thrust"].get<double>();
  report["result"]["peak_thrust"] = thrust * (1.0 + 1e-10);
  std::ofstream(copy / "report.json") << report.dump(2);

  const FolderComparison c = CompareFolders(committed, copy);
  EXPECT_GT(c.files_compared, 1);  // report.json and trajectory.csv
  ASSERT_EQ(c.mismatches.size(), 1u) << Describe(c.mismatches);
  EXPECT_EQ(c.mismatches[0].where, "report.json#/result/peak_thrust");
  EXPECT_EQ(c.mismatches[0].committed, json(thrust).dump());
}

}  // namespace
}  // namespace tumbledock::reports
