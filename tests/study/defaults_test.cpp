// The schema's "default" keywords and the defaults the readers resolve cannot disagree: every
// default the schema states is what a minimal study without that property resolves to (the
// study's `resolved`, what `tumbledock validate --print` prints and every report embeds), for
// every kind that reads it; and every value a minimal study resolves without being given has a
// schema default, or is one of the few derived from other values (kDerived).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "schema/schema_validation.h"
#include "study/study.h"

namespace tumbledock::study {
namespace {

using nlohmann::json;

/// Defaults the tool derives from other values: no constant can state them in the schema.
const std::map<std::string, std::string> kDerived = {
    {"/name", "the file name's stem"},
    {"/control/sdre/assumed_misalignment", "the true misalignment /chaser/misalignment"},
    {"/feasibility/requirements/capture_time_max_s", "the simulation's duration"},
    {"/search/design/capture_time_limit_s", "the simulation's duration"},
    {"/search/design/capture_penalty_Nms", "H_max (10 without one)"},
    {"/search/design/attitude_bandwidth_scale/min", "[1/4, 4] when no design variable is given"},
    {"/search/design/attitude_bandwidth_scale/max", "[1/4, 4] when no design variable is given"},
    {"/search/design/translation_bandwidth_scale/min", "[1/4, 4] when no design variable is given"},
    {"/search/design/translation_bandwidth_scale/max", "[1/4, 4] when no design variable is given"},
    {"/boundary/verification/min_spin_deg_s", "spin tolerance / (outside_factor − 1)"},
    {"/boundary/verification/independent/samples", "16 per searched coordinate"},
    {"/boundary/verification/independent/polish_evaluations", "10 per searched coordinate"},
};

/// The defaults checked today: deleting a "default" keyword (or the walk below missing some)
/// fails; adding one raises the count and should raise this floor with it.
constexpr std::size_t kMinDefaultsChecked = 103;  // 107 until the design's R bounds became optional

/// A "default" of the schema at a document pointer in which "*" matches any key (a coordinate,
/// a campaign parameter). An object default also states each member's default.
struct SchemaDefault {
  std::string pointer;
  json value;
};

void Collect(const json& schema, const json& node, const std::string& at,
             std::vector<SchemaDefault>& out, int depth = 0) {
  ASSERT_LT(depth, 32) << "schema recursion at " << at;
  if (node.contains("default")) {
    out.push_back({at, node["default"]});
    if (node["default"].is_object()) {
      for (const auto& [key, value] : node["default"].items()) out.push_back({at + "/" + key, value});
    }
  }
  if (node.contains("$ref")) {
    const std::string ref = node["$ref"];  // "#/definitions/<name>"
    Collect(schema, schema.at(json::json_pointer(ref.substr(1))), at, out, depth + 1);
  }
  if (node.contains("properties")) {
    for (const auto& [key, sub] : node["properties"].items()) {
      Collect(schema, sub, at + "/" + key, out, depth + 1);
    }
  }
  if (node.contains("additionalProperties") && node["additionalProperties"].is_object()) {
    Collect(schema, node["additionalProperties"], at + "/*", out, depth + 1);
  }
}

std::vector<SchemaDefault> SchemaDefaults() {
  std::vector<SchemaDefault> out;
  Collect(schema::StudySchema(), schema::StudySchema(), "", out);
  return out;
}

std::vector<std::string> Split(const std::string& pointer) {
  std::vector<std::string> parts;
  for (std::size_t i = 1; i <= pointer.size();) {
    const std::size_t next = std::min(pointer.find('/', i), pointer.size());
    parts.push_back(pointer.substr(i, next - i));
    i = next + 1;
  }
  return parts;
}

/// `pattern` ("*" any key) equals `pointer` or one of its ancestors.
bool Covers(const std::string& pattern, const std::string& pointer) {
  const std::vector<std::string> p = Split(pattern), q = Split(pointer);
  if (p.size() > q.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != "*" && p[i] != q[i]) return false;
  }
  return true;
}

/// The concrete pointers of `pattern` in `doc` (each "*" takes the keys the document has there).
std::vector<std::string> Expand(const std::string& pattern, const json& doc) {
  std::vector<std::string> done = {""};
  for (const std::string& part : Split(pattern)) {
    std::vector<std::string> next;
    for (const std::string& at : done) {
      if (part != "*") {
        next.push_back(at + "/" + part);
        continue;
      }
      const json::json_pointer p(at);
      if (!doc.contains(p) || !doc.at(p).is_object()) continue;
      for (const auto& item : doc.at(p).items()) next.push_back(at + "/" + item.key());
    }
    done = std::move(next);
  }
  return done;
}

/// The smallest valid study of a kind: only what it requires, so the rest takes its defaults.
json MinimalStudy(const StudyKindInfo& k) {
  json doc{{"schema_version", 1}, {"kind", k.name}};
  if (k.boundary || k.feasibility) doc["actuators"] = {{"wheel_momentum_max_Nms", 1.0}};
  if (k.campaign) {
    doc["campaign"] = k.kind == StudyKind::kSweep
                          ? json::parse(R"({"grid": {"misalignment_mm": {"min": 0, "max": 1}}})")
                          : json{{"cases", 2}};
  }
  if (k.search) doc["search"] = json::parse(R"({"uncertain": {"debris_spin_direction": {}}})");
  if (k.boundary) {
    doc["boundary"] = json::parse(R"({"coordinates": {"misalignment_mm": {"min": 0, "max": 1}}})");
  }
  return doc;
}

/// Patches that make a reader take a branch a minimal study does not (each valid for some kind).
const std::vector<json>& Contexts() {
  static const std::vector<json> contexts = {
      json::object(),
      json::parse(R"({"control": {"mode": "constant"}})"),
      json::parse(R"({"control": {"sdre": {"weights": "paper"}}})"),
      json::parse(R"({"debris": {"inertia_ratio": 1.0}})"),
      json::parse(R"({"boundary": {"design": "sobol"}})"),
      json::parse(R"({"boundary": {"reference": {"spin_deg_s": 23.9}}})"),
      json::parse(R"({"campaign": {"parameters": {"initial_position_offset_m":
                                                  {"distribution": "normal", "sigma": 1}}}})"),
  };
  return contexts;
}

