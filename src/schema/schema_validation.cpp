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

/// The subschema a document pointer lands on (following properties, additionalProperties, items
/// and local "$ref"s), or nullptr when the path leaves what a plain walk can follow.
const json* SubschemaAt(const json& root, const std::string& pointer) {
  const auto deref = [&](const json* node) {
    for (int hops = 0; node != nullptr && node->is_object() && node->contains("$ref") && hops < 8;
         ++hops) {
      const std::string ref = (*node)["$ref"].get<std::string>();
      if (ref.rfind("#", 0) != 0) return static_cast<const json*>(nullptr);
      const json::json_pointer target(ref.substr(1));
      node = root.contains(target) ? &root.at(target) : nullptr;
    }
    return node;
  };
  std::vector<std::string> tokens;
  for (json::json_pointer p(pointer); !p.empty(); p.pop_back()) tokens.insert(tokens.begin(), p.back());
  const json* node = deref(&root);
  for (const std::string& token : tokens) {
    if (node == nullptr || !node->is_object()) return nullptr;
    if (node->contains("properties") && (*node)["properties"].contains(token)) {
      node = &(*node)["properties"][token];
    } else if (node->contains("additionalProperties") && (*node)["additionalProperties"].is_object()) {
      node = &(*node)["additionalProperties"];
    } else if (node->contains("items") && (*node)["items"].is_object()) {
      node = &(*node)["items"];
    } else {
      return nullptr;
    }
    node = deref(node);
  }
  return node;
}

/// An enum mismatch names the value given and the values allowed.
void NameEnumValues(const json& schema, const json& document, const std::string& pointer,
                    std::string* message) {
  if (message->find("Failed to match against any enum values") != 0) return;
  const json* sub = SubschemaAt(schema, pointer);
  const json::json_pointer at(pointer);
  if (sub == nullptr || !sub->contains("enum") || !document.contains(at)) return;
  std::string allowed;
  for (const json& v : (*sub)["enum"]) allowed += (allowed.empty() ? "" : ", ") + v.dump();
  *message = "got " + document.at(at).dump() + ", expected one of: " + allowed;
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
    NameEnumValues(schema, document, pointer, &message);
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
