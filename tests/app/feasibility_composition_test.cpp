// The feasibility composition in memory (app/run_feasibility.cpp), no browser and no executable:
// a small study's parts run through app::Run, and what the composition holds is checked against
// what does not depend on it — the parts' own files, a nominal run simulated here, and the
// requirement rules applied to the evidence again.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "app/run_job.h"
#include "core/input_limits.h"
#include "feasibility/requirement_table.h"
#include "schema/json_io.h"
#include "study/study.h"
#include "support/studies.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<json> ReadLines(const fs::path& path) {
  std::vector<json> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(json::parse(line));
  }
  return lines;
}

struct Composed {
  study::Study study;
  feasibility::FeasibilityOutcome outcome;
  fs::path dir;
};

Composed Compose(bool with_search, const std::string& folder) {
  Composed c{study::LoadStudyFromJson(test_support::SmallFeasibilityStudy(with_search), "composition.json"), {}, {}};
  c.dir = fs::path(::testing::TempDir()) / folder;
  fs::remove_all(c.dir);
  fs::create_directories(c.dir);
  RunContext context;
  context.directory = c.dir.string();
  context.label = c.study.name;
  context.threads = 2;
  context.quiet = true;
  const report::OutputTarget target{context.directory, "feasibility", c.study.name,
                                    c.study.resolved, {}};
  report::Written written;
  c.outcome = RunAndWrite(study::FeasibilityJob{&c.study}, target, context, &written);
  return c;
}

const feasibility::PartOutcome& Part(const feasibility::FeasibilityOutcome& o, const std::string& name) {
  for (const feasibility::PartOutcome& p : o.parts) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no part " + name);
}

