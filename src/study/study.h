#pragma once
/// A study file: JSON → schema check (schemas/study.schema.json) → semantic checks that collect
/// every issue → typed specs with documented defaults. The only place studies are parsed.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/campaign.h"
#include "analysis/sampling.h"
#include "boundary/boundary_settings.h"
#include "core/error.h"
#include "feasibility/feasibility_settings.h"
#include "scenario/simulation_spec.h"
#include "search/search_settings.h"

namespace tumbledock::study {

inline constexpr int kStudySchemaVersion = 1;

/// simulation: one docking run; montecarlo: N cases drawn from parameter distributions;
/// sweep: a full grid over one to three parameters (study/campaign_spec.h); feasibility: the
/// mission report composing the other kinds (study/feasibility_spec.h).
/// worstcase, design, sizing: NLopt searches over an uncertain set (study/search_spec.h).
enum class StudyKind { kSimulation, kMonteCarlo, kSweep, kFeasibility, kWorstCase, kDesign, kSizing,
                       kBoundary };
const char* ToString(StudyKind kind);

struct Study {
  std::string file;         ///< where it was read from ("" when built in memory)
  StudyKind kind = StudyKind::kSimulation;
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  nlohmann::json resolved;  ///< the study with every default filled in
  std::vector<std::string> warnings;  ///< "file: pointer: message" (legal but doubtful settings)
  scenario::SimulationSpec simulation;  ///< the base simulation (every kind has one)
  analysis::CampaignDesign campaign;  ///< montecarlo and sweep; feasibility: its Monte Carlo
  feasibility::FeasibilitySpec feasibility;     ///< feasibility only
  search::SearchSpec search;                ///< worstcase, design and sizing; boundary: its inner search
  boundary::BoundarySpec boundary;            ///< boundary only (study/boundary_spec.h)
  /// No control/sdre/assumed_misalignment given: each case's controller believes its true one.
  bool assumed_misalignment_follows_true = true;
  bool IsSearch() const {
    return kind == StudyKind::kWorstCase || kind == StudyKind::kDesign || kind == StudyKind::kSizing;
  }
  /// What a boundary run needs of this study (kind boundary, and feasibility's boundary part).
  boundary::BoundaryJob BoundaryJob() const;
  bool IsCampaign() const {
    return kind != StudyKind::kSimulation && kind != StudyKind::kBoundary && !IsSearch();
  }
};

/// Why `name` cannot be a study name, or "" when it can. A name becomes the default output folder
/// reports/<name> and the prefix of part folders, so it must be one harmless path component: at
/// most kMaxStudyNameLength bytes, no '/' or '\\', no control character (NUL, newline, ...), not
/// made of dots only ("." and ".." would name the reports folder or its parent).
std::string StudyNameProblem(const std::string& name);
inline constexpr std::size_t kMaxStudyNameLength = 128;

/// The case function of a campaign study: its parameters applied to the base simulation, run.
analysis::CaseFunction MakeCaseFunction(const Study& study);

/// Throws ConfigError with every issue found (file, JSON pointer, message).
Study LoadStudy(const std::string& path);
Study LoadStudyFromJson(const nlohmann::json& document, const std::string& file);

}  // namespace tumbledock::study
