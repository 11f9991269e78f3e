#include "app/feasibility_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "app/feasibility_parts.h"
#include "core/atomic_file.h"
#include "feasibility/evidence.h"
#include "feasibility/quality.h"
#include "feasibility/requirement_table.h"
#include "feasibility/wheel_recommendation.h"
#include "feasibility/wheel_verification.h"
#include "report/html_report.h"
#include "report/report_writer.h"
#include "schema/json_io.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;
using feasibility::EvidenceRecord;
using nlohmann::json;

/// Campaign cases handed to the searches as warm starts: the worst few suffice for "search ≥
/// sampling" (the worst one alone guarantees it); more would spend the search's budget.
constexpr std::size_t kCampaignWarmStarts = 3;

constexpr const char kEvidenceFile[] = "evidence.jsonl";

json ReadReport(const std::string& dir) {
  return schema::ReadJsonFile((fs::path(dir) / "report.json").string());
}

std::optional<double> NumberAt(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

/// The campaign's records that are points of the search's uncertain set, largest wheel demand
/// first (captured or not: the search must reach the campaign's largest demand).
std::vector<const EvidenceRecord*> CampaignPointsInSet(const std::vector<EvidenceRecord>& evidence,
                                                       const search::UncertainSet& set) {
  std::vector<const EvidenceRecord*> in_set;
  for (const EvidenceRecord& r : evidence) {
    if (r.source != "montecarlo" || !r.peak_wheel_momentum) continue;
    std::string why;
    if (!search::CoordinatesOf(set, r.parameters, &why).empty()) in_set.push_back(&r);
  }
  std::stable_sort(in_set.begin(), in_set.end(), [](const EvidenceRecord* a, const EvidenceRecord* b) {
    return *a->peak_wheel_momentum > *b->peak_wheel_momentum;
  });
  return in_set;
}

/// Numerical failures of a part's records: {failed runs, Riccati failures inside runs}.
std::pair<long, long> NumericalFailures(const std::vector<EvidenceRecord>& evidence,
                                        const std::string& source) {
  long failed = 0, riccati = 0;
  for (const EvidenceRecord& r : evidence) {
    if (r.source != source) continue;
    failed += r.numerical_failure ? 1 : 0;
    riccati += r.riccati_failures;
  }
  return {failed, riccati};
}

/// The quality gates of one part that ran (feasibility/quality.h).
feasibility::PartQuality QualityOf(const std::string& kind, const std::string& name,
                                   const json& result, const std::vector<EvidenceRecord>& evidence,
                                   std::optional<double> campaign_largest_in_set) {
  feasibility::PartQuality q;
  const auto [failed, riccati] = NumericalFailures(evidence, name);
  feasibility::CheckNumericalFailures(failed, riccati, &q);
  if (kind == "montecarlo") {
    const json summary = result.value("summary", json::object());
    const json f = summary.value("feasible_fraction", json::object());
    feasibility::CheckCampaign(f.value("lower_95", 0.0), f.value("upper_95", 1.0),
                               summary.value("finished_cases", 0L), &q);
  } else if (kind == "worstcase" || kind == "sizing") {
    const json random = result.value("random", json());
    std::optional<double> margin_over_random;
    if (random.is_object()) margin_over_random = NumberAt(random, "search_objective_minus_random");
    feasibility::CheckSearch(result.value("worst", json::object())
                                 .value("peak_demanded_wheel_momentum", 0.0),
                             campaign_largest_in_set, margin_over_random,
                             result.value("stop_reason", std::string("")), &q);
  } else if (kind == "boundary") {
    std::optional<double> lo, hi;
    for (const json& p : result.value("points", json::array())) {
      if (!p.contains("omega_crit") || !p["omega_crit"].is_number()) continue;
      const double w = p["omega_crit"].get<double>();
      lo = lo ? std::min(*lo, w) : w;
      hi = hi ? std::max(*hi, w) : w;
    }
    std::optional<double> range;
    if (lo) range = *hi - *lo;
    feasibility::CheckBoundary(NumberAt(result.value("fit", json::object()), "cv_rms"), range,
                               NumberAt(result.value("verification", json::object()),
                                        "correct_fraction"),
                               &q);
    const json check = result.value("independent_check", json::object());
    feasibility::CheckBoundaryPoints(check.value("points_checked", 0L),
                                     check.value("points_unresolved", 0L), &q);
  }
  return q;
}

/// result.evidence: what the body of evidence holds, per source, and what it leaves out.
json EvidenceSummary(const std::vector<EvidenceRecord>& evidence, long boundary_simulations) {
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
  return json{{"records", static_cast<long>(evidence.size())},
              {"captured", captured},
              {"not_captured", static_cast<long>(evidence.size()) - captured},
              {"by_source", by_source},
              {"not_used", not_used},
              {"file", kEvidenceFile}};
}

json RecommendationJson(const feasibility::WheelRecommendation& w,
                        const std::optional<feasibility::WheelVerification>& v) {
  const auto opt = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  json j{{"definition",
          "margin × the largest demand of the cases that capture, over all evaluations of the "
          "run; verified by re-simulating that case with the recommended wheel and the other "
          "limits kept"},
         {"margin", w.margin},
         {"required_wheel_momentum_Nms", opt(w.required_wheel_momentum)},
         {"recommended_wheel_momentum_Nms", opt(w.recommended_wheel_momentum)},
         {"set_by", w.set_by},
         {"required_wheel_torque_Nm", opt(w.required_wheel_torque)},
         {"recommended_wheel_torque_Nm", opt(w.recommended_wheel_torque)},
         {"torque_set_by", w.torque_set_by},
         {"captured_records", w.captured_records},
         {"verified", v ? v->verified : false},
         {"verification", v ? v->ToJson() : json(nullptr)}};
  if (w.worst_captured) j["set_by_parameters"] = w.worst_captured->parameters;
  return j;
}

std::string RecommendationSentence(const feasibility::WheelRecommendation& w,
                                   const std::optional<feasibility::WheelVerification>& v) {
  std::ostringstream o;
  if (!w.Available()) return "no case captured, so no wheel can be recommended";
  o << "recommended wheel H_max = " << *w.recommended_wheel_momentum << " N·m·s ("
    << w.margin << " × the largest captured demand " << *w.required_wheel_momentum
    << ", set by " << w.set_by << ")";
  if (w.recommended_wheel_torque) o << " and " << *w.recommended_wheel_torque << " N·m per wheel";
  if (v) {
    o << "; " << (v->verified ? "verified" : "NOT verified: " + v->why_not)
      << " when that case is re-simulated with it";
  }
  return o.str();
}

}  // namespace

