// The engine with a synthetic case function (fast): identical records for 1 and 2 threads and any
// completion order, resume after a stop or a torn line equals an uninterrupted run, a throwing
// case is a record, a changed study is refused; the statistics of the journal read back streamed
// equal those of the records in memory, and no record outlives its journal line.
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <optional>
#include <thread>
#include <vector>

#include "analysis/campaign.h"
#include "analysis/statistics.h"
#include "core/error.h"

namespace tumbledock::analysis {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  const fs::path dir = fs::path(TUMBLEDOCK_BINARY_DIR) / "test-output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CampaignDesign Design(long n) {
  CampaignDesign d;
  d.seed = 7;
  d.cases = n;
  d.sampling = Sampling::kRandom;
  d.parameters = {{"x", DistributionKind::kUniform, 1, 0.0, 2.0, {}, {}, {}},
                  {"dir", DistributionKind::kSphere, 3, 0, 0, {}, {}, {}}};
  return d;
}

/// A synthetic case: peak = x² + dir_z, saturated when peak > 1.5; case 3 throws; a random
/// (index-dependent) sleep shuffles the completion order across threads.
CaseOutcome Synthetic(const CaseParameters& p) {
  if (p.index == 3) throw std::runtime_error("synthetic failure of case 3");
  std::this_thread::sleep_for(std::chrono::milliseconds((p.index * 7919) % 13));
  CaseOutcome o;
  const double x = (*p.Find("x"))[0];
  o.metrics.peak_wheel_momentum = x * x + (*p.Find("dir"))[2];
  o.metrics.captured = x < 1.8;
  o.metrics.saturated = o.metrics.peak_wheel_momentum > 1.5;
  o.metrics.status = o.metrics.captured ? sim::RunStatus::kOk : sim::RunStatus::kNotCaptured;
  o.wheel_momentum_limit = 1.5;
  return o;
}

CampaignRun RunSynthetic(const std::string& dir, int threads, bool resume, long stop_after = -1,
                const std::string& study = "{\"study\": 1}",
                engine::ProgressObserver progress = {}) {
  CampaignOptions o;
  o.directory = dir;
  o.threads = threads;
  o.resume = resume;
  o.study_text = study;
  o.progress = std::move(progress);
  o.stop_after = stop_after;
  return RunCampaign(CaseSampler(Design(40)), Synthetic, o);
}

/// The campaign's records, read back from its journal.
std::vector<CaseRecord> Records(const CampaignRun& run) {
  std::vector<CaseRecord> records;
  run.Records()([&](const CaseRecord& r) { records.push_back(r); });
  return records;
}

TEST(CampaignEngine, RecordsAreByteIdenticalForOneAndTwoThreads) {
  const std::string one = Fresh("engine-1");
  const std::string two = Fresh("engine-2");
  const CampaignRun a = RunSynthetic(one, 1, false);
  const CampaignRun b = RunSynthetic(two, 2, false);
  ASSERT_TRUE(a.complete);
  ASSERT_TRUE(b.complete);
  EXPECT_EQ(Read(one + "/cases.jsonl"), Read(two + "/cases.jsonl"));
  EXPECT_EQ(Summarise(a.Records(), 40).dump(), Summarise(b.Records(), 40).dump());
}

TEST(CampaignEngine, AThrowingCaseIsARecordAndTheCampaignCompletes) {
  const std::string dir = Fresh("engine-throw");
  const CampaignRun run = RunSynthetic(dir, 2, false);
  ASSERT_TRUE(run.complete);
  const std::vector<CaseRecord> records = Records(run);
  ASSERT_EQ(records.size(), 40u);
  EXPECT_EQ(run.finished, 40);
  EXPECT_EQ(records[3].status, "error");
  EXPECT_EQ(records[3].message, "synthetic failure of case 3");
  EXPECT_EQ(Summarise(run.Records(), 40)["status_counts"]["error"], 1);
}

