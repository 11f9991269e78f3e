// The estimate printed before a run (app/run_estimate.h) against what runs really spent: every
// committed study's report (reports/<name>/report.json, written by the run itself) records its
// simulations, and the estimate's "at most" must hold for each — for every kind, at the scale of
// real studies. No simulation runs here.
#include "app/run_estimate.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/input_limits.h"
#include "schema/json_io.h"
#include "study/study.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The simulations a committed report says its run made (each kind names them its own way).
double SimulationsOf(const json& report) {
  const json& r = report.at("result");
  const std::string kind = report.at("kind").get<std::string>();
  if (kind == "simulation") return 1.0;
  if (kind == "montecarlo" || kind == "sweep") return r.at("campaign").at("cases").get<double>();
  if (kind == "design" || kind == "sizing") return r.at("evaluations").get<double>();
  return r.at("simulations").get<double>();
}

TEST(RunEstimate, EveryCommittedStudySpentAtMostItsEstimate) {
  const fs::path root(TUMBLEDOCK_SOURCE_DIR);
  int compared = 0;
  for (const fs::directory_entry& f : fs::directory_iterator(root / "studies")) {
    if (f.path().extension() != ".json") continue;
    const study::Study s = study::LoadStudy(f.path().string());
    const fs::path report = root / "reports" / s.name / "report.json";
    ASSERT_TRUE(fs::exists(report)) << report;
    const double spent = SimulationsOf(schema::ReadJsonFile(report.string(), kMaxReportFileBytes));
    const RunEstimate e = EstimateRun(s);
    EXPECT_GE(e.simulations, spent) << s.name;
    EXPECT_GT(e.control_steps, 0.0) << s.name;
    EXPECT_GT(e.output_bytes, kFiguresBytes - 1.0) << s.name;
    // What a campaign runs is known exactly.
    if (s.kind == study::StudyKind::kMonteCarlo || s.kind == study::StudyKind::kSweep) {
      EXPECT_EQ(e.simulations, spent) << s.name;
    }
    ++compared;
  }
  EXPECT_GE(compared, 19);  // every kind is among the committed studies
}

TEST(RunEstimate, AFeasibilityStudyIsTheSumOfItsParts) {
  const fs::path root(TUMBLEDOCK_SOURCE_DIR);
  const study::Study s = study::LoadStudy((root / "studies" / "feasibility-cubesat.json").string());
  const RunEstimate whole = EstimateRun(s);
  // The Monte Carlo part alone runs the campaign's cases; the parts add searches on top.
  EXPECT_GT(whole.simulations, static_cast<double>(s.campaign.cases));
  EXPECT_GT(whole.output_bytes, whole.simulations * kEvidenceRecordBytes);
}

TEST(RunEstimate, DescribeSaysTheCeilingAndTheThreads) {
  RunEstimate e;
  e.simulations = 2310;
  e.control_steps = 1.4e7;
  e.output_bytes = 5.2e6;
  // 1.4e7 steps × 15 µs / 2 threads = 105 s.
  EXPECT_DOUBLE_EQ(e.TimeCeiling(2), 1.4e7 * kSecondsPerControlStep / 2.0);
  EXPECT_EQ(Describe(e, 2),
            "at most 2,310 simulations (1.4e+07 control steps): at most 1.8 min on 2 threads; "
            "about 5.2 MB written");
  e.simulations = 1;
  e.control_steps = 6000;
  e.output_bytes = 2.6e6;
  EXPECT_EQ(Describe(e, 1),
            "at most 1 simulation (6,000 control steps): at most 0.1 s on 1 thread; about 2.6 MB "
            "written");
  // Under MPI the workers are ranks × threads, and the line says which.
  EXPECT_EQ(Describe(e, 2, 4),
            "at most 1 simulation (6,000 control steps): at most 0.0 s on 4 ranks x 2 threads; "
            "about 2.6 MB written");
  e.boundary = true;  // a ceiling twenty times what boundaries spend is said to be one
  EXPECT_NE(Describe(e, 1).find("the committed boundaries spent 4-7 % of this"), std::string::npos);
}

}  // namespace
}  // namespace tumbledock::app
