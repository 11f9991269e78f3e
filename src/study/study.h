#pragma once
/// A study file: JSON → schema check (schemas/study.schema.json) → semantic checks that collect
/// every issue → typed specs with documented defaults. The only place studies are parsed.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "study/simulation_spec.h"

namespace tumbledock::study {

inline constexpr int kStudySchemaVersion = 1;

enum class StudyKind { kSimulation };
const char* ToString(StudyKind kind);

struct Study {
  std::string file;         ///< where it was read from ("" when built in memory)
  StudyKind kind = StudyKind::kSimulation;
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  nlohmann::json resolved;  ///< the study with every default filled in
  SimulationSpec simulation;  ///< the base simulation (every kind has one)
};

/// Throws ConfigError with every issue found (file, JSON pointer, message).
Study LoadStudy(const std::string& path);
Study LoadStudyFromJson(const nlohmann::json& document, const std::string& file);

}  // namespace tumbledock::study