TEST(CampaignEngine, ResumeAfterAStopEqualsAnUninterruptedRun) {
  const std::string whole = Fresh("engine-whole");
  const std::string parts = Fresh("engine-parts");
  RunSynthetic(whole, 1, false);
  const CampaignRun first = RunSynthetic(parts, 2, false, 11);
  EXPECT_FALSE(first.complete);
  EXPECT_GE(first.finished, 11);
  const CampaignRun rest = RunSynthetic(parts, 2, true);
  EXPECT_TRUE(rest.complete);
  EXPECT_EQ(rest.resumed + rest.ran, 40);
  EXPECT_EQ(Read(whole + "/cases.jsonl"), Read(parts + "/cases.jsonl"));
}

TEST(CampaignEngine, ResumeDropsATornLastLine) {
  const std::string whole = Fresh("engine-torn-whole");
  const std::string torn = Fresh("engine-torn");
  RunSynthetic(whole, 1, false);
  RunSynthetic(torn, 1, false, 5);
  {
    std::ofstream out(torn + "/cases.jsonl", std::ios::app);
    out << "{\"index\": 17, \"status\": \"ok\", \"parame";  // a kill mid-write
  }
  const CampaignRun rest = RunSynthetic(torn, 2, true);
  EXPECT_EQ(rest.resumed, 5);
  EXPECT_TRUE(rest.complete);
  EXPECT_EQ(Read(whole + "/cases.jsonl"), Read(torn + "/cases.jsonl"));
}

TEST(CampaignEngine, ProgressCountsEachCaseOnceInOrderFromTheResumedOnes) {
  const std::string dir = Fresh("engine-progress");
  RunSynthetic(dir, 1, false, 5);
  std::vector<engine::ProgressEvent> events;
  // Observers are called serialised (engine/progress.h): no lock here, two threads.
  const CampaignRun rest = RunSynthetic(dir, 2, true, -1, "{\"study\": 1}",
                                        [&](const engine::ProgressEvent& e) { events.push_back(e); });
  ASSERT_TRUE(rest.complete);
  ASSERT_EQ(static_cast<long>(events.size()), rest.ran);
  for (std::size_t k = 0; k < events.size(); ++k) {
    EXPECT_EQ(events[k].unit, "cases");
    EXPECT_EQ(events[k].total, 40);
    EXPECT_EQ(events[k].done, static_cast<double>(rest.resumed + 1 + static_cast<long>(k)));
  }
  // Not ok: the cases run now whose status is not ok (case 3, which throws, was resumed).
  long not_ok_now = 0;
  for (const CaseRecord& r : Records(rest)) not_ok_now += r.index >= 5 && r.status != "ok" ? 1 : 0;
  EXPECT_EQ(events.back().done, 40);
  EXPECT_EQ(events.back().not_ok, not_ok_now);
}

TEST(CampaignEngine, ResumeOfAChangedStudyIsRefused) {
  const std::string dir = Fresh("engine-changed");
  RunSynthetic(dir, 1, false, 3);
  try {
    RunSynthetic(dir, 1, true, -1, "{\"study\": 2}");
    FAIL() << "resume of a changed study must throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("changed"), std::string::npos) << e.what();
  }
}

TEST(CampaignEngine, ResumeKeepsTheFirstOfDuplicateLinesAndDropsForeignIndices) {
  const std::string whole = Fresh("engine-dup-whole");
  const std::string dup = Fresh("engine-dup");
  RunSynthetic(whole, 1, false);
  RunSynthetic(dup, 1, false, 5);
  std::string first_line;
  {
    std::ifstream in(dup + "/cases.jsonl");
    std::getline(in, first_line);
  }
  {
    std::ofstream out(dup + "/cases.jsonl", std::ios::app);
    out << first_line << "\n";  // case 0 again
    out << R"({"index":99,"status":"ok","message":"","parameters":{},"metrics":null})" << "\n";
  }
  const CampaignRun rest = RunSynthetic(dup, 2, true);
  EXPECT_EQ(rest.resumed, 5);
  EXPECT_EQ(rest.ran, 35);
  ASSERT_TRUE(rest.complete);
  EXPECT_EQ(Read(whole + "/cases.jsonl"), Read(dup + "/cases.jsonl"));
}

