#pragma once
/// JSON Schema (draft 7) validation with valijson; errors become ConfigIssues with JSON pointers.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"

namespace tumbledock::schema {

/// The schemas under schemas/, embedded in the binary at build time.
const nlohmann::json& StudySchema();
const nlohmann::json& ReportSchema();

/// Every violation of `schema` by `document` (empty when valid).
std::vector<ConfigIssue> ValidateWithSchema(const nlohmann::json& document,
                                            const nlohmann::json& schema, const std::string& file);

}  // namespace tumbledock::schema
