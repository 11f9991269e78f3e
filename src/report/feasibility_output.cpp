#include "report/feasibility_output.h"

#include <filesystem>

#include "analysis/json_values.h"
#include "core/atomic_file.h"
#include "report/controller_weights_output.h"
#include "study/study.h"

namespace tumbledock::report {
namespace {

using feasibility::EvidenceRecord;
using nlohmann::json;

/// result.evidence: what the body of evidence holds, per source, and what it leaves out.
json EvidenceSummary(const std::vector<EvidenceRecord>& evidence, long boundary_simulations,
                     long sensitivity_simulations) {
  json by_source = json::object();
  long captured = 0;
  for (const EvidenceRecord& r : evidence) {
    json& s = by_source[r.source];
    if (s.is_null()) s = json{{"records", 0}, {"captured", 0}};
    s["records"] = s["records"].get<long>() + 1;
    s["captured"] = s["captured"].get<long>() + (r.captured ? 1 : 0);
    captured += r.captured ? 1 : 0;
  }
  json not_used = json::object();
  if (boundary_simulations > 0) {
    not_used["boundary"] = std::to_string(boundary_simulations) +
                           " simulations: at spins outside the mission's set, envelope on, stopped "
                           "at the first saturation, no capture outcome recorded";
  }
  if (sensitivity_simulations > 0) {
    not_used["sensitivity"] = std::to_string(sensitivity_simulations) +
                              " simulations: the Sobol' design keeps only the indices' outputs "
                              "(peak demand, capture time), not a record of each run";
  }
  return json{{"records", static_cast<long>(evidence.size())},
              {"captured", captured},
              {"not_captured", static_cast<long>(evidence.size()) - captured},
              {"by_source", by_source},
              {"not_used", not_used},
              {"file", kEvidenceFile}};
}

json RecommendationJson(const feasibility::WheelRecommendation& w,
                        const std::optional<feasibility::WheelVerification>& v) {
  json j{{"definition",
          "margin × the largest demand of the cases that capture, over all evaluations of the "
          "run; verified by re-simulating that case with the recommended wheel and the other "
          "limits kept"},
         {"margin", w.margin},
         {"required_wheel_momentum_Nms", analysis::ValueOrNull(w.required_wheel_momentum)},
         {"recommended_wheel_momentum_Nms", analysis::ValueOrNull(w.recommended_wheel_momentum)},
         {"set_by", w.set_by},
         {"required_wheel_torque_Nm", analysis::ValueOrNull(w.required_wheel_torque)},
         {"recommended_wheel_torque_Nm", analysis::ValueOrNull(w.recommended_wheel_torque)},
         {"torque_set_by", w.torque_set_by},
         {"captured_records", w.captured_records},
         {"verified", v ? v->verified : false},
         {"verification", v ? v->ToJson() : json(nullptr)}};
  if (w.worst_captured) j["set_by_parameters"] = w.worst_captured->parameters;
  return j;
}

/// result.drivers: the sensitivity part's ranking (empty when none ran).
json DriversJson(const std::vector<feasibility::Driver>& drivers) {
  json list = json::array();
  for (const feasibility::Driver& d : drivers) {
    list.push_back({{"name", d.name},
                    {"total_index", d.total_index},
                    {"first_index", analysis::ValueOrNull(d.first_index)}});
  }
  return list;
}

/// result.parts.<name>: what the part did, its quality and key numbers.
json PartJson(const feasibility::PartOutcome& p) {
  json entry{{"kind", p.kind},
             {"directory", p.name},
             {"description", p.description},
             {"status", feasibility::ToString(p.status)}};
  if (!p.message.empty()) entry["message"] = p.message;
  if (p.status == feasibility::PartStatus::kSkipped) return entry;
  if (p.warm_starts_from_campaign) entry["warm_starts_from_campaign"] = *p.warm_starts_from_campaign;
  if (p.status == feasibility::PartStatus::kRan) {
    entry["files"] = p.files;
    entry["summary"] = p.summary;
    entry["evidence_records"] = p.evidence_records;
    if (p.cases_in_search_set) entry["cases_in_search_set"] = *p.cases_in_search_set;
    if (p.campaign_largest_in_set) entry["campaign_largest_in_set_Nms"] = *p.campaign_largest_in_set;
  }
  entry["quality"] = p.quality.ToJson();
  entry["wall_time_s"] = p.wall_time;
  return entry;
}

}  // namespace

Written WriteOutputs(const OutputTarget& target, const study::FeasibilityJob& job,
                     const feasibility::FeasibilityOutcome& o) {
  std::string evidence_text;
  for (const EvidenceRecord& r : o.evidence) evidence_text += r.ToJson().dump() + "\n";
  WriteFileAtomically((std::filesystem::path(target.directory) / kEvidenceFile).string(),
                      evidence_text);

  std::string low;
  for (const std::string& l : o.low_confidence) low += (low.empty() ? "" : ", ") + l;
  json requirements = json::array();
  for (const feasibility::Requirement& r : o.table.rows) {
    requirements.push_back(r.ToJson(o.margin_required));
  }
  json parts = json::object();
  for (const feasibility::PartOutcome& p : o.parts) parts[p.name] = PartJson(p);
  Written out;
  out.result = json{{"verdict_sentence", o.verdict_sentence},
                    {"verdict", feasibility::ToString(o.assessment.verdict)},
                    {"verdict_reason", o.assessment.reason},
                    {"confidence", o.LowConfidence() ? "low" : "normal"},
                    {"confidence_reason", o.LowConfidence() ? "quality low in: " + low
                                                            : "every part passed its quality gate"},
                    {"quality_rules", feasibility::QualityRules()},
                    {"verdict_rules", feasibility::VerdictRules()},
                    {"margin_definition", feasibility::MarginDefinition()},
                    {"margin_required", o.margin_required},
                    {"requirements", requirements},
                    {"not_captured", o.table.not_captured.ToJson()},
                    {"wheel_recommendation", RecommendationJson(o.wheel, o.verification)},
                    {"probability_of_success", o.success.ToJson()},
                    {"remedies", o.remedies.ToJson()},
                    {"drivers", DriversJson(o.drivers)},
                    {"evidence", EvidenceSummary(o.evidence, o.boundary_simulations,
                                                 o.sensitivity_simulations)},
                    {"parts", parts},
                    {"simulations", o.simulations},
                    {"units", {{"margin_required", "-"}, {"wall_time_s", "s"}}},
                    {"files", {{"evidence", kEvidenceFile}}}};
  // The weights every part ran with, and for automatic ones the rule's derivation (the parts
  // receive them as explicit values).
  if (job.study != nullptr) {
    out.result["controller_weights"] = ControllerWeightsJson(job.study->simulation.control);
  }
  WriteReport(target, out.result);
  return out;
}

}  // namespace tumbledock::report