/// The correlation as the statistics computed it with every record in memory (before issue 19's
/// streamed two passes): columns gathered, then means, then deviations. An independent reference.
std::optional<double> InMemoryCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2) return std::nullopt;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0) return std::nullopt;
  return sxy / std::sqrt(sxx * syy);
}

TEST(CampaignEngine, StatisticsOfTheStreamedJournalEqualThoseOfTheRecordsInMemory) {
  const std::string dir = Fresh("engine-streamed");
  const CampaignRun run = RunSynthetic(dir, 2, false);
  ASSERT_TRUE(run.complete);
  // The same cases evaluated in memory, never written (EvaluateCases).
  const CaseSampler sampler(Design(40));
  std::vector<CaseParameters> cases;
  for (long i = 0; i < 40; ++i) cases.push_back(sampler.Case(i));
  const std::vector<CaseRecord> in_memory = EvaluateCases(cases, Synthetic, 1);
  const nlohmann::json streamed = Summarise(run.Records(), 40);
  EXPECT_EQ(streamed.dump(), Summarise(in_memory, 40).dump());

  // Each correlation bit for bit as the in-memory algorithm gives it.
  std::vector<double> x, z, peak;
  for (const CaseRecord& r : in_memory) {
    if (!r.has_metrics) continue;
    x.push_back((*CaseParameters{r.index, r.parameters}.Find("x"))[0]);
    z.push_back((*CaseParameters{r.index, r.parameters}.Find("dir"))[2]);
    peak.push_back(r.peak_wheel_momentum);
  }
  const nlohmann::json& c = streamed["correlation_with_peak_wheel_momentum"];
  ASSERT_TRUE(c["x"].is_number()) << c.dump();
  EXPECT_EQ(c["x"].get<double>(), *InMemoryCorrelation(x, peak));
  EXPECT_EQ(c["dir[2]"].get<double>(), *InMemoryCorrelation(z, peak));
  EXPECT_EQ(streamed["finished_cases"], 40);
}

/// A case whose record is large (a 64 kB message): kept records would show in the heap.
constexpr std::size_t kBigMessage = 64 * 1024;
constexpr long kBigCases = 300;  // ≈ 38 MB of records if every one were kept (message + line)
/// Heap growth allowed while the campaign runs: a few records in flight, the journal's 1 MiB
/// rewrite block and its per-case offsets; far below the ≈ 38 MB of kept records.
constexpr double kHeapGrowthCeiling = 8e6;  // [B]

CaseOutcome BigRecord(const CaseParameters& p) {
  CaseOutcome o;
  o.metrics.peak_wheel_momentum = (*p.Find("x"))[0];
  o.metrics.status = sim::RunStatus::kNotCaptured;
  o.metrics.message = std::string(kBigMessage, static_cast<char>('a' + p.index % 26));
  return o;
}

TEST(CampaignEngine, NoRecordIsKeptAfterItsJournalLine) {
  const std::string dir = Fresh("engine-flat");
  CampaignOptions o;
  o.directory = dir;
  o.threads = 2;
  o.study_text = "{\"study\": \"flat\"}";
  const double heap_before = static_cast<double>(mallinfo2().uordblks);
  double heap_peak = heap_before;
  // Observers are serialised (engine/progress.h): measured once per finished case.
  o.progress = [&](const engine::ProgressEvent&) {
    heap_peak = std::max(heap_peak, static_cast<double>(mallinfo2().uordblks));
  };
  const CampaignRun run = RunCampaign(CaseSampler(Design(kBigCases)), BigRecord, o);
  ASSERT_TRUE(run.complete);
  EXPECT_LT(heap_peak - heap_before, kHeapGrowthCeiling)
      << "heap grew by " << heap_peak - heap_before << " B over " << kBigCases << " cases";
  // The records read back whole (each line crosses the reader's 1 MiB blocks), in index order.
  long next = 0;
  run.Records()([&](const CaseRecord& r) {
    EXPECT_EQ(r.index, next++);
    EXPECT_EQ(r.message.size(), kBigMessage);
    EXPECT_EQ(r.message.front(), static_cast<char>('a' + r.index % 26));
  });
  EXPECT_EQ(next, kBigCases);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tumbledock::analysis
