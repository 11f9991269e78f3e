// The table of study kinds and the section rules it implies: each kind parses from its name, reads
// exactly its sections, and a section another kind owns is an issue at that section's pointer.
#include "study/study_kinds.h"

#include <gtest/gtest.h>

#include <set>
#include <variant>

#include "study/study.h"

namespace tumbledock::study {
namespace {

using nlohmann::json;

/// The smallest valid content of each optional section (what a kind that reads it needs).
json Section(const std::string& section) {
  if (section == "campaign") {
    return json::parse(R"({"cases": 2, "parameters": {"misalignment_mm":
                           {"distribution": "uniform", "min": 0, "max": 1}}})");
  }
  if (section == "search") {
    return json::parse(R"({"uncertain": {"debris_spin_direction": {"range": "sphere"}},
                           "optimiser": {"max_evaluations": 30, "local_algorithm": "none",
                                         "random_comparison": false}})");
  }
  if (section == "boundary") {
    return json::parse(R"({"coordinates": {"misalignment_mm": {"min": 0, "max": 1, "points": 2}},
                           "fit": {"model": "polynomial", "degree": 1, "cv_folds": 0}})");
  }
  if (section == "reliability") return json::parse(R"({"samples_per_level": 100})");
  if (section == "sensitivity") return json::parse(R"({"base_samples": 8})");
  return json::parse(R"({"requirements": {"capture_time_max_s": 600}})");
}

/// Every optional section a kind may read.
const std::vector<std::string>& Sections() {
  static const std::vector<std::string> s = {"campaign", "search", "boundary", "feasibility",
                                             "reliability", "sensitivity"};
  return s;
}

bool Reads(const StudyKindInfo& k, const std::string& section) {
  if (section == "campaign") return k.campaign;
  if (section == "search") return k.search;
  if (section == "boundary") return k.boundary;
  if (section == "reliability") return k.kind == StudyKind::kReliability;
  if (section == "sensitivity") {
    return k.kind == StudyKind::kSensitivity || k.kind == StudyKind::kFeasibility;
  }
  return k.feasibility;
}

/// A study of `kind` with the sections it reads (sweeps take a grid instead of a campaign draw).
json StudyOf(const StudyKindInfo& k) {
  json doc{{"schema_version", 1}, {"kind", k.name}, {"name", std::string("kinds-") + k.name},
           {"actuators", {{"wheel_momentum_max_Nms", 1.0}}}};
  for (const std::string& section : Sections()) {
    if (Reads(k, section)) doc[section] = Section(section);
  }
  if (k.kind == StudyKind::kReliability || k.kind == StudyKind::kSensitivity) {
    doc["campaign"].erase("cases");  // they draw their own samples
  }
  if (k.kind == StudyKind::kSweep) {
    doc["campaign"] = json::parse(R"({"grid": {"misalignment_mm": {"min": 0, "max": 1, "points": 2}}})");
  }
  if (k.kind == StudyKind::kDesign) doc["search"]["design"] = json{{"curve_points", 2}};
  return doc;
}

TEST(StudyKinds, TableFollowsTheEnumAndNamesAreUnique) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < StudyKinds().size(); ++i) {
    const StudyKindInfo& k = StudyKinds()[i];
    EXPECT_EQ(static_cast<std::size_t>(k.kind), i) << k.name;
    EXPECT_TRUE(names.insert(k.name).second) << "duplicate kind name " << k.name;
    EXPECT_EQ(KindNamed(k.name), k.kind);
    EXPECT_STREQ(ToString(k.kind), k.name);
  }
  EXPECT_FALSE(KindNamed("Simulation").has_value()) << "names are case-sensitive";
  EXPECT_FALSE(KindNamed("").has_value());
}

TEST(StudyKinds, EveryKindLoadsWithTheSectionsItReads) {
  for (const StudyKindInfo& k : StudyKinds()) {
    SCOPED_TRACE(k.name);
    try {
      const Study s = LoadStudyFromJson(StudyOf(k), std::string(k.name) + ".json");
      EXPECT_EQ(s.kind, k.kind);
      EXPECT_EQ(s.IsCampaign(), k.campaign);
      EXPECT_EQ(s.resolved.at("kind"), k.name);
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

/// The job alternative each kind must bind to (study/study_job.h), written out here rather than
/// derived from the table, so a row bound to the wrong job fails.
std::size_t ExpectedJobIndex(StudyKind kind) {
  switch (kind) {
    case StudyKind::kSimulation: return 0;
    case StudyKind::kMonteCarlo:
    case StudyKind::kSweep: return 1;
    case StudyKind::kWorstCase: return 2;
    case StudyKind::kDesign: return 3;
    case StudyKind::kSizing: return 4;
    case StudyKind::kBoundary: return 5;
    case StudyKind::kFeasibility: return 6;
    case StudyKind::kReliability: return 7;
    case StudyKind::kSensitivity: return 8;
  }
  return std::variant_npos;
}

TEST(StudyKinds, EachKindBindsToItsJobWithItsSections) {
  for (const StudyKindInfo& k : StudyKinds()) {
    SCOPED_TRACE(k.name);
    const Study s = LoadStudyFromJson(StudyOf(k), std::string(k.name) + ".json");
    const StudyJob job = s.Job();
    EXPECT_EQ(job.index(), ExpectedJobIndex(k.kind));
    if (const auto* c = std::get_if<CampaignJob>(&job)) {
      EXPECT_EQ(c->campaign.cases, s.campaign.cases);
      EXPECT_EQ(c->campaign.kind == analysis::CampaignKind::kSweep, k.kind == StudyKind::kSweep);
    }
    if (const auto* w = std::get_if<WorstCaseJob>(&job)) {
      EXPECT_EQ(w->seed, s.seed);
      EXPECT_EQ(w->search.optimiser.max_evaluations, 30);  // Section("search")
      EXPECT_EQ(w->Settings().optimiser.max_evaluations, 30);
    }
    if (const auto* f = std::get_if<FeasibilityJob>(&job)) {
      EXPECT_EQ(f->study, &s);
    }
    if (const auto* r = std::get_if<ReliabilityJob>(&job)) {
      EXPECT_EQ(r->reliability.settings.samples_per_level, 100);  // Section("reliability")
      EXPECT_EQ(r->uncertainty.size(), 1u);
    }
    if (const auto* v = std::get_if<SensitivityJob>(&job)) {
      EXPECT_EQ(v->sensitivity.settings.base_samples, 8);  // Section("sensitivity")
      EXPECT_EQ(v->uncertainty.size(), 1u);
    }
  }
}

TEST(StudyKinds, ASectionTheKindDoesNotReadIsAnIssueAtItsPointer) {
  for (const StudyKindInfo& k : StudyKinds()) {
    for (const std::string& section : Sections()) {
      if (Reads(k, section)) continue;
      SCOPED_TRACE(std::string(k.name) + " with /" + section);
      json doc = StudyOf(k);
      doc[section] = Section(section);
      try {
        LoadStudyFromJson(doc, "extra.json");
        ADD_FAILURE() << "expected a ConfigError";
      } catch (const ConfigError& e) {
        bool found = false;
        for (const ConfigIssue& i : e.issues()) found = found || i.json_pointer == std::string("/") + section;
        EXPECT_TRUE(found) << e.what();
      }
    }
  }
}

TEST(StudyKinds, AnUnknownKindNamesTheKnownOnes) {
  try {
    LoadStudyFromJson(json{{"schema_version", 1}, {"kind", "montecarl"}}, "typo.json");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/kind"), std::string::npos) << what;
    for (const std::string& name : KindNames()) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace tumbledock::study
