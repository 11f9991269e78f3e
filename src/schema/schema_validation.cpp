#include "schema/schema_validation.h"

#include <set>
#include <utility>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "schema/embedded_schemas.h"

namespace tumbledock::schema {
namespace {

using nlohmann::json;

// valijson names a location as {"<root>", "[key]", "[0]", ...}.
std::string PointerFromContext(const std::vector<std::string>& context) {
  std::string pointer;
  for (const std::string& part : context) {
    if (part.size() >= 2 && part.front() == '[' && part.back() == ']') {
      std::string token = part.substr(1, part.size() - 2);
      std::string escaped;
      for (char c : token) escaped += c == '~' ? std::string("~0") : c == '/' ? "~1" : std::string(1, c);
      pointer += "/" + escaped;
    }
  }
  return pointer;
}

// An unknown key is reported on its parent object: name the key itself.
void PointAtUnknownKey(std::string* pointer, std::string* message) {
  const std::string marker = "'properties' or 'additionalProperties' constraints: '";
  const std::size_t at = message->find(marker);
  if (at == std::string::npos) return;
  const std::size_t start = at + marker.size();
  const std::size_t end = message->find('\'', start);
  if (end == std::string::npos) return;
  const std::string key = message->substr(start, end - start);
  *pointer += "/" + key;
  *message = "unknown key \"" + key + "\" (not part of the schema; check its spelling)";
}

}  // namespace

// The texts are part of the binary, so a parse failure is a build bug (caught by the tests).
const json& StudySchema() {
  static const json schema = json::parse(kStudySchemaText);
  return schema;
}
const json& ReportSchema() {
  static const json schema = json::parse(kReportSchemaText);
  return schema;
}

std::vector<ConfigIssue> ValidateWithSchema(const json& document, const json& schema,
                                            const std::string& file) {
  valijson::Schema compiled;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema);
  parser.populateSchema(schema_adapter, compiled);

  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(document);
  std::vector<ConfigIssue> issues;
  if (validator.validate(compiled, target, &results)) return issues;

  std::set<std::pair<std::string, std::string>> seen;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    std::string pointer = PointerFromContext(error.context);
    std::string message = error.description;
    PointAtUnknownKey(&pointer, &message);
    // valijson also reports each enclosing object/schema that failed: keep the leaves.
    if (message.find("Failed to validate against schema associated with property") == 0 ||
        message.find("Failed to validate item #") == 0 ||
        message.find("Failed to validate against child schema") == 0 ||
        message.find("Failed to validate against") == 0) {
      continue;
    }
    if (seen.insert({pointer, message}).second) {
      issues.push_back(ConfigIssue{file, pointer, message});
    }
  }
  if (issues.empty()) {
    issues.push_back(ConfigIssue{file, "", "does not conform to its JSON schema"});
  }
  return issues;
}

}  // namespace tumbledock::schema
