#include "study/study.h"

#include <filesystem>

#include "core/input_limits.h"
#include "schema/json_io.h"
#include "schema/schema_validation.h"
#include "study/boundary_spec.h"
#include "study/campaign_spec.h"
#include "study/feasibility_spec.h"
#include "study/search_spec.h"
#include "study/simulation_reader.h"

namespace tumbledock::study {

Study LoadStudyFromJson(const nlohmann::json& document, const std::string& file) {
  if (!document.is_object()) {
    throw ConfigError(file, "", "expected a JSON object (a study), got " +
                                    std::string(document.type_name()));
  }
  std::vector<ConfigIssue> schema_issues = schema::ValidateWithSchema(document, schema::StudySchema(), file);
  if (!schema_issues.empty()) throw ConfigError(std::move(schema_issues));

  StudyReader reader(file, document);
  Study study;  // its in-class defaults are the fallbacks below
  study.file = file;
  if (document.contains("$schema")) reader.resolved()["$schema"] = document["$schema"];
  const long version = reader.Integer("/schema_version", kStudySchemaVersion);
  if (version != kStudySchemaVersion) {
    reader.AddIssue("/schema_version", "this tumbledock reads schema_version " +
                                           std::to_string(kStudySchemaVersion) + ", got " +
                                           std::to_string(version));
  }
  study.kind = KindNamed(reader.Choice("/kind", ToString(study.kind), KindNames()))
                   .value_or(study.kind);  // an unknown name is an issue already
  const std::string stem = file.empty() ? "study" : std::filesystem::path(file).stem().string();
  study.name = reader.String("/name", stem);
  if (const std::string problem = StudyNameProblem(study.name); !problem.empty()) {
    reader.AddIssue("/name", (reader.Has("/name") ? "" : "(taken from the file name) ") + problem);
  }
  study.description = reader.String("/description", study.description);
  // Seeds stop below 2^53 (the schema's maximum, 9·10^15): every JSON reader of a report (a
  // double in JavaScript, jq, pandas) gives them back exactly, so a run can be repeated from its
  // report. Checked as given, so 2^64 − 1 is named as too large, not wrapped to −1.
  study.seed = static_cast<std::uint64_t>(
      reader.Integer("/seed", static_cast<long>(study.seed), Bounds::Closed(0, kMaxSeed)));
  study.simulation = ReadSimulationSpec(reader);
  study.assumed_misalignment_follows_true = !reader.Has("/control/sdre/assumed_misalignment");
  if (study.kind == StudyKind::kFeasibility) {
    study.feasibility = ReadFeasibilitySpec(reader, study.simulation.settings.duration);
    // Its Monte Carlo part is a montecarlo campaign over the uncertainty.
    if (reader.Has("/campaign")) study.campaign = ReadCampaignDesign(reader, false, study.seed);
  } else if (study.IsProbabilistic()) {
    study.campaign = ReadUncertainty(reader, ToString(study.kind), study.seed);
  } else if (study.IsCampaign()) {
    study.campaign = ReadCampaignDesign(reader, study.kind == StudyKind::kSweep, study.seed);
  } else if (reader.Has("/campaign")) {
    reader.AddIssue("/campaign",
                    "only meaningful for kinds montecarlo, sweep, feasibility, reliability and "
                    "sensitivity");
  }
  if (study.kind == StudyKind::kReliability) {
    study.reliability = ReadReliabilitySpec(reader, study.simulation);
  } else if (reader.Has("/reliability")) {
    reader.AddIssue("/reliability", "only meaningful for kind reliability");
  }
  if (study.kind == StudyKind::kSensitivity ||
      (study.kind == StudyKind::kFeasibility && reader.Has("/sensitivity"))) {
    // A feasibility's sensitivity part reads it (study/feasibility_parts.cpp); checked here.
    int dimensions = 0;
    for (const analysis::ParameterDistribution& p : study.campaign.parameters) {
      dimensions += p.Dimensions();
    }
    study.sensitivity = ReadSensitivitySpec(reader, dimensions);
  } else if (reader.Has("/sensitivity")) {
    reader.AddIssue("/sensitivity", "only meaningful for kinds sensitivity and feasibility");
  }
  if (study.kind == StudyKind::kFeasibility) {
    // Its worst-case, sizing and boundary parts share the search section (read as sizing's, the
    // superset: uncertain set, optimiser and sizing settings).
    if (reader.Has("/search")) study.search = ReadSearchSpec(reader, SearchKind::kSizing, study.simulation);
  } else if (study.IsSearch() || study.kind == StudyKind::kBoundary) {
    // A boundary study's search section is its inner worst-case search.
    study.search = ReadSearchSpec(reader, study.kind == StudyKind::kWorstCase ||
                                                  study.kind == StudyKind::kBoundary
                                              ? SearchKind::kWorstCase
                                          : study.kind == StudyKind::kDesign  ? SearchKind::kDesign
                                                                              : SearchKind::kSizing,
                                  study.simulation);
  } else if (reader.Has("/search")) {
    reader.AddIssue("/search", "only meaningful for kinds worstcase, design and sizing");
  }
  if (study.kind == StudyKind::kFeasibility && reader.Has("/boundary")) {
    // The feasibility's boundary part searches the shared set without what the boundary fixes
    // (the spin magnitude and its coordinates): study/feasibility_parts.cpp removes them.
    search::SearchSpec inner = study.search;
    std::erase_if(inner.uncertain.parameters, [&](const search::SearchParameter& p) {
      return p.name == "debris_spin_deg_s" || reader.Has("/boundary/coordinates/" + p.name);
    });
    study.boundary = ReadBoundarySpec(reader, study.simulation, inner);
  } else if (study.kind == StudyKind::kBoundary) {
    study.boundary = ReadBoundarySpec(reader, study.simulation, study.search);
  } else if (reader.Has("/boundary") && study.kind != StudyKind::kFeasibility) {
    reader.AddIssue("/boundary", "only meaningful for kind boundary");
  }
  if (study.kind != StudyKind::kFeasibility && reader.Has("/feasibility")) {
    reader.AddIssue("/feasibility", "only meaningful for kind feasibility");
  }
  reader.ThrowIfIssues();
  study.warnings = reader.warnings();
  study.resolved = reader.resolved();
  if ((study.IsCampaign() || study.IsSearch() || study.kind == StudyKind::kBoundary) &&
      study.assumed_misalignment_follows_true &&
      study.simulation.control.mode == scenario::ControlMode::kSdre) {
    // Absent means "each case's true misalignment"; the resolved default (the base case's) would
    // freeze the belief when the study is reloaded (rerun, resume).
    study.resolved["control"]["sdre"].erase("assumed_misalignment");
  }
  return study;
}

boundary::BoundaryJob Study::BoundaryJob() const {
  return boundary::BoundaryJob{name, seed, simulation, search, boundary,
                               assumed_misalignment_follows_true};
}

search::WorstCaseSettings SearchJob::Settings() const {
  search::WorstCaseSettings w;
  w.optimiser = search.optimiser;
  w.assumed_misalignment_follows_true = assumed_misalignment_follows_true;
  w.runaway_wheel_momentum = search.runaway_wheel_momentum;
  w.runaway_factor = search.runaway_factor;
  w.warm_starts = search.warm_starts;  // /search/warm_starts (study/search_spec.h)
  return w;
}

StudyJob Study::Job() const {
  const SearchJob search_job{seed, simulation, search, assumed_misalignment_follows_true};
  switch (kind) {
    case StudyKind::kSimulation: return SimulationJob{simulation};
    case StudyKind::kMonteCarlo:
    case StudyKind::kSweep:
      return CampaignJob{simulation, campaign, assumed_misalignment_follows_true};
    case StudyKind::kWorstCase: return WorstCaseJob{search_job};
    case StudyKind::kDesign: return DesignJob{search_job};
    case StudyKind::kSizing: return SizingJob{search_job};
    case StudyKind::kBoundary: return BoundaryJob();
    case StudyKind::kFeasibility: return FeasibilityJob{this};
    case StudyKind::kReliability:
      return ReliabilityJob{{seed, simulation, campaign.parameters, assumed_misalignment_follows_true},
                            reliability};
    case StudyKind::kSensitivity:
      return SensitivityJob{{seed, simulation, campaign.parameters, assumed_misalignment_follows_true},
                            sensitivity};
  }
  throw InternalError("Study::Job: unknown kind");
}

Study LoadStudy(const std::string& path) {
  return LoadStudyFromJson(schema::ReadJsonFile(path, kMaxStudyFileBytes), path);
}

std::string StudyNameProblem(const std::string& name) {
  const std::string rule =
      ": a study name becomes the output folder reports/<name>, so it must be one folder "
      "name: no '/' or '\\', no control characters, not '.' or '..' (e.g. \"my-study_2\")";
  if (name.empty()) return "is empty" + rule;
  if (name.size() > kMaxStudyNameLength) {
    return "is " + std::to_string(name.size()) + " bytes long, more than " +
           std::to_string(kMaxStudyNameLength) + rule;
  }
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '/' || c == '\\') return std::string("holds '") + c + "'" + rule;
    if (u < 0x20 || u == 0x7f) return "holds the control character " + std::to_string(u) + rule;
  }
  if (name.find_first_not_of('.') == std::string::npos) return "is '" + name + "'" + rule;
  return "";
}

}  // namespace tumbledock::study
