#pragma once
/// A study file: JSON → schema check (schemas/study.schema.json) → semantic checks that collect
/// every issue → typed specs with documented defaults. The only place studies are parsed.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/sampling.h"
#include "boundary/boundary_settings.h"
#include "core/error.h"
#include "feasibility/feasibility_settings.h"
#include "scenario/simulation_spec.h"
#include "search/search_settings.h"
#include "study/study_job.h"
#include "study/study_kinds.h"

namespace tumbledock::study {

inline constexpr int kStudySchemaVersion = 1;
/// The largest seed (schemas/study.schema.json's maximum): below 2^53, exact in any JSON reader.
inline constexpr double kMaxSeed = 9.0e15;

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
  boundary::BoundarySpec boundary;            ///< boundary only (boundary/boundary_settings.h)
  ReliabilitySpec reliability;  ///< reliability only (study/probabilistic_spec.h)
  SensitivitySpec sensitivity;  ///< sensitivity only
  /// No control/sdre/assumed_misalignment given: each case's controller believes its true one.
  bool assumed_misalignment_follows_true = true;
  /// A search kind (worstcase, design, sizing): its own search, not an inner one.
  bool IsSearch() const { return InfoOf(kind).search && !InfoOf(kind).boundary; }
  /// What a boundary run needs of this study (kind boundary, and feasibility's boundary part).
  boundary::BoundaryJob BoundaryJob() const;
  /// The typed job of its kind, from the sections above (study/study_job.h). A feasibility job
  /// refers to this study, which must outlive it.
  StudyJob Job() const;
  /// Reads a campaign section (montecarlo, sweep, feasibility's Monte Carlo part; reliability
  /// and sensitivity its parameters only).
  bool IsCampaign() const { return InfoOf(kind).campaign; }
  /// Kinds reliability and sensitivity: probabilities over the campaign's distributions.
  bool IsProbabilistic() const {
    return kind == StudyKind::kReliability || kind == StudyKind::kSensitivity;
  }
};

/// Why `name` cannot be a study name, or "" when it can. A name becomes the default output folder
/// reports/<name> and the prefix of part folders, so it must be one harmless path component: at
/// most kMaxStudyNameLength bytes, no '/' or '\\', no control character (NUL, newline, ...), not
/// made of dots only ("." and ".." would name the reports folder or its parent).
std::string StudyNameProblem(const std::string& name);
inline constexpr std::size_t kMaxStudyNameLength = 128;

/// Throws ConfigError with every issue found (file, JSON pointer, message).
Study LoadStudy(const std::string& path);
Study LoadStudyFromJson(const nlohmann::json& document, const std::string& file);

}  // namespace tumbledock::study
