// The engine with a synthetic case function (fast): identical records for 1 and 2 threads and any
// completion order, resume after a stop or a torn line equals an uninterrupted run, a throwing
// case is a record, a changed study is refused.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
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

TEST(CampaignEngine, RecordsAreByteIdenticalForOneAndTwoThreads) {
  const std::string one = Fresh("engine-1");
  const std::string two = Fresh("engine-2");
  const CampaignRun a = RunSynthetic(one, 1, false);
  const CampaignRun b = RunSynthetic(two, 2, false);
  ASSERT_TRUE(a.complete);
  ASSERT_TRUE(b.complete);
  EXPECT_EQ(Read(one + "/cases.jsonl"), Read(two + "/cases.jsonl"));
  EXPECT_EQ(Summarise(a.records, 40).dump(), Summarise(b.records, 40).dump());
}

TEST(CampaignEngine, AThrowingCaseIsARecordAndTheCampaignCompletes) {
  const std::string dir = Fresh("engine-throw");
  const CampaignRun run = RunSynthetic(dir, 2, false);
  ASSERT_TRUE(run.complete);
  ASSERT_EQ(run.records.size(), 40u);
  EXPECT_EQ(run.records[3].status, "error");
  EXPECT_EQ(run.records[3].message, "synthetic failure of case 3");
  EXPECT_EQ(Summarise(run.records, 40)["status_counts"]["error"], 1);
}

TEST(CampaignEngine, ResumeAfterAStopEqualsAnUninterruptedRun) {
  const std::string whole = Fresh("engine-whole");
  const std::string parts = Fresh("engine-parts");
  RunSynthetic(whole, 1, false);
  const CampaignRun first = RunSynthetic(parts, 2, false, 11);
  EXPECT_FALSE(first.complete);
  EXPECT_GE(first.records.size(), 11u);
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
  for (const CaseRecord& r : rest.records) not_ok_now += r.index >= 5 && r.status != "ok" ? 1 : 0;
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

}  // namespace
}  // namespace tumbledock::analysis