TEST(FeasibilityComposition, EvidenceIsEveryRunOfThePartsThatRan) {
  const Composed c = Compose(true, "composition-search");
  const feasibility::FeasibilityOutcome& o = c.outcome;
  ASSERT_EQ(Part(o, "nominal").status, feasibility::PartStatus::kRan) << Part(o, "nominal").message;
  ASSERT_EQ(Part(o, "montecarlo").status, feasibility::PartStatus::kRan);
  ASSERT_EQ(Part(o, "worstcase").status, feasibility::PartStatus::kRan) << Part(o, "worstcase").message;
  EXPECT_EQ(Part(o, "sizing").status, feasibility::PartStatus::kSkipped);
  EXPECT_EQ(Part(o, "boundary").status, feasibility::PartStatus::kSkipped);

  // One record per line the parts wrote: the campaign's journal, the search's evaluations.
  const std::size_t cases = ReadLines(c.dir / "montecarlo" / "cases.jsonl").size();
  const std::size_t evaluations = ReadLines(c.dir / "worstcase" / "evaluations.jsonl").size();
  EXPECT_EQ(cases, 6u);
  EXPECT_GT(evaluations, 8u);  // the search and its independent check
  ASSERT_EQ(o.evidence.size(), 1 + cases + evaluations);
  EXPECT_EQ(Part(o, "montecarlo").evidence_records, static_cast<long>(cases));
  EXPECT_EQ(Part(o, "worstcase").evidence_records, static_cast<long>(evaluations));
  EXPECT_EQ(ReadLines(c.dir / "evidence.jsonl").size(), o.evidence.size());

  // The nominal record is the nominal run with the limits lifted, simulated here again.
  scenario::SimulationSpec lifted = c.study.simulation;
  lifted.plant.limits.wheel_momentum.reset();
  lifted.plant.limits.wheel_torque.reset();
  lifted.plant.limits.thrust_per_axis.reset();
  const sim::RunMetrics nominal = scenario::RunSimulation(lifted).metrics;
  const feasibility::EvidenceRecord& first = o.evidence.front();
  EXPECT_EQ(first.source, "nominal");
  EXPECT_EQ(first.captured, nominal.captured);
  ASSERT_TRUE(first.peak_wheel_momentum.has_value());
  EXPECT_EQ(*first.peak_wheel_momentum, nominal.peak_wheel_momentum);  // same code path: exact
  ASSERT_TRUE(first.delta_v.has_value());
  EXPECT_EQ(*first.delta_v, nominal.delta_v);

  // The campaign's worst points over the search set warm-start the search, and its report says so.
  const feasibility::PartOutcome& mc = Part(o, "montecarlo");
  const feasibility::PartOutcome& wc = Part(o, "worstcase");
  ASSERT_TRUE(mc.cases_in_search_set.has_value());
  EXPECT_EQ(*mc.cases_in_search_set, 6);
  ASSERT_TRUE(wc.warm_starts_from_campaign.has_value());
  EXPECT_EQ(*wc.warm_starts_from_campaign, 3);
  const json part_report = schema::ReadJsonFile((c.dir / "worstcase" / "report.json").string(), kMaxReportFileBytes);
  EXPECT_EQ(part_report["study"]["search"]["warm_starts"].size(), 3u);
  // Search ≥ sampling: the worst case is at least the campaign's largest demand in the set.
  ASSERT_TRUE(wc.campaign_largest_in_set.has_value());
  EXPECT_GE(part_report["result"]["worst"]["peak_demanded_wheel_momentum"].get<double>(),
            *wc.campaign_largest_in_set * (1 - 1e-9));

  // The verdict is the requirement rules applied to the evidence, and report.json holds it.
  const feasibility::Assessment again = feasibility::Assess(o.table.rows, o.margin_required);
  EXPECT_EQ(again.verdict, o.assessment.verdict);
  const json report = schema::ReadJsonFile((c.dir / "report.json").string(), kMaxReportFileBytes);
  EXPECT_EQ(report["result"]["evidence"]["records"].get<long>(), static_cast<long>(o.evidence.size()));
  EXPECT_EQ(report["result"]["verdict"], feasibility::ToString(o.assessment.verdict));
  EXPECT_EQ(o.simulations, static_cast<long>(o.evidence.size()) + (o.verification ? 1 : 0) +
                               o.remedy_simulations + o.sensitivity_simulations);
  EXPECT_GE(o.remedy_simulations, o.wheel.Available() ? 1 : 0);

  // P(success) over the campaign's journal, the rule applied here to its lines: captured in
  // time and every peak within the mission's limits (no delta-v budget in this study).
  long successes = 0;
  for (const json& line : ReadLines(c.dir / "montecarlo" / "cases.jsonl")) {
    const json& m = line["metrics"];
    successes += m.is_object() && m["captured"] == true && m["capture_time_s"] <= 185.0 &&
                 m["peak_wheel_momentum"] <= 1.0 && m["peak_wheel_torque"] <= 1.0 &&
                 m["peak_thrust"] <= 50.0;
  }
  const json& p = report["result"]["probability_of_success"];
  EXPECT_EQ(p["cases"], static_cast<long>(cases));
  EXPECT_EQ(p["successes"], successes);
  EXPECT_EQ(p["source"], "montecarlo");
  // The remedies: every row present; the skipped boundary's rows null with its reason.
  const json& rows = report["result"]["remedies"]["rows"];
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_TRUE(rows[2]["value"].is_null());
  EXPECT_EQ(rows[2]["reason"], "the boundary part was skipped: disabled in /feasibility/parts");
  // The verdict sentence starts with the verdict and names the sensitivity part's main driver.
  const std::string sentence = report["result"]["verdict_sentence"];
  EXPECT_EQ(sentence, o.verdict_sentence);
  std::string verdict = feasibility::ToString(o.assessment.verdict);
  verdict[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(verdict[0])));
  EXPECT_EQ(sentence.rfind(verdict + " (", 0), 0u) << sentence;
  ASSERT_EQ(Part(o, "sensitivity").status, feasibility::PartStatus::kRan)
      << Part(o, "sensitivity").message;
  const json sensitivity = schema::ReadJsonFile((c.dir / "sensitivity" / "report.json").string(), kMaxReportFileBytes);
  EXPECT_EQ(o.sensitivity_simulations, sensitivity["result"]["simulations"].get<long>());
  // Its runs are N(D + 2) for the campaign's D uncertain coordinates, none of them evidence.
  EXPECT_EQ(o.sensitivity_simulations,
            feasibility::kFeasibilitySensitivitySamples *
                static_cast<long>(sensitivity["result"]["inputs"].size() + 2));
  EXPECT_EQ(o.drivers.size(), sensitivity["result"]["inputs"].size());
  const std::string top = sensitivity["result"]["drivers"][0]["input"];
  EXPECT_NE(sentence.find("main drivers: " + top + " (S_T "), std::string::npos) << sentence;
}

TEST(FeasibilityComposition, APartWithoutItsSectionIsSkippedNamedAndNotJudged) {
  const Composed c = Compose(false, "composition-no-search");
  const feasibility::FeasibilityOutcome& o = c.outcome;
  const feasibility::PartOutcome& wc = Part(o, "worstcase");
  EXPECT_EQ(wc.status, feasibility::PartStatus::kSkipped);
  EXPECT_EQ(wc.message, "the study has no search section");
  EXPECT_FALSE(fs::exists(c.dir / "worstcase"));
  for (const std::string& low : o.low_confidence) EXPECT_EQ(low.find("worstcase"), std::string::npos) << low;
  // Without a search the campaign hands on no warm starts and no in-set count.
  EXPECT_FALSE(Part(o, "montecarlo").cases_in_search_set.has_value());
  EXPECT_EQ(o.evidence.size(), 7u);  // nominal + 6 cases
}

}  // namespace
}  // namespace tumbledock::app