/// A study and what it resolves to.
struct Case {
  std::string label;  ///< kind and context, for messages
  json doc;
  json resolved;
};

/// Every (kind, context) pair that loads; a context no kind accepts is a failure.
std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const json& context : Contexts()) {
    bool accepted = false;
    for (const StudyKindInfo& k : StudyKinds()) {
      json doc = MinimalStudy(k);
      doc.merge_patch(context);
      try {
        cases.push_back({std::string(k.name) + " + " + context.dump(), doc,
                         LoadStudyFromJson(doc, "defaults.json").resolved});
        accepted = true;
      } catch (const ConfigError&) {
        // This kind does not read the patched section (or not this way).
      }
    }
    EXPECT_TRUE(accepted) << "no kind loads with the context " << context.dump();
  }
  return cases;
}

TEST(Defaults, EverySchemaDefaultIsWhatTheStudyResolves) {
  const std::vector<Case> cases = Cases();
  std::set<std::string> checked;
  for (const SchemaDefault& d : SchemaDefaults()) {
    std::map<std::string, std::string> mismatches;  // pointer -> "kind (resolved), ..."
    for (const Case& c : cases) {
      for (const std::string& at : Expand(d.pointer, c.doc)) {
        const json::json_pointer p(at);
        json resolved = c.resolved;
        if (c.doc.contains(p)) {
          json without = c.doc;
          without.at(p.parent_pointer()).erase(p.back());
          try {
            resolved = LoadStudyFromJson(without, "defaults.json").resolved;
          } catch (const ConfigError&) {
            continue;  // required by this kind (e.g. H_max for a boundary)
          }
        }
        if (!resolved.contains(p)) continue;  // not read by this kind
        if (resolved.at(p) != d.value) {
          mismatches[at] += "\n  " + c.label + ": " + resolved.at(p).dump();
        }
        checked.insert(d.pointer);
      }
    }
    for (const auto& [at, where] : mismatches) {
      ADD_FAILURE() << at << ": the schema's default is " << d.value.dump()
                    << ", a study without it resolves to" << where;
    }
    EXPECT_TRUE(checked.count(d.pointer))
        << "the schema states a default at " << d.pointer << " that no minimal study resolves: "
        << "the readers do not record it, or Contexts() needs a case that reads it";
    EXPECT_FALSE(kDerived.count(d.pointer)) << d.pointer << " is derived, not a constant";
  }
  EXPECT_GE(checked.size(), kMinDefaultsChecked) << "schema defaults checked";
  std::cout << checked.size() << " schema defaults checked against " << cases.size()
            << " minimal studies\n";
}

