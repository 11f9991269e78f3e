#include "study/study.h"

#include <filesystem>

#include "study/json_io.h"
#include "study/schema_validation.h"

namespace tumbledock::study {

const char* ToString(StudyKind kind) {
  switch (kind) {
    case StudyKind::kSimulation: return "simulation";
  }
  return "unknown";
}

Study LoadStudyFromJson(const nlohmann::json& document, const std::string& file) {
  if (!document.is_object()) {
    throw ConfigError(file, "", "expected a JSON object (a study), got " +
                                    std::string(document.type_name()));
  }
  std::vector<ConfigIssue> schema_issues = ValidateWithSchema(document, StudySchema(), file);
  if (!schema_issues.empty()) throw ConfigError(std::move(schema_issues));

  StudyReader reader(file, document);
  Study study;
  study.file = file;
  if (document.contains("$schema")) reader.resolved()["$schema"] = document["$schema"];
  const long version = reader.Integer("/schema_version", kStudySchemaVersion);
  if (version != kStudySchemaVersion) {
    reader.AddIssue("/schema_version", "this tumbledock reads schema_version " +
                                           std::to_string(kStudySchemaVersion) + ", got " +
                                           std::to_string(version));
  }
  reader.Choice("/kind", "simulation", {"simulation"});
  study.kind = StudyKind::kSimulation;
  const std::string stem = file.empty() ? "study" : std::filesystem::path(file).stem().string();
  study.name = reader.String("/name", stem);
  study.description = reader.String("/description", "");
  study.seed = static_cast<std::uint64_t>(
      reader.Integer("/seed", 1, Bounds{0.0, std::nullopt, 9.0e15}));
  study.simulation = ReadSimulationSpec(reader);
  reader.ThrowIfIssues();
  study.resolved = reader.resolved();
  return study;
}

Study LoadStudy(const std::string& path) { return LoadStudyFromJson(ReadJsonFile(path), path); }

}  // namespace tumbledock::study
