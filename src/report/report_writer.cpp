#include "report/report_writer.h"

#include "report/output_target.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "schema/schema_validation.h"

namespace tumbledock::report {

void WriteReport(const std::string& directory, const std::string& kind,
                 const nlohmann::json& resolved_study, const Provenance& provenance,
                 const nlohmann::json& result) {
  const nlohmann::json report{{"kind", kind},
                              {"study", resolved_study},
                              {"provenance", ProvenanceJson(provenance)},
                              {"result", result}};
  const std::string path = (std::filesystem::path(directory) / "report.json").string();
  const std::vector<ConfigIssue> issues =
      schema::ValidateWithSchema(report, schema::ReportSchema(), path);
  TUMBLEDOCK_CHECK(issues.empty(), "report violates schemas/report.schema.json: " +
                                       FormatIssues(issues));
  WriteFileAtomically(path, report.dump(2) + "\n");
}

void WriteReport(const OutputTarget& target, const nlohmann::json& result) {
  WriteReport(target.directory, target.kind, target.resolved_study, target.provenance, result);
}

}  // namespace tumbledock::report
