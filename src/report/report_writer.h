#pragma once
/// report.json: {kind, study (resolved), provenance, result}, checked against
/// schemas/report.schema.json before it is written (atomically).
#include <nlohmann/json.hpp>
#include <string>

#include "report/provenance.h"

namespace tumbledock::report {

/// Assembles, validates and writes DIR/report.json. A report that violates its schema is a bug
/// (InternalError), never silently written.
void WriteReport(const std::string& directory, const std::string& kind,
                 const nlohmann::json& resolved_study, const Provenance& provenance,
                 const nlohmann::json& result);

}  // namespace tumbledock::report