int RunFeasibility(const study::Study& s, const std::string& dir, const RunOptions& options,
                   report::Provenance provenance) {
  const bool box = s.simulation.plant.limits.envelope == dynamics::WheelEnvelope::kBox;
  std::vector<EvidenceRecord> evidence;  // the one body of evidence, in part order
  json parts = json::object();
  std::map<std::string, feasibility::PartQuality> quality;
  std::optional<double> campaign_largest_in_set;
  json warm_starts = json::array();
  long simulations = 0, boundary_simulations = 0;
  const std::vector<FeasibilityPart> list = FeasibilityParts(s);
  int index = 0;
  for (const FeasibilityPart& part : list) {
    ++index;
    json entry{{"kind", part.kind}, {"directory", part.name}, {"description", part.description}};
    const std::string missing = MissingSection(s, part);
    if (!part.enabled || !missing.empty()) {
      entry["status"] = "skipped";
      entry["message"] = !part.enabled ? "disabled in /feasibility/parts"
                                       : "the study has no " + missing + " section";
      parts[part.name] = entry;
      continue;
    }
    const std::string part_dir = (fs::path(dir) / part.name).string();
    if (!options.quiet) {
      std::cerr << s.name << ": part " << index << "/" << list.size() << " " << part.name << " ("
                << part.kind << ")\n";
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      json doc = PartStudyJson(s, part.name, part.kind, part.lift_limits);
      // Search ≥ sampling: the searches start from the campaign's worst points over their set.
      if ((part.kind == "worstcase" || part.kind == "sizing") && !warm_starts.empty()) {
        json& starts = doc["search"]["warm_starts"];  // the study's own first, if any
        if (!starts.is_array()) starts = json::array();
        for (const json& w : warm_starts) starts.push_back(w);
        entry["warm_starts_from_campaign"] = warm_starts.size();
      }
      const study::Study sub = study::LoadStudyFromJson(doc, s.file);
      RunOptions o = options;
      o.out_dir = part_dir;
      o.resume = false;
      fs::remove(fs::path(part_dir) / "report.json");  // a stale one must not pass for this run's
      const int code = RunStudy(sub, s.file, part_dir, o);
      // A part may finish with a negative finding and exit 1 (sizing whose recommended wheel is
      // not verified): its report still holds the numbers. Without a report it failed.
      if (code != kExitSuccess && !fs::exists(fs::path(part_dir) / "report.json")) {
        throw std::runtime_error("exit code " + std::to_string(code) + " and no report.json");
      }
      if (code != kExitSuccess) {
        entry["message"] = "the part exited with " + std::to_string(code) +
                           " (a negative finding; see its report.json)";
        if (!fs::exists(fs::path(part_dir) / report::kHtmlReportFile)) {
          WriteHumanReport(part_dir, true);
        }
      }
      const json report = ReadReport(part_dir);
      const json& r = report["result"];
      entry["files"] = json::object();
      for (auto it = r["files"].begin(); it != r["files"].end(); ++it) entry["files"][it.key()] = it.value();
      entry["summary"] = PartSummary(part.kind, r);

      // Read back every run of the part into the body of evidence.
      std::vector<EvidenceRecord> records;
      if (part.kind == "simulation") {
        records.push_back(feasibility::FromSimulationResult(r, part.name, box));
      } else if (part.kind == "montecarlo") {
        records = feasibility::ReadCampaignEvidence(
            (fs::path(part_dir) / "cases.jsonl").string(), part.name, box);
      } else if (part.kind == "worstcase" || part.kind == "sizing") {
        records = feasibility::ReadSearchEvidence(
            (fs::path(part_dir) / "evaluations.jsonl").string(), part.name);
      } else if (part.kind == "boundary") {
        boundary_simulations = r.value("simulations", 0L);
      }
      simulations += part.kind == "boundary" ? boundary_simulations
                     : part.kind == "sizing" ? r.value("evaluations", 0L)
                                             : static_cast<long>(records.size());
      evidence.insert(evidence.end(), records.begin(), records.end());
      entry["evidence_records"] = static_cast<long>(records.size());

      if (part.kind == "montecarlo" && s.resolved.contains("search")) {
        const std::vector<const EvidenceRecord*> in_set =
            CampaignPointsInSet(evidence, s.search.uncertain);
        if (!in_set.empty()) campaign_largest_in_set = in_set.front()->peak_wheel_momentum;
        for (std::size_t i = 0; i < in_set.size() && i < kCampaignWarmStarts; ++i) {
          warm_starts.push_back(in_set[i]->parameters);
        }
        entry["cases_in_search_set"] = static_cast<long>(in_set.size());
      }
      quality[part.name] = QualityOf(part.kind, part.name, r, evidence, campaign_largest_in_set);
      if ((part.kind == "worstcase" || part.kind == "sizing") && campaign_largest_in_set) {
        entry["campaign_largest_in_set_Nms"] = *campaign_largest_in_set;
      }
      entry["status"] = "ran";
    } catch (const std::exception& e) {
      // A part that fails is recorded; the requirements it would have fed stay unobserved
      // (not_evaluated → infeasible), so a failure never passes for a pass.
      entry["status"] = "failed";
      entry["message"] = e.what();
      quality[part.name].Low(std::string("the part failed: ") + e.what());
      std::cerr << s.name << ": part " << part.name << " failed: " << e.what() << "\n";
    }
    entry["quality"] = quality[part.name].ToJson();
    entry["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    parts[part.name] = entry;
  }

  // The table, the recommendation and the verdict: all from the one body of evidence.
  const dynamics::ActuatorLimits& limits = s.simulation.plant.limits;
  feasibility::Capacities capacities;
  capacities.wheel_momentum = limits.wheel_momentum;
  capacities.wheel_torque = limits.wheel_torque;
  capacities.thrust_per_axis = limits.thrust_per_axis;
  capacities.capture_time = s.feasibility.capture_time_max;
  capacities.delta_v = s.feasibility.delta_v_max;
  capacities.box_envelope = box;
  const feasibility::RequirementTable table = feasibility::BuildRequirementTable(evidence, capacities);

  const feasibility::WheelRecommendation wheel =
      feasibility::RecommendWheel(evidence, s.search.sizing.margin);
  std::optional<feasibility::WheelVerification> verification;
  if (wheel.Available() && wheel.worst_captured) {
    verification = feasibility::VerifyWheel(s.simulation, wheel.worst_captured->parameters,
                                            *wheel.recommended_wheel_momentum,
                                            wheel.recommended_wheel_torque,
                                            s.assumed_misalignment_follows_true);
    ++simulations;
  }

  const double m = s.feasibility.margin_required;
  feasibility::Assessment assessment = feasibility::Assess(table.rows, m);
  std::vector<std::string> low;
  for (const auto& [name, q] : quality) {
    if (q.ok) continue;
    std::string why;
    for (const std::string& reason : q.reasons) why += (why.empty() ? "" : "; ") + reason;
    low.push_back(name + " (" + why + ")");
  }
  std::string confidence_reason;
  for (const std::string& l : low) confidence_reason += (confidence_reason.empty() ? "" : ", ") + l;
  assessment.reason += "; " + RecommendationSentence(wheel, verification);
  if (!low.empty()) assessment.reason += "; low confidence: " + confidence_reason;

  std::string evidence_text;
  for (const EvidenceRecord& r : evidence) evidence_text += r.ToJson().dump() + "\n";
  WriteFileAtomically((fs::path(dir) / kEvidenceFile).string(), evidence_text);

  json requirements = json::array();
  for (const feasibility::Requirement& r : table.rows) requirements.push_back(r.ToJson(m));
  const json result{{"verdict", feasibility::ToString(assessment.verdict)},
                    {"verdict_reason", assessment.reason},
                    {"confidence", low.empty() ? "normal" : "low"},
                    {"confidence_reason", low.empty() ? "every part passed its quality gate"
                                                      : "quality low in: " + confidence_reason},
                    {"quality_rules", feasibility::QualityRules()},
                    {"verdict_rules", feasibility::VerdictRules()},
                    {"margin_definition", feasibility::MarginDefinition()},
                    {"margin_required", m},
                    {"requirements", requirements},
                    {"not_captured", table.not_captured.ToJson()},
                    {"wheel_recommendation", RecommendationJson(wheel, verification)},
                    {"evidence", EvidenceSummary(evidence, boundary_simulations)},
                    {"parts", parts},
                    {"simulations", simulations},
                    {"units", {{"margin_required", "-"}, {"wall_time_s", "s"}}},
                    {"files", {{"evidence", kEvidenceFile}}}};
  provenance.end = std::chrono::system_clock::now();
  report::WriteReport(dir, "feasibility", s.resolved, provenance, result);
  if (!options.quiet) {
    std::cerr << s.name << ": verdict " << feasibility::ToString(assessment.verdict)
              << (low.empty() ? "" : " (low confidence)") << " (" << assessment.reason
              << ")\nwrote " << (fs::path(dir) / "report.json").string() << "\n";
  }
  return kExitSuccess;
}

}  // namespace tumbledock::app
