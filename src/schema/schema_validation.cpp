#include "schema/schema_validation.h"

#include <cstdint>
#include <limits>
#include <regex>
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

/// A JSON Pointer token (RFC 6901: '~' → "~0", '/' → "~1").
std::string EscapeToken(const std::string& token) {
  std::string escaped;
  for (char c : token) escaped += c == '~' ? std::string("~0") : c == '/' ? "~1" : std::string(1, c);
  return escaped;
}

// valijson names a location as {"<root>", "[key]", "[0]", ...}.
std::string PointerFromContext(const std::vector<std::string>& context) {
  std::string pointer;
  for (const std::string& part : context) {
    if (part.size() >= 2 && part.front() == '[' && part.back() == ']') {
      pointer += "/" + EscapeToken(part.substr(1, part.size() - 2));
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

/// A const mismatch names the value given and the one expected.
void NameConstValue(const json& schema, const json& document, const std::string& pointer,
                    std::string* message) {
  if (message->find("Failed to match expected value set by 'const'") != 0) return;
  const json* sub = SubschemaAt(schema, pointer);
  const json::json_pointer at(pointer);
  if (sub == nullptr || !sub->contains("const") || !document.contains(at)) return;
  *message = "got " + document.at(at).dump() + ", expected " + (*sub)["const"].dump();
}

/// valijson prints bounds with %f ("1000.000000"): an integer bound reads as written.
std::string WithoutZeroDecimals(std::string message) {
  static const std::regex kZeroDecimals(R"((\d)\.000000\b)");
  return std::regex_replace(message, kZeroDecimals, "$1");
}

/// Integers above 2^63 − 1 (valijson's adapter reads them as int64, so 2^64 − 1 became −1 and was
/// reported as "≥ 0"): each is an issue naming the schema's maximum at its place; where the schema
/// has none, the issue goes to `without_maximum` (the study reader knows the real limit and says
/// it, unless other schema issues stop the load first). Walked with an explicit stack: a 16 MiB
/// study can nest millions of arrays.
std::vector<ConfigIssue> OversizedIntegers(const json& document, const json& schema,
                                           const std::string& file,
                                           std::vector<ConfigIssue>* without_maximum) {
  // Each visited node keeps its parent and token only: its pointer is built for an issue alone
  // (a pointer per node would be quadratic in the depth).
  struct Visit {
    const json* node;
    std::size_t parent;
    std::string token;
  };
  constexpr std::size_t kNoParent = static_cast<std::size_t>(-1);
  const auto pointer_of = [](const std::vector<Visit>& visits, std::size_t at) {
    std::vector<const std::string*> tokens;
    for (; visits[at].parent != kNoParent; at = visits[at].parent) tokens.push_back(&visits[at].token);
    std::string pointer;
    for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) pointer += "/" + EscapeToken(**it);
    return pointer;
  };
  std::vector<ConfigIssue> issues;
  std::vector<Visit> visits = {{&document, kNoParent, ""}};
  std::vector<std::size_t> pending = {0};
  while (!pending.empty()) {
    const std::size_t at = pending.back();
    pending.pop_back();
    const json* node = visits[at].node;
    if (node->is_object() || node->is_array()) {
      std::size_t index = 0;
      for (auto it = node->begin(); it != node->end(); ++it, ++index) {
        visits.push_back({&*it, at, node->is_object() ? it.key() : std::to_string(index)});
        pending.push_back(visits.size() - 1);
      }
      continue;
    }
    if (!node->is_number_unsigned() ||
        node->get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      continue;
    }
    const std::string pointer = pointer_of(visits, at);
    const json* sub = SubschemaAt(schema, pointer);
    const bool has_maximum = sub != nullptr && sub->contains("maximum");
    const std::string limit = has_maximum ? "expected an integer ≤ " + (*sub)["maximum"].dump()
                                          : "expected an integer ≤ 9223372036854775807 (2^63 − 1)";
    (has_maximum ? issues : *without_maximum)
        .push_back(ConfigIssue{file, pointer, limit + ", got " + node->dump()});
  }
  return issues;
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
  std::vector<ConfigIssue> unbounded;
  std::vector<ConfigIssue> issues = OversizedIntegers(document, schema, file, &unbounded);
  std::set<std::string> oversized;
  for (const ConfigIssue& issue : issues) oversized.insert(issue.json_pointer);
  for (const ConfigIssue& issue : unbounded) oversized.insert(issue.json_pointer);
  if (validator.validate(compiled, target, &results)) return issues;
  const std::size_t oversized_issues = issues.size();

  std::set<std::pair<std::string, std::string>> seen;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    std::string pointer = PointerFromContext(error.context);
    std::string message = error.description;
    PointAtUnknownKey(&pointer, &message);
    NameEnumValues(schema, document, pointer, &message);
    NameConstValue(schema, document, pointer, &message);
    message = WithoutZeroDecimals(std::move(message));
    if (oversized.count(pointer) > 0) continue;  // said above, with the real limit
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
  // Only the wrapped integers failed: the reader range-checks them against their real limits.
  if (issues.size() == oversized_issues && !unbounded.empty()) return issues;
  issues.insert(issues.end(), unbounded.begin(), unbounded.end());
  if (issues.empty()) {
    issues.push_back(ConfigIssue{file, "", "does not conform to its JSON schema"});
  }
  return issues;
}

}  // namespace tumbledock::schema