/// Pointers of the leaves of `node` (arrays and empty objects are leaves).
void Leaves(const json& node, const std::string& at, std::vector<std::string>& out) {
  if (!node.is_object() || node.empty()) {
    out.push_back(at);
    return;
  }
  for (const auto& [key, sub] : node.items()) Leaves(sub, at + "/" + key, out);
}

TEST(Defaults, EveryResolvedDefaultIsInTheSchemaOrDerived) {
  const std::vector<SchemaDefault> defaults = SchemaDefaults();
  std::set<std::string> derived_seen;
  std::map<std::string, std::string> unstated;  // pointer -> "kind: value, ..."
  for (const Case& c : Cases()) {
    std::vector<std::string> leaves;
    Leaves(c.resolved, "", leaves);
    for (const std::string& at : leaves) {
      if (c.doc.contains(json::json_pointer(at))) continue;  // given, not defaulted
      bool stated = false;
      for (const SchemaDefault& d : defaults) stated = stated || Covers(d.pointer, at);
      for (const auto& [pointer, why] : kDerived) {
        if (Covers(pointer, at)) {
          stated = true;
          derived_seen.insert(pointer);
        }
      }
      if (!stated) unstated[at] += "\n  " + c.label + ": " + c.resolved.at(json::json_pointer(at)).dump();
    }
  }
  for (const auto& [at, where] : unstated) {
    ADD_FAILURE() << at << " has no \"default\" in schemas/study.schema.json (nor is it in "
                  << "kDerived), but a study without it resolves to" << where;
  }
  for (const auto& [pointer, why] : kDerived) {
    EXPECT_TRUE(derived_seen.count(pointer)) << pointer << " (" << why << ") is never resolved";
  }
}

/// `node` without its empty objects and arrays: the readers record an empty container only when
/// it is absent (campaign/parameters, search/sizing/spin_max_deg_s), not when it is given empty.
json WithoutEmpty(const json& node) {
  if (!node.is_object()) return node;
  json out = json::object();
  for (const auto& [key, sub] : node.items()) {
    if (!(sub.is_structured() && sub.empty())) out[key] = WithoutEmpty(sub);
  }
  return out;
}

TEST(Defaults, EveryResolvedStudyLoadsAgainUnchanged) {
  // A report's resolved study is rerun and resumed from: its defaults must be legal values.
  for (const Case& c : Cases()) {
    try {
      EXPECT_EQ(WithoutEmpty(LoadStudyFromJson(c.resolved, "defaults.json").resolved),
                WithoutEmpty(c.resolved))
          << c.label;
    } catch (const ConfigError& e) {
      ADD_FAILURE() << c.label << ": the resolved study does not load: " << e.what();
    }
  }
}

}  // namespace
}  // namespace tumbledock::study
